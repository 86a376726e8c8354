#pragma once
// The sequential test of each pairing of a league (league/sprt_config.h, core/sprt.h), computed
// from the stored games: a pairing's test reads its side-swapped pairs in schedule order, pair
// index 0, 1, 2, ..., as far as the longest gap-free prefix of finished pairs goes (a pair whose
// games are not both stored with a final result, or one that failed, ends the prefix), and
// stops at the first pair where it decides. A pair with an aborted game (physics, final) is
// skipped: it has no goal difference, but it is final, so it does not end the prefix. Games
// after the decision, or after the end of the prefix, may be stored (with several jobs they were
// already running) but are not counted. Because the test is a function of the stored games in
// schedule order only, a league stopped and resumed, with any number of jobs, decides exactly as
// an uninterrupted one.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/sprt.h"
#include "league/store.h"

namespace league {

inline constexpr const char* kSprtRunning = "running";  ///< undecided, pairs still to play
inline constexpr const char* kSprtH0 = "H0";            ///< H0 accepted
inline constexpr const char* kSprtH1 = "H1";            ///< H1 accepted
inline constexpr const char* kSprtCap = "cap";          ///< undecided after every scheduled pair

struct PairingTest {
  int pairing = 0;
  std::string a;                 ///< the agent whose goal difference is tested
  std::string b;
  std::string outcome = kSprtRunning;  ///< kSprtRunning, kSprtH0, kSprtH1 or kSprtCap
  core::SprtState state;         ///< over the counted pairs
  int pairs_counted = 0;         ///< pairs in the test (state.n)
  int pairs_aborted = 0;         ///< pairs in the prefix skipped for an aborted game
  int pairs_scheduled = 0;       ///< the cap
  int games_stored_uncounted = 0;  ///< finished games of the pairing the test did not read
  bool decided() const { return outcome == kSprtH0 || outcome == kSprtH1; }
  bool finished() const { return outcome != kSprtRunning; }
  bool operator==(const PairingTest& o) const;
};

/// The test of one pairing (not self-play) from the league's games (any order; others ignored).
PairingTest EvaluatePairing(const core::SprtHypotheses& hypotheses, const Pairing& pairing,
                            const std::vector<GameRow>& games);

/// The tests of every pairing of distinct agents, in pairing order (empty without [sprt]).
std::vector<PairingTest> EvaluateSprt(const LeagueConfig& config, const std::vector<GameRow>& games);

/// Writes the tests' current states to the store's `sprt` table (one transaction).
void StoreSprt(LeagueStore& store, const std::vector<PairingTest>& tests);
/// The stored states, in pairing order (empty for a store without the table or rows).
std::vector<PairingTest> StoredSprt(LeagueStore& store);

/// fastchess-style line: "SPRT Final vs FaceForward: H1 accepted (difference >= +0.30 goals per
/// game) after 12 pairs (24 games); LLR 2.97 (-2.94, 2.94) [+0.00, +0.30]; mean +0.83 (.21)".
std::string SprtLine(const PairingTest& test, const core::SprtHypotheses& hypotheses);

}  // namespace league
