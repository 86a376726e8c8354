#pragma once
// Accepted ranges of the back-end settings (`--max-running` and the Slurm polling intervals of
// `league run|resume` and `learn`; core/range.h).

#include "core/range.h"

namespace exec {

/// Slurm's running limit (array throttle %N; 0: none).
inline constexpr core::Range kMaxRunningRange{0, 1000000, ""};
/// Seconds between Slurm polls and status lines; grace before a task that squeue no longer
/// lists counts as lost.
inline constexpr core::Range kIntervalSecondsRange{0.01, 3600, "s"};
inline constexpr core::Range kGraceSecondsRange{0, 86400, "s"};

}  // namespace exec
