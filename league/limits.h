#pragma once
// Accepted ranges of a league's counts and durations (league files and `holowalk league` flags;
// core/range.h). A half's length is the world's (referee/limits.h).

#include "core/range.h"

namespace league {

/// Games per pairing (paper: 100), even: pairs swap sides.
inline constexpr core::Range kGamesPerPairingRange{2, 1000000, ""};
/// Concurrent games (0: one per core), extra attempts after an infrastructure failure, and the
/// wall-clock limit of one game attempt (a 2 x 300 s faithful game takes minutes).
inline constexpr core::Range kJobsRange{0, 1024, ""};
inline constexpr core::Range kRetriesRange{0, 100, ""};
/// (from 0.1 s: the league tests time out hanging stand-in games in 0.5 s).
inline constexpr core::Range kGameDeadlineSecondsRange{0.1, 604800, "s"};
/// Standings printed every N games (0: never); seconds between progress lines.
inline constexpr core::Range kStandingsEveryRange{0, 1000000, ""};
inline constexpr core::Range kIntervalSecondsRange{0.01, 3600, "s"};

}  // namespace league
