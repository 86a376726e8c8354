#pragma once
// The record of one game, format holowalk-game/1: its writer (what `holowalk game` prints, one
// JSON object on stdout) and its reader (what the league stores), in one place. A league reads
// only records, never referee internals; only the writer's MakeGameRecord sees a
// referee::GameResult. Unknown versions are rejected (a league never guesses at a record's
// meaning).
//
//   {"format":"holowalk-game/1","status":"ok"|"aborted","error":null|"...",
//    "left":{"agent":"Final","agent_hash":"<16 hex>","set_hashes":{"goToTarget":"<hex>",...}},
//    "right":{...},"seed":123,"half_seconds":300,"profile":"fast","build":"holowalk 0.1.0 (git abc)",
//    "score":{"left":2,"right":1},"wall_s":12.3,"simulated_s":600.0,"real_time_factor":48.8,
//    "telemetry":{...}}

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "params/agent_def.h"
#include "referee/game.h"

namespace league {

inline constexpr const char* kGameRecordFormat = "holowalk-game/1";

struct RecordSide {
  std::string agent;
  std::string agent_hash;
  /// Set role -> content hash, in the agent's order of sets.
  nlohmann::ordered_json set_hashes = nlohmann::ordered_json::object();
};

struct GameRecord {
  std::string format;
  std::string status;                 ///< "ok" or "aborted" (a physics failure, final)
  std::optional<std::string> error;   ///< why an aborted game stopped
  RecordSide left;
  RecordSide right;
  std::uint64_t seed = 0;
  double half_seconds = 0.0;
  std::string profile;
  std::string build;
  std::optional<int> score_left;      ///< may be absent for an aborted game
  std::optional<int> score_right;
  double wall_s = 0.0;
  double simulated_s = 0.0;
  double real_time_factor = 0.0;
  nlohmann::ordered_json telemetry = nlohmann::ordered_json::object();
};

/// What the game was asked to be, for its record.
struct GameAsked {
  std::uint64_t seed = 0;
  double half_seconds = 0.0;
  std::string profile;
  std::string build;  ///< the worker's version string
};

/// The record of a game played between two agents.
GameRecord MakeGameRecord(const referee::GameResult& result, const params::AgentDefinition& left,
                          const params::AgentDefinition& right, const GameAsked& asked);

/// The record as one line of JSON (no newline), keys in the format's order.
std::string FormatGameRecord(const GameRecord& record);

/// Parses and checks a record. Throws core::Error (kInfrastructure) naming the problem: not
/// JSON, an unknown format version, a missing or mistyped field. The worker then counts as
/// failed for infrastructure reasons (retried).
GameRecord ParseGameRecord(std::string_view text);

/// Checks that a record answers the game that was asked for (agents, seed, settings); returns
/// a description of the first mismatch, empty if none.
std::string RecordMismatch(const GameRecord& record, const std::string& left,
                           const std::string& right, std::uint64_t seed, double half_seconds,
                           const std::string& profile);

}  // namespace league
