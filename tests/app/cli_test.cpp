#include <catch2/catch.hpp>

#include "tests/app/run_command.h"

TEST_CASE("--version prints the version and the git revision", "[app][cli]") {
  const auto r = RunHolowalk("--version");
  CHECK(r.status == 0);
  CHECK_THAT(r.out, Catch::StartsWith("holowalk ") && Catch::Contains("(git "));
}

TEST_CASE("--help lists the subcommands", "[app][cli]") {
  const auto r = RunHolowalk("--help");
  CHECK(r.status == 0);
  CHECK_THAT(r.out, Catch::Contains("bench"));
}

TEST_CASE("an unknown subcommand is a usage error with a suggestion", "[app][cli]") {
  const auto r = RunHolowalk("bnech");
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Catch::Contains("bnech") && Catch::Contains("did you mean `bench`?"));
}

TEST_CASE("no subcommand is a usage error", "[app][cli]") {
  const auto r = RunHolowalk("");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("--help"));
}
