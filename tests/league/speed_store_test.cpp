// The speed store (league/speed_store.h): round trip, resume that plays only the missing trials,
// refusal of a changed configuration, sharing a file with a league, and `holowalk speed --db`.

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/error.h"
#include "league/speed_store.h"
#include "league/store.h"
#include "league_test_support.h"

namespace {

using Catch::Detail::Approx;

league::SpeedCampaignConfig Config(const std::string& walk = "initial") {
  league::SpeedCampaignConfig c;
  c.walk = walk;
  c.walk_kind = "set";
  c.walk_hash = "00112233445566ff";
  c.walk_source = walk;
  c.profile = "fast";
  c.seed = 7;
  c.seconds = 1.0;
  c.stand_seconds = 0.2;
  return c;
}

// `trials` trials of each direction, seeded as `holowalk speed` seeds them.
std::vector<league::SpeedTrialPlan> Plan(const league::SpeedCampaignConfig& c,
                                         const std::vector<std::pair<std::string, double>>& dirs,
                                         int trials) {
  std::vector<league::SpeedTrialPlan> plan;
  for (const auto& [name, deg] : dirs) {
    for (int t = 0; t < trials; ++t) {
      plan.push_back({name, deg, false, t, league::SpeedTrialSeed(c.seed, t), "initial", "aa"});
    }
  }
  return plan;
}

const std::vector<std::pair<std::string, double>> kForwardLeft = {{"forward", 0.0}, {"left", 90.0}};

// A stand-in for the simulation: distance from the trial's index and direction, every call
// counted.
struct FakeRunner {
  std::vector<std::int64_t> played;
  int throw_after = -1;  ///< simulate a kill after this many calls
  protocols::SpeedTrialResult operator()(const league::SpeedTrial& t) {
    if (throw_after >= 0 && static_cast<int>(played.size()) == throw_after)
      throw std::runtime_error("killed");
    played.push_back(t.id);
    protocols::SpeedTrialResult r;
    r.seed = t.plan.seed;
    r.direction_deg = t.plan.direction_deg;
    r.distance_m = 0.1 * (t.plan.trial_index + 1) + t.plan.direction_deg / 1000.0;
    r.speed_m_s = r.distance_m;
    r.drift_m = -0.01;
    return r;
  }
};

std::ostream& NullLog() {
  static std::ostringstream sink;
  sink.str("");
  return sink;
}

league::SpeedPlayOptions Options() {
  league::SpeedPlayOptions o;
  o.build = "holowalk test";
  o.progress_interval_s = 1e9;
  return o;
}

}  // namespace

TEST_CASE("a speed trial's result round-trips exactly, NaN included") {
  const auto dir = league_test::TempDir("speed-roundtrip");
  const std::string path = (dir / "s.db").string();
  std::int64_t trial_id = 0;
  protocols::SpeedTrialResult r;
  r.seed = league::SpeedTrialSeed(7, 1);
  r.direction_deg = 90.0;
  r.distance_m = 0.1 + 0.2;  // not a short decimal
  r.drift_m = std::numeric_limits<double>::quiet_NaN();
  r.speed_m_s = r.distance_m / 3.0;
  r.turned_deg = -1.25;
  r.turn_rate_deg_s = -1.25 / 3.0;
  r.falls = 2;
  r.time_fallen_s = 0.62;
  r.simulated_s = 4.2;
  r.wall_s = 0.125;
  {
    auto store = league::SpeedStore::OpenForWriting(path);
    CHECK(store.database().JournalMode() == "wal");
    const auto campaign = store.FindOrCreateCampaign(Config(), "holowalk test");
    CHECK(campaign.build == "holowalk test");
    const auto trials = store.PlanTrials(campaign.id, Plan(Config(), kForwardLeft, 2));
    REQUIRE(trials.size() == 4);
    trial_id = trials[3].id;  // left, trial 1
    CHECK(trials[3].plan.seed == r.seed);
    store.WriteResult(trial_id, league::SpeedTrialRecord{league::kSpeedStatusOk, "b1", r, ""});
    CHECK_THROWS_WITH(
        store.WriteResult(trial_id, league::SpeedTrialRecord{league::kSpeedStatusOk, "b1", r, ""}),
        Catch::Contains("already has a result"));
  }
  auto store = league::SpeedStore::OpenForReading(path);
  const auto campaigns = store.Campaigns();
  REQUIRE(campaigns.size() == 1);
  CHECK(campaigns[0].config.seed == 7);
  CHECK(campaigns[0].config.seconds == 1.0);
  const auto rows = store.Trials(campaigns[0].id);
  REQUIRE(rows.size() == 4);
  int with_result = 0;
  for (const auto& row : rows) with_result += row.record ? 1 : 0;
  CHECK(with_result == 1);
  const auto back = store.Result(trial_id);
  REQUIRE(back);
  CHECK(back->status == league::kSpeedStatusOk);
  CHECK(back->build == "b1");
  CHECK_FALSE(back->finished_utc.empty());
  CHECK(back->result.seed == r.seed);
  CHECK(back->result.distance_m == r.distance_m);  // bit for bit
  CHECK(std::isnan(back->result.drift_m));
  CHECK(back->result.speed_m_s == r.speed_m_s);
  CHECK(back->result.turn_rate_deg_s == r.turn_rate_deg_s);
  CHECK(back->result.falls == 2);
  CHECK(back->result.fell());
  CHECK(back->result.time_fallen_s == r.time_fallen_s);
  // The one-row-per-trial view shows the pending ones too.
  CHECK(store.database().QueryInt64("SELECT COUNT(*) FROM speed_rows WHERE status = 'pending'") ==
        3);
  CHECK(store.database().QueryInt64("SELECT fell FROM speed_rows WHERE status = 'ok'") == 1);
}

TEST_CASE("a resumed campaign plays only the trials without a result") {
  const auto dir = league_test::TempDir("speed-resume");
  const std::string path = (dir / "s.db").string();
  std::set<std::int64_t> first_session;
  {
    auto store = league::SpeedStore::OpenForWriting(path);
    const auto c = store.FindOrCreateCampaign(Config(), "b");
    const auto trials = store.PlanTrials(c.id, Plan(Config(), kForwardLeft, 3));
    FakeRunner runner;
    runner.throw_after = 4;  // the process dies during the fifth trial
    CHECK_THROWS_WITH(
        league::PlayMissingSpeedTrials(store, trials, std::ref(runner), Options(), NullLog()),
        "killed");
    first_session.insert(runner.played.begin(), runner.played.end());
    REQUIRE(first_session.size() == 4);
  }
  // The same command again: the same plan, the same trial ids, two trials left.
  auto store = league::SpeedStore::OpenForWriting(path);
  const auto c = store.FindOrCreateCampaign(Config(), "b");
  const auto trials = store.PlanTrials(c.id, Plan(Config(), kForwardLeft, 3));
  REQUIRE(trials.size() == 6);
  FakeRunner runner;
  std::ostringstream log;
  const auto summary =
      league::PlayMissingSpeedTrials(store, trials, std::ref(runner), Options(), log);
  CHECK_THAT(log.str(), Catch::Contains("6/6 trials") && Catch::Contains("ETA"));
  CHECK(summary.planned == 6);
  CHECK(summary.already_done == 4);
  CHECK(summary.played == 2);
  CHECK_FALSE(summary.interrupted);
  REQUIRE(runner.played.size() == 2);
  for (auto id : runner.played) CHECK_FALSE(first_session.count(id));
  for (const auto& t : trials) {
    const auto r = store.Result(t.id);
    REQUIRE(r);
    CHECK(r->result.distance_m ==
          Approx(0.1 * (t.plan.trial_index + 1) + t.plan.direction_deg / 1000.0));
  }
  // Nothing is left: a third run plays nothing.
  FakeRunner idle;
  CHECK(
      league::PlayMissingSpeedTrials(store, trials, std::ref(idle), Options(), NullLog()).played ==
      0);
  CHECK(idle.played.empty());
  // More trials extend the campaign: only the new indices play.
  const auto more = store.PlanTrials(c.id, Plan(Config(), kForwardLeft, 5));
  FakeRunner extend;
  league::PlayMissingSpeedTrials(store, more, std::ref(extend), Options(), NullLog());
  CHECK(extend.played.size() == 4);
  CHECK(store.Trials(c.id).size() == 10);
}

TEST_CASE("the stop flag ends a campaign between trials, keeping every finished one") {
  const auto dir = league_test::TempDir("speed-stop");
  auto store = league::SpeedStore::OpenForWriting((dir / "s.db").string());
  const auto c = store.FindOrCreateCampaign(Config(), "b");
  const auto trials = store.PlanTrials(c.id, Plan(Config(), kForwardLeft, 2));
  std::atomic<bool> stop{false};
  auto options = Options();
  options.stop = &stop;
  FakeRunner inner;
  int calls = 0;
  const auto summary = league::PlayMissingSpeedTrials(
      store, trials,
      [&](const league::SpeedTrial& t) {
        if (++calls == 3) stop.store(true);  // Ctrl-C during the third trial
        return inner(t);
      },
      options, NullLog());
  CHECK(summary.interrupted);
  CHECK(summary.played == 3);
  int stored = 0;
  for (const auto& t : trials) stored += store.Result(t.id) ? 1 : 0;
  CHECK(stored == 3);
}

TEST_CASE("a campaign with other settings for the same walk and profile is refused") {
  const auto dir = league_test::TempDir("speed-refuse");
  auto store = league::SpeedStore::OpenForWriting((dir / "s.db").string());
  const auto first = store.FindOrCreateCampaign(Config(), "b");
  CHECK(store.FindOrCreateCampaign(Config(), "other build").id == first.id);  // resume
  SECTION("seed") {
    auto c = Config();
    c.seed = 8;
    CHECK_THROWS_WITH(store.FindOrCreateCampaign(c, "b"),
                      Catch::Contains("--seed 8 differs from the stored seed 7") &&
                          Catch::Contains("walk `initial` (fast profile)") &&
                          Catch::Contains("another --db"));
  }
  SECTION("seconds and stand seconds") {
    auto c = Config();
    c.seconds = 10.0;
    c.stand_seconds = 1.0;
    CHECK_THROWS_WITH(store.FindOrCreateCampaign(c, "b"),
                      Catch::Contains("--seconds 10 differs from the stored 1") &&
                          Catch::Contains("--stand-seconds 1 differs from the stored 0.2"));
  }
  SECTION("the walk changed") {
    auto c = Config();
    c.walk_hash = "ffffffffffffffff";
    c.walk_source = "params/sets/initial.toml";
    CHECK_THROWS_WITH(store.FindOrCreateCampaign(c, "b"),
                      Catch::Contains("--walk `params/sets/initial.toml`") &&
                          Catch::Contains("ffffffffffffffff") &&
                          Catch::Contains("00112233445566ff"));
  }
  SECTION("another profile or another walk is another campaign") {
    auto faithful = Config();
    faithful.profile = "faithful";
    faithful.seed = 99;
    CHECK(store.FindOrCreateCampaign(faithful, "b").id != first.id);
    CHECK(store.FindOrCreateCampaign(Config("sprint"), "b").id != first.id);
    CHECK(store.Campaigns().size() == 3);
  }
  try {
    auto c = Config();
    c.seed = 8;
    store.FindOrCreateCampaign(c, "b");
  } catch (const core::Error& e) {
    CHECK(e.kind() == core::ErrorKind::kUsage);
  }
}

TEST_CASE("speed campaigns and a league share one store file") {
  const auto dir = league_test::TempDir("speed-shared");
  const std::string path = (dir / "holowalk.db").string();
  league::LeagueConfig league_config;
  league_config.name = "shared";
  league_config.agents = {"A", "B"};
  league_config.games_per_pairing = 2;
  league::LeagueStore::Create(path, league_config, "b");
  {
    auto speeds = league::SpeedStore::OpenForWriting(path);
    const auto c = speeds.FindOrCreateCampaign(Config(), "b");
    speeds.PlanTrials(c.id, Plan(Config(), kForwardLeft, 1));
  }
  auto league_store = league::LeagueStore::Open(path, true);
  CHECK(league_store.Counts().scheduled == 2);
  auto speeds = league::SpeedStore::OpenForReading(path);
  CHECK(speeds.Campaigns().size() == 1);
}

TEST_CASE("opening a file without speeds for reading names it and says what it holds") {
  const auto dir = league_test::TempDir("speed-open");
  const std::string missing = (dir / "missing.db").string();
  CHECK_THROWS_WITH(league::SpeedStore::OpenForReading(missing),
                    Catch::Contains(missing) && Catch::Contains("no such file") &&
                        Catch::Contains("holowalk speed --walk W --db"));
  const std::string league_path = (dir / "league.db").string();
  league::LeagueConfig config;
  config.name = "l";
  config.agents = {"A", "B"};
  league::LeagueStore::Create(league_path, config, "b");
  CHECK_THROWS_WITH(league::SpeedStore::OpenForReading(league_path),
                    Catch::Contains(league_path) && Catch::Contains("holds no speed campaign") &&
                        Catch::Contains("a league"));
}

TEST_CASE("holowalk speed --db stores the trials, prints the same table and resumes",
          "[app][speed]") {
  const auto dir = league_test::TempDir("speed-cli");
  const std::string db = (dir / "speeds.db").string();
  const std::string args =
      "speed --walk initial --direction forward --direction left --stand-seconds 0.2 ";
  const auto plain = league_test::RunHolowalk(dir, args + "--seconds 1 --trials 2");
  REQUIRE(plain.status == 0);
  const auto stored = league_test::RunHolowalk(dir, args + "--seconds 1 --trials 2 --db " + db);
  REQUIRE(stored.status == 0);
  CHECK(stored.out == plain.out);  // the table is the same with and without a store
  CHECK_THAT(stored.err, Catch::Contains("0 of 4 trials stored, 4 to play"));
  CHECK_THAT(stored.err, Catch::Contains("ETA"));
  const auto again = league_test::RunHolowalk(dir, args + "--seconds 1 --trials 2 --db " + db);
  REQUIRE(again.status == 0);
  CHECK(again.out == plain.out);
  CHECK_THAT(again.err, Catch::Contains("4 of 4 trials stored, 0 to play"));
  const auto more = league_test::RunHolowalk(dir, args + "--seconds 1 --trials 3 --db " + db);
  REQUIRE(more.status == 0);
  CHECK_THAT(more.err, Catch::Contains("4 of 6 trials stored, 2 to play"));
  const auto refused = league_test::RunHolowalk(dir, args + "--seconds 2 --trials 2 --db " + db);
  CHECK(refused.status == 2);
  CHECK_THAT(refused.err,
             Catch::Contains("--seconds 2 differs from the stored 1") && Catch::Contains(db));
  const auto json_plain = league_test::RunHolowalk(dir, args + "--seconds 1 --trials 3 --json");
  const auto json_stored =
      league_test::RunHolowalk(dir, args + "--seconds 1 --trials 3 --json --db " + db);
  REQUIRE(json_stored.status == 0);
  CHECK(json_stored.out == json_plain.out);
}
