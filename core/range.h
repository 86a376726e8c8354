#pragma once
// Accepted ranges of the numbers users give (durations, counts, sizes), for flags and files
// alike: one constant per quantity, owned by the library that reads it (referee/limits.h,
// params/limits.h, league/limits.h), checked with one message shape.

#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace core {

struct Range {
  double lo = 0;
  double hi = 0;
  std::string_view unit;  ///< "s", "" for counts
  bool Contains(double value) const { return std::isfinite(value) && value >= lo && value <= hi; }
};

/// nullopt when `value` lies in `range`; else "`what` = VALUE is outside the accepted range
/// [lo, hi] unit" (NaN and infinities are outside every range).
inline std::optional<std::string> RangeProblem(std::string_view what, double value,
                                               const Range& range) {
  if (range.Contains(value)) return std::nullopt;
  return fmt::format("{} = {} is outside the accepted range [{}, {}]{}{}", what, value, range.lo,
                     range.hi, range.unit.empty() ? "" : " ", range.unit);
}

}  // namespace core
