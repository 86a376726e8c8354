#include "reports/learning_report.h"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <system_error>

#include <boost/process/child.hpp>
#include <boost/process/io.hpp>
#include <boost/process/pipe.hpp>
#include <boost/process/search_path.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/text.h"
#include "params/learn_store.h"

namespace reports {
namespace {

namespace bp = boost::process;
namespace fs = std::filesystem;
using nlohmann::json;

json Number(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

std::string Num(double value) {
  return std::isfinite(value) ? fmt::format("{}", value) : std::string();
}

std::string Short(double value) {
  return std::isfinite(value) ? fmt::format("{:.4g}", value) : std::string("n/a");
}

json WeightsJson(const params::RewardWeights& w) {
  return {{"forward", w.forward}, {"backward", w.backward}, {"sideways", w.sideways}};
}

// ---- tables ----------------------------------------------------------------------------------

Table NumbersCsv(const std::vector<LearningRun>& runs) {
  Table t;
  t.header = {"run",
              "store",
              "task",
              "weighting",
              "generation",
              "best_fitness",
              "mean_fitness",
              "best_so_far_fitness",
              "best_so_far_generation",
              "sigma",
              "evaluations",
              "failed",
              "invalid",
              "physics",
              "weights_fw",
              "weights_bw",
              "weights_sw",
              "recorded_fw",
              "recorded_bw",
              "recorded_sw",
              "wall_s"};
  for (const auto& run : runs) {
    for (const auto& g : run.generations) {
      t.rows.push_back({run.label,
                        run.path,
                        run.task,
                        run.weighting,
                        fmt::format("{}", g.generation),
                        Num(g.best_fitness),
                        Num(g.mean_fitness),
                        Num(g.best_so_far_fitness),
                        fmt::format("{}", g.best_so_far_generation),
                        Num(g.sigma),
                        fmt::format("{}", g.evaluations),
                        fmt::format("{}", g.failed),
                        fmt::format("{}", g.invalid),
                        fmt::format("{}", g.physics),
                        Num(g.used.forward),
                        Num(g.used.backward),
                        Num(g.used.sideways),
                        g.recorded ? Num(g.recorded->forward) : "",
                        g.recorded ? Num(g.recorded->backward) : "",
                        g.recorded ? Num(g.recorded->sideways) : "",
                        Num(g.wall_s)});
    }
  }
  return t;
}

std::vector<Table> NumbersTables(const std::vector<LearningRun>& runs) {
  std::vector<Table> tables;
  for (const auto& run : runs) {
    Table t;
    t.title = fmt::format(
        "Learning run \"{}\": task {} ({} weights), population {}, {} of {} "
        "generations, {} trial(s), seed {}, {} profile",
        run.label, run.task, run.weighting, run.population, run.generations.size(),
        run.generations_planned, run.trials, run.seed, run.profile);
    t.header = {"generation",      "best",  "mean",        "best so far",
                "from generation", "sigma", "evaluations", "failed"};
    const bool weights = run.HasWeights();
    if (weights) {
      for (const char* h : {"used fw", "used bw", "used sw", "chosen fw", "chosen bw", "chosen sw"})
        t.header.push_back(h);
    }
    t.left_columns = 0;
    for (const auto& g : run.generations) {
      std::vector<std::string> row{fmt::format("{}", g.generation),
                                   Short(g.best_fitness),
                                   Short(g.mean_fitness),
                                   Short(g.best_so_far_fitness),
                                   fmt::format("{}", g.best_so_far_generation),
                                   Short(g.sigma),
                                   fmt::format("{}", g.evaluations),
                                   fmt::format("{}", g.failed)};
      if (weights) {
        for (double w : {g.used.forward, g.used.backward, g.used.sideways, g.recorded->forward,
                         g.recorded->backward, g.recorded->sideways})
          row.push_back(fmt::format("{:.3f}", w));
      }
      t.rows.push_back(std::move(row));
    }
    t.notes.push_back(fmt::format("Store {}, build {}.", run.path, run.build));
    if (weights) {
      t.notes.push_back(
          "used: the reward weights of the generation's fitness; chosen: the weights its rule "
          "picked from its results (dynamic runs use them next; static runs record what the "
          "dynamic rule would have picked).");
    }
    tables.push_back(std::move(t));
  }
  return tables;
}

json NumbersJson(const std::vector<LearningRun>& runs) {
  json out = json::array();
  for (const auto& run : runs) {
    json generations = json::array();
    for (const auto& g : run.generations) {
      generations.push_back(
          {{"generation", g.generation},
           {"best_fitness", Number(g.best_fitness)},
           {"mean_fitness", Number(g.mean_fitness)},
           {"best_so_far_fitness", Number(g.best_so_far_fitness)},
           {"best_so_far_generation", g.best_so_far_generation},
           {"sigma", Number(g.sigma)},
           {"evaluations", g.evaluations},
           {"failed", g.failed},
           {"invalid", g.invalid},
           {"physics", g.physics},
           {"weights_used", WeightsJson(g.used)},
           {"weights_recorded", g.recorded ? WeightsJson(*g.recorded) : json(nullptr)},
           {"wall_s", Number(g.wall_s)}});
    }
    out.push_back({{"label", run.label},
                   {"store", run.path},
                   {"task", run.task},
                   {"reward", run.reward},
                   {"weighting", run.weighting},
                   {"policy", run.policy},
                   {"course", run.course.empty() ? json(nullptr) : json(run.course)},
                   {"population", run.population},
                   {"generations_planned", run.generations_planned},
                   {"trials", run.trials},
                   {"seed", run.seed},
                   {"profile", run.profile},
                   {"build", run.build},
                   {"generations", generations}});
  }
  return {{"report", "learning"}, {"runs", out}};
}

// ---- gnuplot ---------------------------------------------------------------------------------

// A gnuplot double-quoted string.
std::string Quoted(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string Datum(double value) {
  return std::isfinite(value) ? fmt::format("{:.17g}", value) : "NaN";
}

// Colour-blind safe (Okabe-Ito), one per run.
const std::vector<std::string> kRunColours = {"#0072b2", "#d55e00", "#009e73", "#cc79a7",
                                              "#e69f00", "#56b4e9", "#000000", "#f0e442"};
// Forward, backward, sideways in Figure 5.
const std::vector<std::string> kDirectionColours = {"#0072b2", "#d55e00", "#009e73"};

std::string Header(int width, int height, const std::string& svg_path) {
  return fmt::format(
      "# Drawn by holowalk report learning (reports/learning_report.cpp).\n"
      "set terminal svg size {},{} dynamic noenhanced font \"sans,12\" background rgb \"white\"\n"
      "set encoding utf8\n"
      "set output {}\n",
      width, height, Quoted(svg_path));
}

// Whole-generation tics when gnuplot would otherwise put tics between generations.
std::string XTics(const std::vector<const LearningRun*>& runs) {
  std::size_t longest = 0;
  for (const auto* r : runs) longest = std::max(longest, r->generations.size());
  return longest <= 10 ? "set xtics 1\n" : "";
}

std::string FitnessScript(const std::vector<LearningRun>& runs, const std::string& svg_path) {
  std::string s = Header(900, 560 + 20 * static_cast<int>(runs.size()), svg_path);
  for (std::size_t r = 0; r < runs.size(); ++r) {
    s += fmt::format("$run{} << EOD\n# generation best_so_far generation_best\n", r + 1);
    for (const auto& g : runs[r].generations) {
      s += fmt::format("{} {} {}\n", g.generation, Datum(g.best_so_far_fitness),
                       Datum(g.best_fitness));
    }
    s += "EOD\n";
  }
  s += "set title \"Best fitness across generations of CMA-ES (Figure 4)\"\n"
       "set xlabel \"generation\"\n"
       "set ylabel \"fitness\"\n"
       "set key below\n"
       "set grid\n";
  std::vector<const LearningRun*> all;
  for (const auto& r : runs) all.push_back(&r);
  s += XTics(all) + "plot ";
  std::vector<std::string> series;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const std::string& colour = kRunColours[r % kRunColours.size()];
    series.push_back(fmt::format("$run{} using 1:2 with lines lw 2 dt 1 lc rgb \"{}\" title {}",
                                 r + 1, colour, Quoted(runs[r].label + ": best so far")));
    series.push_back(fmt::format("$run{} using 1:3 with lines lw 1 dt 2 lc rgb \"{}\" title {}",
                                 r + 1, colour, Quoted(runs[r].label + ": generation best")));
  }
  s += core::Join(series, ", \\\n     ") + "\n";
  return s;
}

std::string WeightsScript(const std::vector<const LearningRun*>& runs,
                          const std::string& svg_path) {
  const int n = static_cast<int>(runs.size());
  std::string s = Header(std::max(560, 420 * n), 480, svg_path);
  for (std::size_t r = 0; r < runs.size(); ++r) {
    s += fmt::format("$weights{} << EOD\n# generation forward backward sideways\n", r + 1);
    for (const auto& g : runs[r]->generations) {
      s += fmt::format("{} {} {} {}\n", g.generation, Datum(g.recorded->forward),
                       Datum(g.recorded->backward), Datum(g.recorded->sideways));
    }
    s += "EOD\n";
  }
  s += fmt::format(
      "set multiplot layout 1,{} title \"Directional reward weights chosen after each generation "
      "(Figure 5)\\nstatic runs: what the dynamic rule would choose, not used\"\n"
      "set xlabel \"generation\"\n"
      "set ylabel \"weight\"\n"
      "set yrange [0:1]\n"
      "set key top right\n"
      "set grid\n"
      "{}",
      n, XTics(runs));
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const LearningRun& run = *runs[r];
    const std::string title = run.weighting == "static"
                                  ? run.label + " (static: for comparison, not used)"
                                  : run.label + " (" + run.weighting + ")";
    s += fmt::format("set title {}\nplot ", Quoted(title));
    std::vector<std::string> series;
    const char* names[] = {"forward", "backward", "sideways"};
    for (int d = 0; d < 3; ++d) {
      series.push_back(fmt::format("$weights{} using 1:{} with lines lw 2 lc rgb \"{}\" title {}",
                                   r + 1, d + 2, kDirectionColours[d], Quoted(names[d])));
    }
    s += core::Join(series, ", \\\n     ") + "\n";
  }
  s += "unset multiplot\n";
  return s;
}

}  // namespace

bool LearningRun::HasWeights() const {
  if (generations.empty()) return false;
  for (const auto& g : generations)
    if (!g.recorded) return false;
  return true;
}

LearningRun LoadLearningRun(const std::string& path) {
  params::LearnStore store = params::LearnStore::OpenForReading(
      path, fmt::format("`report learning` reads a store written by `holowalk learn --task T --db {}`",
                        path));
  const params::LearnRunRecord stored = *store.Run();
  LearningRun run;
  run.path = path;
  run.task = stored.task;
  run.reward = stored.reward;
  run.weighting = stored.weighting;
  run.policy = stored.policy;
  run.course = stored.course.value_or("");
  run.population = stored.population;
  run.generations_planned = stored.generations;
  run.trials = stored.trials;
  run.seed = stored.seed;
  run.profile = stored.profile;
  run.build = stored.build;
  for (const auto& g : store.Generations())
    run.generations.push_back(LearningGeneration{
        g.generation + 1, g.best_fitness, g.mean_fitness, g.best_so_far_fitness,
        g.best_so_far_generation + 1, g.sigma, g.evaluations, g.failed, g.invalid, g.physics,
        g.used, g.recorded, g.wall_s});
  if (run.generations.empty()) {
    throw core::UsageError(
        "--db `{}` holds the learning run of task {} but no committed generation yet; report it "
        "once `holowalk learn` has finished a generation",
        path, run.task);
  }
  return run;
}

void LabelRuns(std::vector<LearningRun>& runs) {
  auto duplicated = [&](auto label_of) {
    std::map<std::string, int> count;
    for (const auto& r : runs) ++count[label_of(r)];
    std::vector<bool> out;
    for (const auto& r : runs) out.push_back(count[label_of(r)] > 1);
    return out;
  };
  const auto by_task = duplicated([](const LearningRun& r) { return r.task; });
  for (std::size_t i = 0; i < runs.size(); ++i) {
    runs[i].label = by_task[i] ? runs[i].task + " (" + runs[i].weighting + ")" : runs[i].task;
  }
  const auto by_label = duplicated([](const LearningRun& r) { return r.label; });
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (by_label[i]) runs[i].label += ", " + fs::path(runs[i].path).stem().string();
  }
  const auto by_store = duplicated([](const LearningRun& r) { return r.label; });
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (by_store[i]) runs[i].label += fmt::format(" #{}", i + 1);
  }
}

std::string RenderLearningNumbers(Format format, const std::vector<LearningRun>& runs) {
  if (format == Format::kJson) return NumbersJson(runs).dump(2) + "\n";
  if (format == Format::kCsv) return RenderCsv(NumbersCsv(runs));
  return Render(format, NumbersTables(runs), "holowalk learning");
}

std::vector<std::string> RunsWithoutWeights(const std::vector<LearningRun>& runs) {
  std::vector<std::string> out;
  for (const auto& r : runs)
    if (!r.HasWeights()) out.push_back(fmt::format("{} ({}, task {})", r.label, r.path, r.task));
  return out;
}

std::string GnuplotScript(LearningFigure figure, const std::vector<LearningRun>& runs,
                          const std::string& svg_path) {
  HOLOWALK_CHECK(!runs.empty(), "GnuplotScript without runs");
  if (figure == LearningFigure::kFitness) return FitnessScript(runs, svg_path);
  std::vector<const LearningRun*> weighted;
  for (const auto& r : runs)
    if (r.HasWeights()) weighted.push_back(&r);
  if (weighted.empty()) {
    throw core::UsageError(
        "--weights draws Figure 5, the reward weights of modified goToTarget runs (tasks "
        "dynamicrewards, dynamicavgrewards, staticrewards, faceforward), but no --db holds "
        "them: {}",
        core::Join(RunsWithoutWeights(runs), "; "));
  }
  return WeightsScript(weighted, svg_path);
}

void DrawLearningFigure(LearningFigure figure, const std::vector<LearningRun>& runs,
                        const std::string& svg_path) {
  const fs::path out(svg_path);
  const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  if (!fs::is_directory(dir))
    throw core::UsageError("--out `{}`: the directory `{}` does not exist", svg_path, dir.string());
  static std::atomic<int> counter{0};
  const std::string tag = fmt::format("{}-{}", ::getpid(), ++counter);
  const fs::path tmp_svg = dir / fmt::format(".{}.{}.tmp", out.filename().string(), tag);
  const fs::path script = fs::temp_directory_path() / fmt::format("holowalk-plot-{}.gp", tag);
  {
    std::ofstream s(script);
    s << GnuplotScript(figure, runs, tmp_svg.string());
    if (!s) throw core::RuntimeError("cannot write the gnuplot script `{}`", script.string());
  }
  const char* env = std::getenv("HOLOWALK_GNUPLOT");
  const std::string name = env && *env ? env : "gnuplot";
  boost::filesystem::path exe =
      name.find('/') != std::string::npos ? boost::filesystem::path(name) : bp::search_path(name);
  auto cleanup = [&] {
    std::error_code ec;
    fs::remove(script, ec);
    fs::remove(tmp_svg, ec);
  };
  if (exe.empty() || !boost::filesystem::exists(exe)) {
    cleanup();
    throw core::RuntimeError(
        "report learning draws its figures with gnuplot (Debian package gnuplot-nox; "
        "scripts/setup installs it), but `{}` was not found{}; install it, or use --format "
        "csv|json for the numbers",
        name, env && *env ? " ($HOLOWALK_GNUPLOT)" : " on PATH");
  }
  bp::ipstream errors;
  std::error_code ec;
  bp::child child(exe, script.string(), bp::std_in<bp::null, bp::std_out> bp::null,
                  bp::std_err > errors, ec);
  if (ec) {
    cleanup();
    throw core::RuntimeError("cannot start gnuplot `{}`: {}", exe.string(), ec.message());
  }
  const std::string messages((std::istreambuf_iterator<char>(errors)),
                             std::istreambuf_iterator<char>());
  child.wait(ec);
  const int status = child.exit_code();
  if (ec || status != 0 || !fs::exists(tmp_svg) || fs::file_size(tmp_svg) == 0) {
    cleanup();
    throw core::RuntimeError("gnuplot `{}` failed drawing `{}` (exit status {}): {}", exe.string(),
                             svg_path, status, messages.empty() ? "no messages" : messages);
  }
  fs::rename(tmp_svg, out);
  std::error_code ignored;
  fs::remove(script, ignored);
}

}  // namespace reports
