// The game record (league/game_record.h): what the writer prints the reader reads back, field by
// field, in the format's key order; records of another version or that answer another game are
// refused.

#include "league/game_record.h"

#include <catch2/catch.hpp>
#include <string>

#include "core/error.h"
#include "params/agent_def.h"

namespace {

referee::GameResult AGame() {
  referee::GameResult r;
  r.score_left = 2;
  r.score_right = 1;
  r.wall_s = 4.0;
  r.simulated_s = 40.0;
  r.game_time_s = 40.0;
  r.world_hash = 0x0123456789abcdefULL;
  r.result_hash = 0xfedcba9876543210ULL;
  r.telemetry.teams[0].falls = 3;
  r.telemetry.teams[1].falls = 1;
  r.telemetry.rules.restarts["kick_in"] = 2;
  r.telemetry.goals.push_back(referee::GoalRecord{12.5, agent::Side::kLeft, std::nullopt});
  return r;
}

league::GameAsked Asked() { return league::GameAsked{7, 20.0, "fast", "holowalk 0.1.0 (git x)"}; }

}  // namespace

TEST_CASE("a game record reads back as it was written") {
  const auto final_agent = params::LoadAgentDefinition("Final");
  const auto initial = params::LoadAgentDefinition("Initial");
  const league::GameRecord written = league::MakeGameRecord(AGame(), final_agent, initial, Asked());
  const std::string text = league::FormatGameRecord(written);
  CHECK_THAT(text, Catch::StartsWith("{\"format\":\"holowalk-game/1\",\"status\":\"ok\",\"error\":null,"
                                     "\"left\":{\"agent\":\"Final\","));
  const league::GameRecord read = league::ParseGameRecord(text);
  CHECK(read.status == "ok");
  CHECK_FALSE(read.error);
  CHECK(read.left.agent == "Final");
  CHECK(read.left.agent_hash == final_agent.agent_hash);
  CHECK(read.left.set_hashes.size() == final_agent.sets.size());
  CHECK(read.right.agent == "Initial");
  CHECK(read.seed == 7);
  CHECK(read.half_seconds == 20.0);
  CHECK(read.profile == "fast");
  CHECK(read.build == "holowalk 0.1.0 (git x)");
  CHECK(read.score_left == 2);
  CHECK(read.score_right == 1);
  CHECK(read.real_time_factor == 10.0);
  CHECK(read.telemetry["falls"]["left"] == 3);
  CHECK(read.telemetry["world_hash"] == "0123456789abcdef");
  CHECK(read.telemetry["result_hash"] == "fedcba9876543210");
  CHECK(read.telemetry["goals"][0]["scorer_unum"].is_null());
  CHECK(league::RecordMismatch(read, "final", "Initial", 7, 20.0, "fast").empty());
  CHECK(league::RecordMismatch(read, "Final", "Initial", 8, 20.0, "fast") ==
        "seed is 7, asked for 8");
  CHECK(league::RecordMismatch(read, "/any/agent.toml", "Initial", 7, 20.0, "fast").empty());
}

TEST_CASE("an aborted game's record carries its error") {
  referee::GameResult aborted = AGame();
  aborted.aborted = true;
  aborted.error = "NaN in the torso of left 3";
  const auto initial = params::LoadAgentDefinition("Initial");
  const auto read = league::ParseGameRecord(
      league::FormatGameRecord(league::MakeGameRecord(aborted, initial, initial, Asked())));
  CHECK(read.status == "aborted");
  CHECK(read.error == "NaN in the torso of left 3");
}

TEST_CASE("records of another version, or with a field missing, are refused") {
  CHECK_THROWS_WITH(league::ParseGameRecord("{\"format\":\"holowalk-game/2\"}"),
                    Catch::Contains("holowalk-game/2") && Catch::Contains("holowalk-game/1"));
  CHECK_THROWS_WITH(league::ParseGameRecord("not json"), Catch::Contains("not JSON"));
  const auto initial = params::LoadAgentDefinition("Initial");
  std::string text =
      league::FormatGameRecord(league::MakeGameRecord(AGame(), initial, initial, Asked()));
  text.replace(text.find("\"seed\""), 6, "\"sede\"");
  CHECK_THROWS_WITH(league::ParseGameRecord(text), Catch::Contains("`seed` is missing"));
}
