#pragma once
// Accepted range of a game's half length (core/range.h).

#include "core/range.h"

namespace referee {

/// One half of a game: a cycle (0.02 s) to an hour (2011 rules: 300 s).
inline constexpr core::Range kHalfSecondsRange{0.02, 3600.0, "s"};

}  // namespace referee
