#include <catch2/catch.hpp>

#include "core/error.h"
#include "league/store.h"
#include "league_test_support.h"

namespace {

league::LeagueConfig SmallConfig() {
  league::LeagueConfig c;
  c.name = "store";
  c.agents = {"A", "B", "C"};
  c.games_per_pairing = 2;
  c.seed = 5;
  return c;
}

league::GameResult Ok(std::int64_t id, int left, int right) {
  league::GameResult r;
  r.game_id = id;
  r.status = league::kStatusOk;
  r.score_left = left;
  r.score_right = right;
  r.attempts = 1;
  return r;
}

}  // namespace

TEST_CASE("a new store holds the config and the whole schedule before play") {
  const auto dir = league_test::TempDir("store-new");
  const std::string path = (dir / "l.db").string();
  {
    auto store = league::LeagueStore::Create(path, SmallConfig(), "holowalk test");
    CHECK(store.database().JournalMode() == "wal");
  }
  auto store = league::LeagueStore::Open(path, true);
  const auto info = store.Info();
  CHECK(info.config.agents == SmallConfig().agents);
  CHECK(info.build == "holowalk test");
  CHECK(info.config_toml == league::SaveLeagueConfig(SmallConfig()));
  CHECK(store.Schedule() == league::MakeSchedule(SmallConfig()));
  CHECK(store.ToPlay().size() == 6);
  CHECK(store.Counts().missing() == 6);
}

TEST_CASE("creating a league over an existing one points at resume") {
  const auto dir = league_test::TempDir("store-twice");
  const std::string path = (dir / "l.db").string();
  league::LeagueStore::Create(path, SmallConfig(), "b");
  try {
    league::LeagueStore::Create(path, SmallConfig(), "b");
    FAIL("second league created");
  } catch (const core::Error& e) {
    CHECK_THAT(e.what(), Catch::Contains("league resume --db"));
  }
}

TEST_CASE("results are final once ok or aborted, a failed one is replaced") {
  const auto dir = league_test::TempDir("store-results");
  auto store = league::LeagueStore::Create((dir / "l.db").string(), SmallConfig(), "b");
  store.WriteResult(Ok(0, 2, 1));
  CHECK_THROWS_WITH(store.WriteResult(Ok(0, 0, 0)), Catch::Contains("already has a final result"));
  league::GameResult failed;
  failed.game_id = 1;
  failed.status = league::kStatusFailed;
  failed.attempts = 3;
  failed.error = "attempt 1: killed by SIGSEGV";
  store.WriteResult(failed);
  auto to_play = store.ToPlay();
  REQUIRE(to_play.size() == 5);  // games 1..5: 1 failed, 2..5 not played
  CHECK(to_play.front().game_id == 1);
  store.WriteResult(Ok(1, 0, 3));
  const auto games = store.Games();
  REQUIRE(games.size() == 6);
  CHECK(games[0].result->score_left == 2);
  CHECK(games[1].result->status == league::kStatusOk);
  CHECK(games[1].result->score_right == 3);
  CHECK_FALSE(games[2].result);
  const auto counts = store.Counts();
  CHECK(counts.ok == 2);
  CHECK(counts.failed == 0);
  CHECK(store.database().QueryInt64("SELECT COUNT(*) FROM result") == 2);
}

TEST_CASE("opening a file that holds no league says so") {
  const auto dir = league_test::TempDir("store-none");
  CHECK_THROWS_WITH(league::LeagueStore::Open((dir / "missing.db").string(), true),
                    Catch::Contains("no such league store"));
  { core::Database other((dir / "other.db").string()); other.Execute("CREATE TABLE x (y)"); }
  CHECK_THROWS_WITH(league::LeagueStore::Open((dir / "other.db").string(), true),
                    Catch::Contains("holds no league"));
}
