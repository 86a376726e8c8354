#pragma once
// Win/loss/tie records from a league's games (football points 3/1/0), per agent over all its
// opponents and per pairing, and the one-line standings the league prints while it runs.
// Self-play games, aborted games (physics, final) and failed games (infrastructure) never count
// as a win or a loss; aborted and failed games are counted apart.

#include <string>
#include <vector>

#include "league/store.h"

namespace league {

inline constexpr int kPointsWin = 3;
inline constexpr int kPointsTie = 1;

struct Record {
  std::string agent;
  std::string opponent;  ///< empty for an agent's total over all opponents
  int games = 0;         ///< finished games that count (status ok)
  int wins = 0;
  int losses = 0;
  int ties = 0;
  int goals_for = 0;
  int goals_against = 0;
  int aborted = 0;       ///< physics failures, not counted
  int failed = 0;        ///< infrastructure failures, not counted
  int points() const { return kPointsWin * wins + kPointsTie * ties; }
  int goal_difference() const { return goals_for - goals_against; }
  bool operator==(const Record&) const = default;
};

/// One record per agent, in standings order: points, then goal difference, then goals for,
/// then the agents' order in the league.
std::vector<Record> AgentRecords(const std::vector<GameRow>& games,
                                 const std::vector<std::string>& agents);

/// Head-to-head records: for every pairing (a, b) of distinct agents, a's record against b,
/// in schedule order.
std::vector<Record> PairingRecords(const std::vector<GameRow>& games,
                                   const std::vector<Pairing>& pairings);

/// "Standings after 20 games: 1. Final 15 pts (+6) 2. FaceForward 9 pts (+1) ..."
std::string StandingsLine(const std::vector<Record>& records, std::int64_t games_done);

}  // namespace league
