// Every duration, count and size a flag or a file gives has an accepted range: values outside it
// (infinities, NaN, absurd sizes) are usage errors (exit 2) naming the flag or key, the value and
// the range, before anything runs or is written.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "tests/app/run_command.h"
#include "tests/support/temp_dir.h"

TEST_CASE("a game's half length outside one cycle to an hour is refused before it plays",
          "[app][cli][ranges]") {
  for (const char* value : {"inf", "1e300", "1e10", "nan", "0", "-5", "0.01", "3601"}) {
    INFO(value);
    const auto r = RunHolowalk(std::string("game --left Initial --right Initial --half-seconds ") +
                               value);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, Catch::Contains("--half-seconds") && Catch::Contains(value) &&
                          Catch::Contains("[0.02, 3600] s"));
  }
}

TEST_CASE("speed trials' durations and counts have ranges", "[app][cli][ranges]") {
  const auto seconds = RunHolowalk("speed --walk initial --seconds 1e9");
  CHECK(seconds.status == 2);
  CHECK_THAT(seconds.err, Catch::Contains("--seconds") && Catch::Contains("[0.02, 600] s"));
  const auto stand = RunHolowalk("speed --walk initial --stand-seconds -1");
  CHECK(stand.status == 2);
  CHECK_THAT(stand.err, Catch::Contains("--stand-seconds") && Catch::Contains("[0, 60] s"));
  const auto trials = RunHolowalk("speed --walk initial --trials 0");
  CHECK(trials.status == 2);
  CHECK_THAT(trials.err, Catch::Contains("--trials") && Catch::Contains("[1, 10000]"));
}

TEST_CASE("a league file's half length out of range is refused naming the file and key",
          "[app][cli][ranges]") {
  test_support::TempDir dir("flag_range");
  const auto file = dir.path() / "long.toml";
  std::ofstream(file) << "name = \"long\"\nagents = [\"Initial\", \"Final\"]\n"
                         "games_per_pairing = 2\nhalf_seconds = 1e10\nseed = 1\n";
  const auto db = dir.path() / "long.db";
  const auto r = RunHolowalk("league run " + file.string() + " --db " + db.string());
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("long.toml") && Catch::Contains("`half_seconds`") &&
                        Catch::Contains("[0.02, 3600] s"));
  CHECK_FALSE(std::filesystem::exists(db));
}

TEST_CASE("a mistyped subcommand with --help gets the did-you-mean, not the root help",
          "[app][cli]") {
  const auto r = RunHolowalk("gmae --help");
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Catch::Contains("gmae") && Catch::Contains("did you mean `game`?"));
}
