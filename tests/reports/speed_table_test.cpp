// The speeds report (reports/speed_report.h): Table 2 figures against hand-computed means,
// standard errors and falls; sideways as the mean of left and right; every format; the CLI.

#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/sqlite.h"
#include "league/speed_store.h"
#include "reports/speed_report.h"
#include "tests/app/run_command.h"

namespace {

using Catch::Detail::Approx;

league::SpeedCampaign Campaign(const std::string& walk = "dyn") {
  league::SpeedCampaign c;
  c.id = 1;
  c.config.walk = walk;
  c.config.walk_kind = "set";
  c.config.walk_hash = "abcdef0123456789";
  c.config.walk_source = walk;
  c.config.profile = "fast";
  c.config.seed = 3;
  c.config.seconds = 10.0;
  c.config.stand_seconds = 1.0;
  c.build = "holowalk test";
  return c;
}

std::int64_t g_next_id = 1;

// A trial of `direction` with index `index`: played (speed, fell) unless status is "pending".
league::SpeedTrialRow Trial(const std::string& direction, double deg, int index, double speed,
                            bool fell = false, const std::string& status = league::kSpeedStatusOk) {
  league::SpeedTrialRow row;
  row.trial.id = g_next_id++;
  row.trial.campaign_id = 1;
  row.trial.plan = {direction, deg, direction == "turn", index, 100u + static_cast<unsigned>(index),
                    "dyn",     "aa"};
  if (status == "pending") return row;
  league::SpeedTrialRecord r;
  r.status = status;
  r.build = "holowalk test";
  r.result.speed_m_s = speed;
  r.result.turn_rate_deg_s = direction == "turn" ? speed : 0.0;
  r.result.distance_m = speed * 10.0;
  r.result.drift_m = 0.01 * index;
  r.result.falls = fell ? 1 : 0;
  if (status == league::kSpeedStatusAborted) {
    r.result.physics_failure = true;
    r.result.error = "physics: NaN in the torso position";
  }
  row.record = r;
  return row;
}

// forward 0.40 (fell), 0.44, 0.42; backward 0.50, 0.54, an aborted one and a pending one;
// left 0.30, 0.34; right 0.20, 0.28 (fell); turn 60, 64 deg/s.
std::vector<league::SpeedTrialRow> HandTrials() {
  return {Trial("forward", 0, 0, 0.40, true),
          Trial("forward", 0, 1, 0.44),
          Trial("forward", 0, 2, 0.42),
          Trial("backward", 180, 0, 0.50),
          Trial("backward", 180, 1, 0.54),
          Trial("backward", 180, 2, 9.99, false, league::kSpeedStatusAborted),
          Trial("backward", 180, 3, 0.0, false, "pending"),
          Trial("left", 90, 0, 0.30),
          Trial("left", 90, 1, 0.34),
          Trial("right", -90, 0, 0.20),
          Trial("right", -90, 1, 0.28, true),
          Trial("turn", 0, 0, 60.0),
          Trial("turn", 0, 1, 64.0)};
}

std::vector<std::vector<std::string>> ParseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream l(line);
    while (std::getline(l, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("holowalk-speeds-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace

TEST_CASE("Table 2 figures match hand-computed means, standard errors and falls") {
  const auto s = reports::ComputeCampaignSpeeds(Campaign(), HandTrials());
  const auto* forward = s.Find("forward");
  REQUIRE(forward);
  // 0.40, 0.44, 0.42: mean 0.42; deviations -0.02, 0.02, 0: s^2 = 0.0008 / 2 = 0.0004, s = 0.02;
  // se = 0.02 / sqrt(3) = 0.011547.
  CHECK(forward->speed.n == 3);
  CHECK(forward->speed.mean == Approx(0.42));
  CHECK(forward->speed.sd == Approx(0.02));
  CHECK(forward->speed.se == Approx(0.02 / std::sqrt(3.0)));
  CHECK(forward->falls == 1);
  CHECK(forward->trials == 3);
  CHECK(reports::SpeedCell(*forward) == "0.420 (.012) 1/3");
  // Backward: the aborted trial is out of the figures, the pending one counted apart.
  const auto* backward = s.Find("backward");
  REQUIRE(backward);
  CHECK(backward->speed.n == 2);
  CHECK(backward->speed.mean == Approx(0.52));
  CHECK(backward->speed.se == Approx(0.02));  // s = 0.02 sqrt(2), se = s / sqrt(2)
  CHECK(backward->aborted == 1);
  CHECK(backward->pending == 1);
  CHECK(reports::SpeedCell(*backward) == "0.520 (.020) 0/2");
  REQUIRE(s.aborted.size() == 1);
  CHECK(s.pending == 1);
  // Turn in deg/s: 60, 64: mean 62, se 2.
  const auto* turn = s.Find("turn");
  REQUIRE(turn);
  CHECK(turn->turn);
  CHECK(reports::SpeedCell(*turn) == "62.0 (2.0) 0/2");
}

TEST_CASE("sideways is the mean of left and right, paired by trial") {
  const auto s = reports::ComputeCampaignSpeeds(Campaign(), HandTrials());
  REQUIRE(s.sideways);
  const auto& sw = *s.sideways;
  const auto* left = s.Find("left");
  const auto* right = s.Find("right");
  REQUIRE(left);
  REQUIRE(right);
  // Left mean 0.32, right mean 0.24: sideways 0.28 = (0.32 + 0.24) / 2.
  CHECK(sw.speed.mean == Approx((left->speed.mean + right->speed.mean) / 2.0));
  CHECK(sw.speed.mean == Approx(0.28));
  // Pair means 0.25 and 0.31: s = 0.06 / sqrt(2), se = s / sqrt(2) = 0.03.
  CHECK(sw.speed.n == 2);
  CHECK(sw.speed.se == Approx(0.03));
  CHECK(sw.falls == 1);
  CHECK(sw.trials == 4);
  CHECK(sw.unpaired == 0);
  CHECK(reports::SpeedCell(sw) == "0.280 (.030) 1/4");

  SECTION("a trial without its partner is left out of sideways and counted") {
    auto trials = HandTrials();
    trials.push_back(Trial("right", -90, 2, 0.90));
    const auto t = reports::ComputeCampaignSpeeds(Campaign(), trials);
    REQUIRE(t.sideways);
    CHECK(t.sideways->unpaired == 1);
    CHECK(t.sideways->speed.mean == Approx(0.28));
    CHECK(t.Find("right")->speed.n == 3);
  }
  SECTION("no sideways without both halves") {
    std::vector<league::SpeedTrialRow> only_left = {Trial("left", 90, 0, 0.3)};
    CHECK_FALSE(reports::ComputeCampaignSpeeds(Campaign(), only_left).sideways);
  }
}

TEST_CASE("the speeds report renders in every format") {
  std::vector<reports::CampaignSpeeds> campaigns = {
      reports::ComputeCampaignSpeeds(Campaign("dyn"), HandTrials()),
      reports::ComputeCampaignSpeeds(Campaign("other"),
                                     {Trial("forward", 0, 0, 0.70), Trial("forward", 0, 1, 0.72)})};
  const std::string text = reports::RenderSpeedReport(reports::Format::kText, campaigns, "x.db");
  CHECK_THAT(text, Catch::Contains("Table 2"));
  CHECK_THAT(text, Catch::Contains("0.420 (.012) 1/3"));
  CHECK_THAT(text, Catch::Contains("0.280 (.030) 1/4"));
  CHECK_THAT(text, Catch::Contains("physics: NaN in the torso position"));  // aborted, listed
  CHECK_THAT(text, Catch::Contains("1 trial(s) not played yet"));
  CHECK_THAT(text, Catch::Contains("0.710 (.010) 0/2"));
  for (auto format :
       {reports::Format::kMarkdown, reports::Format::kLatex, reports::Format::kHtml}) {
    const std::string out = reports::RenderSpeedReport(format, campaigns, "x.db");
    CHECK_THAT(out, Catch::Contains("0.420 (.012) 1/3"));
    CHECK_THAT(out, Catch::Contains("other"));
  }
  CHECK_THAT(reports::RenderSpeedReport(reports::Format::kLatex, campaigns, "x.db"),
             Catch::Contains("\\begin{tabular}"));

  const auto csv = ParseCsv(reports::RenderSpeedReport(reports::Format::kCsv, campaigns, "x.db"));
  REQUIRE(csv.size() >= 2);
  const auto& header = csv.front();
  auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  bool found_sideways = false;
  for (const auto& row : csv) {
    if (row.size() != header.size() || row[column("walk")] != "dyn") continue;
    if (row[column("direction")] == "sideways") {
      found_sideways = true;
      CHECK(std::stod(row[column("mean")]) == Approx(0.28));
      CHECK(std::stod(row[column("se")]) == Approx(0.03));
      CHECK(row[column("falls")] == "1");
      CHECK(row[column("trials")] == "4");
    }
  }
  CHECK(found_sideways);

  const auto j =
      nlohmann::json::parse(reports::RenderSpeedReport(reports::Format::kJson, campaigns, "x.db"));
  CHECK(j["report"] == "speeds");
  REQUIRE(j["walks"].size() == 2);
  CHECK(j["walks"][0]["sideways"]["speed"]["mean"].get<double>() == Approx(0.28));
  CHECK(j["walks"][0]["directions"][0]["speed"]["se"].get<double>() ==
        Approx(0.02 / std::sqrt(3.0)));
  CHECK(j["walks"][0]["aborted"].size() == 1);
  CHECK(j["walks"][1]["sideways"].is_null());
}

TEST_CASE("report speeds names the file and what it expects when it holds no speeds",
          "[app][report]") {
  const auto dir = TempDir("cli");
  SECTION("missing file") {
    const std::string missing = (dir / "nothing.db").string();
    const auto r = RunHolowalk("report speeds --db " + missing);
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Contains(missing) && Catch::Contains("no such file") &&
                          Catch::Contains("holowalk speed --walk W --db"));
  }
  SECTION("a store without speeds") {
    const std::string other = (dir / "other.db").string();
    {
      core::Database db(other);
      db.Execute("CREATE TABLE learn_run (id INTEGER PRIMARY KEY)");
    }
    const auto r = RunHolowalk("report speeds --db " + other);
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Contains(other) && Catch::Contains("holds no speed campaign") &&
                          Catch::Contains("a learning run"));
  }
  SECTION("svg is only for learning, an unknown kind gets a suggestion") {
    const auto svg = RunHolowalk("report speeds --format svg --db x.db");
    CHECK(svg.status == 2);
    CHECK_THAT(svg.err, Catch::Contains("--format svg") && Catch::Contains("report learning"));
    const auto kind = RunHolowalk("report speed --db x.db");
    CHECK(kind.status == 2);
    CHECK_THAT(kind.err, Catch::Contains("did you mean `speeds`"));
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("report speeds reads what speed --db stored", "[app][report]") {
  const auto dir = TempDir("e2e");
  const std::string db = (dir / "speeds.db").string();
  const auto played =
      RunHolowalk("speed --walk initial --trials 2 --seconds 1 --stand-seconds 0.2 --db " + db);
  REQUIRE(played.status == 0);
  const auto r = RunHolowalk("report speeds --format json --db " + db);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["walks"].size() == 1);
  const auto& walk = j["walks"][0];
  CHECK(walk["walk"] == "initial");
  CHECK(walk["directions"].size() == 4);
  for (const auto& d : walk["directions"]) CHECK(d["speed"]["n"] == 2);
  // The speed table's sideways row and the report's agree.
  std::istringstream table(played.out);
  std::string line, sideways_line;
  while (std::getline(table, line))
    if (line.rfind("sideways", 0) == 0) sideways_line = line;
  REQUIRE_FALSE(sideways_line.empty());
  std::istringstream words(sideways_line);
  std::string label;
  double mean = 0;
  words >> label >> mean;
  CHECK(walk["sideways"]["speed"]["mean"].get<double>() == Approx(mean).margin(0.0005));
  std::filesystem::remove_all(dir);
}

TEST_CASE("an agent's row names the sets its rule chose, and Final's positioning caveat") {
  auto final_agent = Campaign("Final");
  final_agent.config.walk_kind = "agent";
  final_agent.config.switching = "final";
  auto forward = Trial("forward", 0, 0, 0.7);
  forward.trial.plan.set_name = "sprint";
  auto left = Trial("left", 90, 0, 0.2);
  left.trial.plan.set_name = "goToTarget";
  const auto s = reports::ComputeCampaignSpeeds(final_agent, {forward, left});
  const std::string text = reports::RenderSpeedReport(reports::Format::kText, {s}, "x.db");
  CHECK_THAT(text, Catch::Contains("forward: sprint, left: goToTarget"));
  CHECK_THAT(text, Catch::Contains("positioning set does not engage"));
  auto single = Campaign("Fast");
  single.config.walk_kind = "agent";
  single.config.switching = "single";
  const auto t = reports::ComputeCampaignSpeeds(single, {Trial("forward", 0, 0, 0.7)});
  CHECK_THAT(reports::RenderSpeedReport(reports::Format::kText, {t}, "x.db"),
             Catch::Contains("walks with its one set `dyn`") &&
                 !Catch::Contains("positioning set does not engage"));
}
