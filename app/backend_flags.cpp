#include "app/backend_flags.h"

#include <fmt/format.h>

#include "app/commands.h"
#include "app/flag_ranges.h"
#include "exec/limits.h"

namespace app {

void AddBackendFlags(CLI::App* cmd, BackendFlags& flags, const BackendFlagWords& words) {
  exec::BackendOptions& o = flags.options;
  cmd->add_option("--backend", flags.backend,
                  fmt::format("Where the {} run: local (worker processes here) or slurm ({} on a "
                              "Slurm cluster)",
                              words.jobs, words.slurm_shape))
      ->capture_default_str();
  cmd->add_option("--max-running", o.slurm.max_running,
                  fmt::format("Slurm: at most this many {} running at once (array throttle %N; "
                              "0: no limit)",
                              words.jobs))
      ->capture_default_str()
      ->check(RangeCheck(exec::kMaxRunningRange, "0: no limit"));
  cmd->add_option("--partition", o.slurm.partition,
                  "Slurm: partition (default: the cluster's default)");
  cmd->add_option("--time-limit", o.slurm.time_limit,
                  fmt::format("Slurm: time limit of one {} task, as sbatch --time takes it "
                              "(default: from {})",
                              words.job, words.time_default));
  cmd->add_option("--sbatch-option", o.slurm.sbatch_args,
                  "Slurm: an extra sbatch option, e.g. --sbatch-option=--qos=long (repeatable)")
      ->allow_extra_args(false);
  cmd->add_option("--results", o.results_dir,
                  "Slurm: results directory on a file system the nodes share (default: DB.results)");
  cmd->add_option("--slurm-poll-interval", o.poll_interval_s, "")
      ->group("")
      ->check(RangeCheck(exec::kIntervalSecondsRange));
  cmd->add_option("--slurm-lost-grace", o.lost_grace_s, "")
      ->group("")
      ->check(RangeCheck(exec::kGraceSecondsRange));
  cmd->add_option("--slurm-status-interval", o.status_interval_s, "")
      ->group("")
      ->check(RangeCheck(exec::kIntervalSecondsRange));
}

exec::BackendOptions BackendFrom(const BackendFlags& flags) {
  exec::BackendOptions options = flags.options;
  options.backend = exec::ParseBackend(flags.backend);
  options.task_runner = SelfExecutable();
  exec::CheckBackendOptions(options);
  return options;
}

}  // namespace app
