#pragma once
// Accepted ranges of the durations the measurement protocols take (core/range.h).

#include "core/range.h"

namespace protocols {

/// A speed trial's walk (Table 2: 10 s) and its standing time before it.
inline constexpr core::Range kWalkSecondsRange{0.02, 600.0, "s"};
inline constexpr core::Range kStandSecondsRange{0.0, 60.0, "s"};
/// A course segment's duration (course v1: 2 to 20 s).
inline constexpr core::Range kSegmentSecondsRange{0.02, 600.0, "s"};

}  // namespace protocols
