#pragma once
// Accepted ranges of the counts and durations of learning (task files and `holowalk learn`
// flags; core/range.h).

#include "core/range.h"

namespace params {

/// CMA-ES lambda (paper: 150; holowalk's default 40); CMA-ES needs two to rank.
inline constexpr core::Range kPopulationRange{2, 10000, ""};
/// Generations (paper: 200; default 100).
inline constexpr core::Range kGenerationsRange{1, 100000, ""};
/// Trials per candidate, and drive-ball start poses per trial.
inline constexpr core::Range kTrialsRange{1, 1000, ""};
inline constexpr core::Range kPosesRange{1, 1000, ""};
/// A sprint's or drive-ball's measured time (paper: 10 s, 15 s).
inline constexpr core::Range kTaskSecondsRange{0.02, 600.0, "s"};
/// Concurrent evaluations (0: one per core), attempts per evaluation, an attempt's deadline
/// (0: from the simulated time).
inline constexpr core::Range kJobsRange{0, 1024, ""};
inline constexpr core::Range kAttemptsRange{1, 100, ""};
inline constexpr core::Range kDeadlineSecondsRange{0, 86400, "s"};

}  // namespace params
