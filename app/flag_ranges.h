#pragma once
// The accepted range of every number a flag takes: a CLI11 check that refuses what lies outside
// [lo, hi], NaN and infinities included, with one line naming the flag, the value and the
// range (exit status 2):
//   holowalk: --half-seconds: inf is outside the accepted range [0.02, 3600] s (length of one half)
// The ranges of durations, counts and sizes that files give as well (a league's half_seconds,
// a task's population) are the same constants, owned by the library that reads them.

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <string>

#include <fmt/format.h>

#include "core/range.h"

namespace app {

/// `->check(InRange(0.02, 3600, "s", "length of one half"))`.
inline CLI::Validator InRange(double lo, double hi, std::string unit, std::string meaning = {}) {
  auto check = [lo, hi, unit, meaning](std::string& text) -> std::string {
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    const bool parsed = end != text.c_str() && *end == '\0';
    if (parsed && std::isfinite(value) && value >= lo && value <= hi) return {};
    return fmt::format("{} is outside the accepted range [{}, {}]{}{}{}", text, lo, hi,
                       unit.empty() ? "" : " ", unit,
                       meaning.empty() ? "" : fmt::format(" ({})", meaning));
  };
  return CLI::Validator(check, fmt::format("[{}, {}]", lo, hi));
}

/// The same for a library's range constant (core/range.h).
inline CLI::Validator RangeCheck(const core::Range& range, std::string meaning = {}) {
  return InRange(range.lo, range.hi, std::string(range.unit), std::move(meaning));
}

}  // namespace app
