// holowalk evaluate: the learning worker (DESIGN 2, 6.4). Reads one evaluation job (JSON) on
// stdin, runs it, prints one record (JSON) on stdout and exits 0. Physics failures inside the
// evaluation are part of the record (scored as falls), not crashes. The formats are described
// in params/evaluation.h. `holowalk learn` runs this through its worker pool.

#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>

#include "app/commands.h"
#include "app/replay_support.h"
#include "core/error.h"
#include "params/evaluation.h"
#include "referee/replay_recorder.h"

namespace app {
namespace {

struct EvaluateOptions {
  std::string job_file;
  bool pretty = false;
  ReplayOutput replay;
};

void RunEvaluate(const EvaluateOptions& o) {
  std::string text;
  if (o.job_file.empty() || o.job_file == "-") {
    text.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
  } else {
    std::ifstream in(o.job_file);
    if (!in) throw core::UsageError("cannot read job file `{}`", o.job_file);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw core::UsageError("the evaluation job on stdin is not JSON: {}", e.what());
  }
  const auto job = params::JobFromJson(json);
  CheckReplayOutput(o.replay);
  std::optional<referee::ReplayRecorder> recorder;
  params::RunObserverFactory observe;
  if (!o.replay.path.empty()) {
    recorder.emplace(o.replay.hz, "course");
    observe = [&](const std::string& run) {
      recorder->StartRun(run);
      return [&](const referee::Simulation& sim) { recorder->Observe(sim, nullptr); };
    };
  }
  const auto record = params::Evaluate(job, observe);
  if (recorder) {
    referee::Replay r = recorder->Take();
    for (auto& robot : r.robots) robot.agent = job.task;
    r.title = fmt::format("task {} (seed {})", job.task, job.seed);
    r.info = {{"task", job.task}, {"task_hash", job.task_hash}, {"seed", job.seed},
              {"profile", std::string(referee::ProfileName(job.profile))},
              {"build", VersionString()}, {"record", params::RecordToJson(record)}};
    WriteReplayOutput(o.replay, r);
  }
  const auto out = params::RecordToJson(record);
  std::cout << (o.pretty ? out.dump(2) : out.dump()) << "\n";
  std::cout.flush();
}

void AddEvaluate(CLI::App& root) {
  static EvaluateOptions options;
  auto* cmd = root.add_subcommand(
      "evaluate",
      "Learning worker: read one evaluation job (JSON) on stdin, print one record (JSON)");
  cmd->add_option("--job", options.job_file, "Read the job from this file instead of stdin");
  cmd->add_flag("--pretty", options.pretty, "Indent the record");
  cmd->add_option("--replay", options.replay.path,
                  "Also record the job's runs (one after another) to this replay file");
  AddReplayFlags(cmd, options.replay, /*formats=*/false);
  cmd->callback([] { RunEvaluate(options); });
}

}  // namespace

static CommandRegistrar registrar(/*order=*/35, AddEvaluate);

}  // namespace app
