#include "league/standings.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>

namespace league {
namespace {

void AddGame(Record& r, const GameRow& row, bool as_left) {
  if (!row.result) return;
  const GameResult& res = *row.result;
  if (res.status == kStatusAborted) {
    ++r.aborted;
    return;
  }
  if (res.status != kStatusOk) {
    ++r.failed;
    return;
  }
  const int mine = as_left ? *res.score_left : *res.score_right;
  const int theirs = as_left ? *res.score_right : *res.score_left;
  ++r.games;
  r.goals_for += mine;
  r.goals_against += theirs;
  if (mine > theirs) {
    ++r.wins;
  } else if (mine < theirs) {
    ++r.losses;
  } else {
    ++r.ties;
  }
}

}  // namespace

std::vector<Record> AgentRecords(const std::vector<GameRow>& games,
                                 const std::vector<std::string>& agents) {
  std::vector<Record> records;
  std::map<std::string, std::size_t> index;
  for (const auto& agent : agents) {
    index[agent] = records.size();
    Record r;
    r.agent = agent;
    records.push_back(r);
  }
  for (const auto& row : games) {
    if (row.game.left == row.game.right) continue;  // self-play: neither a win nor a loss
    if (const auto it = index.find(row.game.left); it != index.end())
      AddGame(records[it->second], row, true);
    if (const auto it = index.find(row.game.right); it != index.end())
      AddGame(records[it->second], row, false);
  }
  std::stable_sort(records.begin(), records.end(), [](const Record& x, const Record& y) {
    if (x.points() != y.points()) return x.points() > y.points();
    if (x.goal_difference() != y.goal_difference()) return x.goal_difference() > y.goal_difference();
    return x.goals_for > y.goals_for;
  });
  return records;
}

std::vector<Record> PairingRecords(const std::vector<GameRow>& games,
                                   const std::vector<Pairing>& pairings) {
  std::vector<Record> records;
  std::map<int, std::size_t> index;
  for (const auto& p : pairings) {
    if (p.self_play()) continue;
    index[p.index] = records.size();
    Record r;
    r.agent = p.a;
    r.opponent = p.b;
    records.push_back(r);
  }
  for (const auto& row : games) {
    const auto it = index.find(row.game.pairing);
    if (it == index.end()) continue;
    Record& r = records[it->second];
    AddGame(r, row, row.game.left == r.agent);
  }
  return records;
}

std::string StandingsLine(const std::vector<Record>& records, std::int64_t games_done) {
  std::string line = fmt::format("Standings after {} games:", games_done);
  int rank = 0;
  for (const auto& r : records) {
    line += fmt::format(" {}. {} {} pts ({:+d})", ++rank, r.agent, r.points(), r.goal_difference());
  }
  return line;
}

}  // namespace league
