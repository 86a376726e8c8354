#pragma once
// The back-end flags of the commands that run worker processes (`league run|resume`, `learn`):
// --backend local|slurm and the Slurm settings beside it, declared once here and turned into
// one exec::BackendOptions (checked, before anything is opened or written).

#include <CLI/CLI.hpp>

#include <string>

#include "exec/backend.h"

namespace app {

struct BackendFlags {
  std::string backend = "local";
  exec::BackendOptions options;  ///< every other back-end flag writes here directly
};

/// How the flags' help speaks of the command's jobs.
struct BackendFlagWords {
  const char* jobs;          ///< plural: "games", "evaluations"
  const char* job;           ///< singular: "game", "evaluation"
  const char* slurm_shape;   ///< "an array job", "one array job per generation"
  const char* time_default;  ///< where the task time limit comes from by default
};

/// Adds --backend, --max-running, --partition, --time-limit, --sbatch-option, --results and the
/// hidden Slurm polling intervals to `cmd`.
void AddBackendFlags(CLI::App* cmd, BackendFlags& flags, const BackendFlagWords& words);

/// The back-end the flags choose, checked (usage errors name the flag and what is accepted);
/// the Slurm tasks run this very executable.
exec::BackendOptions BackendFrom(const BackendFlags& flags);

}  // namespace app
