// `holowalk game` end to end: one JSON object on stdout, the same seed gives the same record
// (except wall times), usage errors exit 2.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "tests/app/run_command.h"

namespace {

nlohmann::json WithoutWallTimes(nlohmann::json j) {
  j.erase("wall_s");
  j.erase("real_time_factor");
  j["telemetry"].erase("time_share");
  return j;
}

}  // namespace

TEST_CASE("holowalk game: the same seed gives the same record, the format the league reads",
          "[game][cli]") {
  const std::string args = "game --left Fast --right initial --seed 3 --half-seconds 2";
  const auto a = RunHolowalk(args);
  const auto b = RunHolowalk(args);
  INFO(a.err);
  REQUIRE(a.status == 0);
  REQUIRE(b.status == 0);
  const auto ja = nlohmann::json::parse(a.out);  // exactly one JSON object
  const auto jb = nlohmann::json::parse(b.out);
  CHECK(ja["format"] == "holowalk-game/1");
  CHECK(ja["status"] == "ok");
  CHECK(ja["error"].is_null());
  CHECK(ja["left"]["agent"] == "Fast");
  CHECK(ja["right"]["agent"] == "Initial");
  CHECK(ja["left"]["agent_hash"].get<std::string>().size() == 16);
  CHECK(ja["right"]["set_hashes"].contains("walk"));
  CHECK(ja["seed"] == 3);
  CHECK(ja["half_seconds"] == 2.0);
  CHECK(ja["profile"] == "fast");
  CHECK(ja["score"].contains("left"));
  CHECK(ja["simulated_s"].get<double>() > 4.0);
  for (const char* key : {"falls", "falls_near_robot", "falls_near_ball", "time_fallen_s", "possession_share", "restarts", "goals",
                          "referee_actions", "time_share"})
    CHECK(ja["telemetry"].contains(key));
  CHECK(WithoutWallTimes(ja) == WithoutWallTimes(jb));
  CHECK(a.err.find("game: Fast") != std::string::npos);  // the one-line summary
}

TEST_CASE("holowalk game: an unknown agent or a missing set is a usage error (exit 2)",
          "[game][cli]") {
  const auto unknown = RunHolowalk("game --left Fsat --right Initial --half-seconds 1");
  CHECK(unknown.status == 2);
  CHECK(unknown.out.empty());
  CHECK(unknown.err.find("fast") != std::string::npos);  // did you mean
  const auto missing = RunHolowalk("game --left Final --right Initial --half-seconds 1");
  if (missing.status != 0) {  // until the learned sets exist
    CHECK(missing.status == 2);
    CHECK(missing.err.find("goToTarget") != std::string::npos);
  }
}
