#pragma once
// A league definition (DESIGN 6.5, 9): which agents meet, in which format, how many games per
// pairing, the game settings handed to every worker, and how the games are run. Loaded strictly
// from TOML (unknown keys are errors with did-you-mean); command-line flags override file keys
// through the same Document, so an error names the flag ("--seed") or "file:line".
//
//   name = "table3"
//   agents = ["Final", "FaceForward", "StaticRewards", "DynamicRewards", "DynamicAvgRewards"]
//   format = "round-robin"          # or "gauntlet" with challenger = "NAME"
//   games_per_pairing = 100         # even: pairs of games that swap sides and share a seed
//   half_seconds = 300
//   profile = "fast"                # or "faithful"
//   seed = 1
//   # optional: jobs = 0 (cores), game_deadline_s = 3600, retries = 2, self_play = false,
//   #           worker = "" (this executable)
//   # optional: a [sprt] table (league/sprt_config.h) stops each pairing by a sequential test

#include <cstdint>
#include <string>
#include <vector>

#include "core/fields.h"
#include "league/sprt_config.h"

namespace league {

inline constexpr const char* kFormatRoundRobin = "round-robin";
inline constexpr const char* kFormatGauntlet = "gauntlet";

struct LeagueConfig {
  std::string name;
  std::vector<std::string> agents;     ///< agent names as the game worker knows them
  std::string format = kFormatRoundRobin;
  std::string challenger;              ///< gauntlet only: the new agent, one of `agents`
  int games_per_pairing = 100;         ///< even; 2 * the number of side-swapped pairs
  double half_seconds = 300.0;         ///< length of each half [s]
  std::string profile = "fast";        ///< physics profile handed to the worker
  std::uint64_t seed = 1;              ///< league seed; every game seed derives from it
  bool self_play = false;              ///< also play each agent against itself (side bias)
  int jobs = 0;                        ///< concurrent games; 0: number of hardware threads
  double game_deadline_s = 3600.0;     ///< wall-clock limit of one game attempt [s]
  int retries = 2;                     ///< extra attempts after an infrastructure failure
  std::string worker;                  ///< worker executable; empty: this holowalk executable
  SprtSettings sprt;                   ///< sequential stopping of pairings ([sprt]; off if absent)
};

/// Every key a league file may hold (for did-you-mean).
std::vector<std::string> LeagueConfigKeys();

/// Loads and checks a league from a document (a file with flag overrides applied). Every
/// problem names the origin (file:line or flag), the key, the value and what is accepted.
LeagueConfig LoadLeagueConfig(const core::Document& doc);
LeagueConfig LoadLeagueConfigFile(const std::string& path);

/// Canonical TOML of a resolved config (every key stated): what the store keeps, and what
/// `LoadLeagueConfig(ParseToml(SaveLeagueConfig(c)))` reads back unchanged.
std::string SaveLeagueConfig(const LeagueConfig& config);

/// Problems with a config's values, one line each (empty when valid).
std::vector<std::string> CheckLeagueConfig(const LeagueConfig& config);

}  // namespace league
