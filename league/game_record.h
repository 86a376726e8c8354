#pragma once
// The record a game worker (`holowalk game`) prints: one JSON object on stdout, versioned by its
// "format" field. This is the league's only contract with the referee; it never links referee
// internals. Unknown versions are rejected (a league never guesses at a record's meaning).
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

namespace league {

inline constexpr const char* kGameRecordFormat = "holowalk-game/1";

struct RecordSide {
  std::string agent;
  std::string agent_hash;
  nlohmann::json set_hashes = nlohmann::json::object();  ///< set role -> content hash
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
  nlohmann::json telemetry = nlohmann::json::object();
};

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
