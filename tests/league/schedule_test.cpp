
#include <catch2/catch.hpp>

#include <map>
#include <set>

#include "league/schedule.h"

namespace {

league::LeagueConfig FiveAgents() {
  league::LeagueConfig c;
  c.name = "t";
  c.agents = {"A", "B", "C", "D", "E"};
  c.games_per_pairing = 6;
  c.seed = 42;
  return c;
}

}  // namespace

TEST_CASE("round robin pairs every two agents once, in file order") {
  const auto pairings = league::MakePairings(FiveAgents());
  REQUIRE(pairings.size() == 10);  // 5 * 4 / 2
  CHECK(pairings[0].a == "A");
  CHECK(pairings[0].b == "B");
  CHECK(pairings[9].a == "D");
  CHECK(pairings[9].b == "E");
  std::set<std::pair<std::string, std::string>> seen;
  for (const auto& p : pairings) {
    CHECK(p.pairs == 3);
    CHECK(seen.insert({p.a, p.b}).second);
  }
}

TEST_CASE("gauntlet plays the challenger against each other agent") {
  auto c = FiveAgents();
  c.format = league::kFormatGauntlet;
  c.challenger = "C";
  const auto pairings = league::MakePairings(c);
  REQUIRE(pairings.size() == 4);
  for (const auto& p : pairings) {
    CHECK(p.a == "C");
    CHECK(p.b != "C");
  }
}

TEST_CASE("games come in pairs that share a seed and swap sides") {
  const auto c = FiveAgents();
  const auto games = league::MakeSchedule(c);
  REQUIRE(games.size() == 10 * 6);
  std::map<std::pair<int, int>, std::vector<league::ScheduledGame>> pairs;
  for (std::size_t i = 0; i < games.size(); ++i) {
    CHECK(games[i].game_id == static_cast<std::int64_t>(i));
    pairs[{games[i].pairing, games[i].pair_index}].push_back(games[i]);
  }
  REQUIRE(pairs.size() == 30);
  std::set<std::uint64_t> seeds;
  for (const auto& [key, pair] : pairs) {
    REQUIRE(pair.size() == 2);
    CHECK(pair[0].game_in_pair == 0);
    CHECK(pair[1].game_in_pair == 1);
    CHECK(pair[0].seed == pair[1].seed);
    CHECK(pair[0].left == pair[1].right);
    CHECK(pair[0].right == pair[1].left);
    CHECK(pair[0].seed <= league::kSeedMask);
    seeds.insert(pair[0].seed);
  }
  CHECK(seeds.size() == 30);  // every pair its own seed
}

TEST_CASE("the schedule is deterministic and follows the league seed") {
  const auto c = FiveAgents();
  CHECK(league::MakeSchedule(c) == league::MakeSchedule(c));
  auto other = c;
  other.seed = 43;
  const auto a = league::MakeSchedule(c);
  const auto b = league::MakeSchedule(other);
  REQUIRE(a.size() == b.size());
  int same = 0;
  for (std::size_t i = 0; i < a.size(); ++i) same += a[i].seed == b[i].seed;
  CHECK(same == 0);
}

TEST_CASE("a pairing's seeds do not depend on the other agents or the order") {
  auto c = FiveAgents();
  auto fewer = c;
  fewer.agents = {"E", "B"};  // B vs E only, listed the other way round
  std::map<int, std::uint64_t> full, small;
  for (const auto& g : league::MakeSchedule(c))
    if ((g.left == "B" && g.right == "E") || (g.left == "E" && g.right == "B")) full[g.pair_index] = g.seed;
  for (const auto& g : league::MakeSchedule(fewer)) small[g.pair_index] = g.seed;
  CHECK(full.size() == 3);
  CHECK(full == small);
  CHECK(league::PairSeed(42, "B", "E", 1) == league::PairSeed(42, "E", "B", 1));
}

TEST_CASE("games are ordered pair index first so every pairing advances together") {
  const auto games = league::MakeSchedule(FiveAgents());
  // The first 20 games are pair 0 of each of the 10 pairings.
  std::set<int> pairings;
  for (int i = 0; i < 20; ++i) {
    CHECK(games[i].pair_index == 0);
    pairings.insert(games[i].pairing);
  }
  CHECK(pairings.size() == 10);
}

TEST_CASE("self-play adds single games on distinct seeds") {
  auto c = FiveAgents();
  c.agents = {"A", "B"};
  c.self_play = true;
  const auto games = league::MakeSchedule(c);
  // 1 pairing * 6 games + 2 agents * 6 single self-play games.
  REQUIRE(games.size() == 6 + 12);
  std::map<std::string, std::set<std::uint64_t>> seeds;
  for (const auto& g : games) {
    if (g.left != g.right) continue;
    CHECK(g.game_in_pair == 0);
    CHECK(seeds[g.left].insert(g.seed).second);
  }
  CHECK(seeds["A"].size() == 6);
  CHECK(seeds["B"].size() == 6);
}
