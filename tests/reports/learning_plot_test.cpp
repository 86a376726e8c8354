// The learning report (reports/learning_report.h): reading learning stores, the per-generation
// numbers, Figures 4 and 5 as SVG drawn by gnuplot (parsed as XML: one <g id="gnuplot_plot_*">
// with its path per series, the axis labels), and the CLI's errors.

#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <functional>
#include <sstream>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/sqlite.h"
#include "params/learn_store.h"
#include "reports/learning_report.h"
#include "tests/app/run_command.h"

namespace {

using Catch::Detail::Approx;
namespace pt = boost::property_tree;

std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("holowalk-learning-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// A store of task `task` with `generations` generations: best fitness 10 + g (g from 0), best so
// far the running maximum of a zig-zag, mean 5 + g; with weights, recorded (0.5, 0.3, 0.2)
// shifted by 0.01 g.
std::string WriteStore(const std::filesystem::path& path, const std::string& task,
                       const std::string& weighting, int generations, bool weights) {
  core::Database db(path.string());
  params::CreateLearnSchema(db);
  db.Run(
      "INSERT INTO learn_run VALUES (1, ?, 'tasks/x.toml', 'h', 'text', NULL, NULL, 'course', "
      "?, ?, 'turn-toward', 'walk', 'initial', 'h2', 'a,b', 40, 100, 1, 5, 'fast', "
      "'holowalk test', 1, '2026-12-13T00:00:00Z')",
      task, weights ? "modified" : "goToTarget", weighting);
  double best_so_far = -1e9;
  for (int g = 0; g < generations; ++g) {
    const double best = 10.0 + g + (g % 2 == 0 ? 0.0 : -3.0);
    best_so_far = std::max(best_so_far, best);
    const double d = 0.01 * g;
    db.Run(
        "INSERT INTO learn_generation VALUES (?, 'state', 0.3333, 0.3333, 0.3334, 0.5, 0.3, "
        "0.2, ?, ?, ?, ?, ?, ?, 0, '{}', 0.9, ?, 0, 0, 0, 12.5, 'now')",
        g, weights ? std::optional<double>(0.5 - d) : std::nullopt,
        weights ? std::optional<double>(0.3) : std::nullopt,
        weights ? std::optional<double>(0.2 + d) : std::nullopt, best, 5.0 + g, best_so_far,
        40 * (g + 1));
  }
  return path.string();
}

// Calls `visit` for every element of the tree (name, node), depth first.
void Walk(const pt::ptree& tree,
          const std::function<void(const std::string&, const pt::ptree&)>& visit) {
  for (const auto& [name, child] : tree) {
    if (name == "<xmlattr>") continue;
    visit(name, child);
    Walk(child, visit);
  }
}

struct SvgFacts {
  int plot_groups = 0;            ///< <g id="gnuplot_plot_*">
  int plot_groups_with_path = 0;  ///< of them, those with a <path> (the series' curve)
  std::vector<std::string> texts;
  bool Has(const std::string& text) const {
    return std::find(texts.begin(), texts.end(), text) != texts.end();
  }
};

SvgFacts ParseSvg(const std::string& path) {
  pt::ptree tree;
  pt::read_xml(path, tree);  // throws on malformed XML
  REQUIRE(tree.count("svg") == 1);
  SvgFacts facts;
  Walk(tree, [&](const std::string& name, const pt::ptree& node) {
    if (name == "text") facts.texts.push_back(node.get_value<std::string>());
    if (name != "g") return;
    const std::string id = node.get("<xmlattr>.id", "");
    if (id.rfind("gnuplot_plot_", 0) != 0) return;
    ++facts.plot_groups;
    bool has_path = false;
    Walk(node, [&](const std::string& n, const pt::ptree& p) {
      if (n == "path" && !p.get("<xmlattr>.d", "").empty()) has_path = true;
    });
    facts.plot_groups_with_path += has_path ? 1 : 0;
  });
  return facts;
}

}  // namespace

TEST_CASE("a learning store reads back per generation, numbered from 1") {
  const auto dir = TempDir("load");
  const auto path = WriteStore(dir / "dyn.db", "dynamicRewards", "dynamic", 4, true);
  const auto run = reports::LoadLearningRun(path);
  CHECK(run.task == "dynamicRewards");
  CHECK(run.weighting == "dynamic");
  CHECK(run.population == 40);
  CHECK(run.generations_planned == 100);
  REQUIRE(run.generations.size() == 4);
  CHECK(run.generations[0].generation == 1);
  CHECK(run.generations[1].best_fitness == Approx(8.0));
  CHECK(run.generations[1].best_so_far_fitness == Approx(10.0));
  CHECK(run.generations[3].evaluations == 160);
  REQUIRE(run.HasWeights());
  CHECK(run.generations[2].recorded->forward == Approx(0.48));
  CHECK(run.generations[2].used.sideways == Approx(0.3334));
  const auto plain =
      reports::LoadLearningRun(WriteStore(dir / "gtt.db", "goToTarget", "static", 2, false));
  CHECK_FALSE(plain.HasWeights());
}

TEST_CASE("runs are labelled by task, told apart when they share one") {
  std::vector<reports::LearningRun> runs(4);
  runs[0].task = "goToTarget";
  runs[1].task = "modified";
  runs[1].weighting = "dynamic";
  runs[2].task = "modified";
  runs[2].weighting = "static";
  runs[2].path = "/a/one.db";
  runs[3].task = "modified";
  runs[3].weighting = "static";
  runs[3].path = "/b/two.db";
  reports::LabelRuns(runs);
  CHECK(runs[0].label == "goToTarget");
  CHECK(runs[1].label == "modified (dynamic)");
  CHECK(runs[2].label == "modified (static), one");
  CHECK(runs[3].label == "modified (static), two");
}

TEST_CASE("the per-generation numbers come as csv and json") {
  const auto dir = TempDir("numbers");
  std::vector<reports::LearningRun> runs = {
      reports::LoadLearningRun(WriteStore(dir / "a.db", "dynamicRewards", "dynamic", 3, true)),
      reports::LoadLearningRun(WriteStore(dir / "b.db", "goToTarget", "static", 2, false))};
  reports::LabelRuns(runs);
  const std::string csv = reports::RenderLearningNumbers(reports::Format::kCsv, runs);
  std::istringstream in(csv);
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) ++lines;
  CHECK(lines == 1 + 3 + 2);
  CHECK_THAT(csv, Catch::StartsWith("run,store,task,weighting,generation,best_fitness"));
  const auto j =
      nlohmann::json::parse(reports::RenderLearningNumbers(reports::Format::kJson, runs));
  REQUIRE(j["runs"].size() == 2);
  CHECK(j["runs"][0]["generations"][2]["best_so_far_fitness"].get<double>() == Approx(12.0));
  CHECK(j["runs"][0]["generations"][2]["weights_recorded"]["sideways"].get<double>() ==
        Approx(0.22));
  CHECK(j["runs"][1]["generations"][0]["weights_recorded"].is_null());
  CHECK_THAT(reports::RenderLearningNumbers(reports::Format::kText, runs),
             Catch::Contains("Learning run \"dynamicRewards\""));
}

TEST_CASE("Figure 4 is an SVG with one path per series and its axis labels") {
  const auto dir = TempDir("fig4");
  std::vector<reports::LearningRun> runs = {
      reports::LoadLearningRun(WriteStore(dir / "a.db", "dynamicRewards", "dynamic", 5, true)),
      reports::LoadLearningRun(WriteStore(dir / "b.db", "goToTarget", "static", 3, false))};
  reports::LabelRuns(runs);
  const std::string svg = (dir / "fig4.svg").string();
  reports::DrawLearningFigure(reports::LearningFigure::kFitness, runs, svg);
  const auto facts = ParseSvg(svg);
  CHECK(facts.plot_groups == 4);  // best so far and generation best per run
  CHECK(facts.plot_groups_with_path == 4);
  CHECK(facts.Has("generation"));
  CHECK(facts.Has("fitness"));
  CHECK(facts.Has("dynamicRewards: best so far"));
  CHECK(facts.Has("dynamicRewards: generation best"));
  CHECK(facts.Has("goToTarget: best so far"));
  // No temporary files are left beside the figure.
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    CHECK_THAT(entry.path().filename().string(), !Catch::Contains(".tmp"));
}

TEST_CASE("Figure 5 draws the reward weights of the runs that record them") {
  const auto dir = TempDir("fig5");
  std::vector<reports::LearningRun> runs = {
      reports::LoadLearningRun(WriteStore(dir / "a.db", "dynamicRewards", "dynamic", 5, true)),
      reports::LoadLearningRun(WriteStore(dir / "s.db", "staticRewards", "static", 4, true)),
      reports::LoadLearningRun(WriteStore(dir / "g.db", "goToTarget", "static", 3, false))};
  reports::LabelRuns(runs);
  const std::string svg = (dir / "fig5.svg").string();
  reports::DrawLearningFigure(reports::LearningFigure::kWeights, runs, svg);
  const auto facts = ParseSvg(svg);
  CHECK(facts.plot_groups == 6);  // forward, backward, sideways in each of the two panels
  CHECK(facts.plot_groups_with_path == 6);
  CHECK(facts.Has("generation"));
  CHECK(facts.Has("weight"));
  CHECK(facts.Has("forward"));
  CHECK(facts.Has("sideways"));
  CHECK(facts.Has("dynamicRewards (dynamic)"));
  CHECK(facts.Has("staticRewards (static: for comparison, not used)"));
  // A run without weights alone cannot make Figure 5.
  const std::vector<reports::LearningRun> none = {runs[2]};
  CHECK_THROWS_WITH(reports::DrawLearningFigure(reports::LearningFigure::kWeights, none, svg),
                    Catch::Contains("--weights") && Catch::Contains((dir / "g.db").string()));
}

TEST_CASE("a file that is not a learning store is named with what it holds") {
  const auto dir = TempDir("errors");
  const std::string missing = (dir / "missing.db").string();
  CHECK_THROWS_WITH(reports::LoadLearningRun(missing),
                    Catch::Contains(missing) && Catch::Contains("no such file") &&
                        Catch::Contains("holowalk learn --task T --db"));
  const std::string speeds = (dir / "speeds.db").string();
  {
    core::Database db(speeds);
    db.Execute("CREATE TABLE speed_campaign (id INTEGER PRIMARY KEY)");
  }
  CHECK_THROWS_WITH(reports::LoadLearningRun(speeds),
                    Catch::Contains(speeds) && Catch::Contains("holds no learning run") &&
                        Catch::Contains("speed campaigns"));
  const auto empty = WriteStore(dir / "empty.db", "sprint", "static", 0, false);
  CHECK_THROWS_WITH(reports::LoadLearningRun(empty),
                    Catch::Contains(empty) && Catch::Contains("no committed generation") &&
                        Catch::Contains("sprint"));
}

TEST_CASE("report learning on the command line", "[app][report]") {
  const auto dir = TempDir("cli");
  const auto a = WriteStore(dir / "a.db", "dynamicRewards", "dynamic", 3, true);
  const auto b = WriteStore(dir / "b.db", "goToTarget", "static", 3, false);
  const std::string svg = (dir / "fig.svg").string();
  SECTION("Figure 4 and Figure 5") {
    const auto r = RunHolowalk("report learning --db " + a + " --db " + b + " --out " + svg);
    REQUIRE(r.status == 0);
    CHECK(ParseSvg(svg).plot_groups == 4);
    const auto w =
        RunHolowalk("report learning --weights --db " + a + " --db " + b + " --out " + svg);
    REQUIRE(w.status == 0);
    CHECK(ParseSvg(svg).plot_groups == 3);
    CHECK_THAT(w.err, Catch::Contains("leaves out") && Catch::Contains(b));
  }
  SECTION("the numbers without a plot") {
    const auto r = RunHolowalk("report learning --format json --db " + a);
    REQUIRE(r.status == 0);
    CHECK(nlohmann::json::parse(r.out)["runs"][0]["generations"].size() == 3);
  }
  SECTION("errors name the file or the flag") {
    const auto missing =
        RunHolowalk("report learning --db " + (dir / "none.db").string() + " --out " + svg);
    CHECK(missing.status == 2);
    CHECK_THAT(missing.err, Catch::Contains("none.db") && Catch::Contains("holowalk learn"));
    const auto no_out = RunHolowalk("report learning --format svg --db " + a);
    CHECK(no_out.status == 2);
    CHECK_THAT(no_out.err, Catch::Contains("--out"));
    const auto bad_format = RunHolowalk("report learning --format pdf --db " + a);
    CHECK(bad_format.status == 2);
    CHECK_THAT(bad_format.err, Catch::Contains("--format `pdf`"));
    const auto not_learning = RunHolowalk("report cross --weights --db " + a);
    CHECK(not_learning.status == 2);
    CHECK_THAT(not_learning.err, Catch::Contains("--weights"));
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("a missing gnuplot is a clear runtime error, leaving no file") {
  const auto dir = TempDir("nognuplot");
  std::vector<reports::LearningRun> runs = {
      reports::LoadLearningRun(WriteStore(dir / "a.db", "dynamicRewards", "dynamic", 2, true))};
  reports::LabelRuns(runs);
  const std::string svg = (dir / "fig.svg").string();
  struct EnvGuard {
    EnvGuard() { ::setenv("HOLOWALK_GNUPLOT", "/nonexistent/gnuplot", 1); }
    ~EnvGuard() { ::unsetenv("HOLOWALK_GNUPLOT"); }
  } guard;
  try {
    reports::DrawLearningFigure(reports::LearningFigure::kFitness, runs, svg);
    FAIL("drawn without gnuplot");
  } catch (const core::Error& e) {
    CHECK(e.kind() == core::ErrorKind::kRuntime);
    CHECK_THAT(e.what(), Catch::Contains("gnuplot-nox") &&
                             Catch::Contains("/nonexistent/gnuplot") &&
                             Catch::Contains("--format csv|json"));
  }
  CHECK_FALSE(std::filesystem::exists(svg));
  std::filesystem::remove_all(dir);
}
