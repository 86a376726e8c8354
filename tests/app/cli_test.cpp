#include <catch2/catch.hpp>

#include "tests/app/run_command.h"

TEST_CASE("the version flag prints the version and the git revision", "[app][cli]") {
  const auto r = RunHolowalk("--version");
  CHECK(r.status == 0);
  CHECK_THAT(r.out, Catch::StartsWith("holowalk ") && Catch::Contains("(git "));
}

TEST_CASE("the help flag lists the subcommands", "[app][cli]") {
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

TEST_CASE("an unknown option is a usage error with a suggestion", "[app][cli]") {
  const auto r = RunHolowalk("speed --walk initial --trails 3");
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Catch::Contains("--trails") && Catch::Contains("did you mean `--trials`?"));
}

TEST_CASE("a bad flag value is a usage error naming the flag and what is accepted", "[app][cli]") {
  SECTION("not a number") {
    const auto r = RunHolowalk("speed --walk initial --trials many");
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Contains("--trials") && Catch::Contains("many"));
  }
  SECTION("a direction that is not one") {
    const auto r = RunHolowalk("speed --walk initial --direction sideways");
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Contains("--direction `sideways`") &&
                          Catch::Contains("forward, backward, left, right"));
  }
  SECTION("--hold-heading where it has no meaning") {
    const auto with_db = RunHolowalk("speed --walk initial --trials 1 --hold-heading --db /nonexistent-dir/x.db");
    CHECK(with_db.status == 2);
    CHECK_THAT(with_db.err, Catch::Contains("--hold-heading with --db `/nonexistent-dir/x.db`") &&
                                Catch::Contains("without --db"));
    const auto with_turn = RunHolowalk("speed --walk initial --trials 1 --hold-heading --turn");
    CHECK(with_turn.status == 2);
    CHECK_THAT(with_turn.err, Catch::Contains("--hold-heading with --turn"));
  }
  SECTION("an unknown physics profile") {
    const auto r = RunHolowalk("speed --walk initial --profile quick");
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Contains("quick") && Catch::Contains("faithful"));
  }
}

TEST_CASE("a missing parameter set is a usage error naming it and what exists", "[app][cli]") {
  SECTION("by name") {
    const auto r = RunHolowalk("speed --walk intial --trials 1 --seconds 1");
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Contains("intial") && Catch::Contains("did you mean `initial`"));
  }
  SECTION("by path") {
    const auto r = RunHolowalk("speed --walk /nonexistent/set.toml --trials 1 --seconds 1");
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Contains("/nonexistent/set.toml"));
  }
}

TEST_CASE("speed prints the Table 2 directions with sideways as the mean of left and right",
          "[app][speed]") {
  const auto r = RunHolowalk("speed --walk initial --trials 1 --seconds 2 --stand-seconds 0.5");
  REQUIRE(r.status == 0);
  for (const char* word : {"forward", "backward", "left", "right", "sideways"}) {
    CHECK_THAT(r.out, Catch::Contains(word));
  }
  CHECK_THAT(r.err, Catch::Contains("trials"));  // progress goes to stderr
}

TEST_CASE("speed accepts an agent and reports the set its rule chose", "[app][speed]") {
  const auto r = RunHolowalk("speed --walk Fast --direction forward --trials 1 --seconds 1 --stand-seconds 0.2");
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Catch::Contains("agent `Fast` walks with its one set `utaustinvilla-pos-t0`"));
}
