// holowalk slurm-task MANIFEST: the body of one Slurm array task (exec/slurm.h). Runs the task
// SLURM_ARRAY_TASK_ID of the manifest the Slurm back-end wrote (the same worker command the
// local pool runs: `holowalk game ...` or `holowalk evaluate`), and writes its result file
// atomically into the results directory. Not for users: the back-end submits it.

#include <string>

#include "app/commands.h"
#include "app/flag_ranges.h"
#include "exec/slurm.h"

namespace app {
namespace {

struct SlurmTaskOptions {
  std::string manifest;
  int index = -1;
};

void AddSlurmTask(CLI::App& root) {
  static SlurmTaskOptions o;
  auto* cmd = root.add_subcommand("slurm-task", "Slurm array task of the cluster back-end (internal)");
  cmd->group("");  // hidden from --help
  cmd->add_option("MANIFEST", o.manifest, "Manifest written by the Slurm back-end")->required();
  cmd->add_option("--index", o.index, "Task index (default: SLURM_ARRAY_TASK_ID)")
      ->check(InRange(0, 10000000, "", "array task index"));
  cmd->callback([] { exec::RunSlurmTask(o.manifest, o.index); });
}

}  // namespace

static CommandRegistrar registrar(/*order=*/90, AddSlurmTask);

}  // namespace app
