#pragma once
// The schedule of a league (DESIGN 6.5): pairings by format, and for each pairing its games in
// side-swapped pairs that share a seed. Game seeds derive (core::DeriveSeed) from the league
// seed, the pairing's agent names and the pair index, so they do not depend on the order of
// play, on concurrency, or on which other agents are in the league.
//
// Game ids number the schedule in order of play: pair index major, then pairing, then the two
// games of the pair, so a league stopped early has every cell about equally far along.

#include <cstdint>
#include <string>
#include <vector>

#include "league/config.h"

namespace league {

/// Seeds stay below 2^53 so every JSON reader (reports, scripts) keeps them exact.
inline constexpr std::uint64_t kSeedMask = (std::uint64_t{1} << 53) - 1;

struct Pairing {
  int index = 0;
  std::string a;  ///< first agent (plays left in the first game of each pair)
  std::string b;  ///< second agent; equal to `a` for a self-play pairing
  int pairs = 0;  ///< rounds of two games: side-swapped pairs (self-play: two single games
                  ///< on distinct seeds, pair indices 2k and 2k + 1)
  bool self_play() const { return a == b; }
};

struct ScheduledGame {
  std::int64_t game_id = 0;
  int pairing = 0;
  int pair_index = 0;
  int game_in_pair = 0;  ///< 0: a plays left; 1: sides swapped, same seed
  std::string left;
  std::string right;
  std::uint64_t seed = 0;
  bool operator==(const ScheduledGame&) const = default;
};

/// Round-robin: every unordered pair of agents in file order; gauntlet: the challenger against
/// each other agent; then, with self_play, each agent against itself.
std::vector<Pairing> MakePairings(const LeagueConfig& config);

/// The seed of pair `pair_index` of the pairing (a, b); symmetric in a and b.
std::uint64_t PairSeed(std::uint64_t league_seed, const std::string& a, const std::string& b,
                       int pair_index);

/// Every game of the league, game_id = position.
std::vector<ScheduledGame> MakeSchedule(const LeagueConfig& config);

}  // namespace league
