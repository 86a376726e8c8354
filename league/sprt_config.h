#pragma once
// Sequential stopping of a league's pairings (core/sprt.h): the `[sprt]` table of a league file,
// loaded through its field list. Present, it makes every pairing of distinct agents a
// sequential test of the mean goal difference per game of the pairing's first agent against its
// second, read pair by pair in schedule order; the pairing stops when the test decides, or at
// the schedule's games_per_pairing (the cap). Self-play pairings play in full.
//
//   [sprt]
//   d0_goals = 0.0    # H0: mean goal difference per game <= d0
//   d1_goals = 0.3    # H1: mean goal difference per game >= d1
//   alpha = 0.05      # P(accept H1 | difference = d0)
//   beta = 0.05       # P(accept H0 | difference = d1)

#include <string>
#include <vector>

#include "core/fields.h"
#include "core/sprt.h"

namespace league {

struct SprtSettings {
  bool enabled = false;  ///< the league file has a [sprt] table (or --sprt was given)
  double d0_goals = 0.0;
  double d1_goals = 0.3;
  double alpha = 0.05;
  double beta = 0.05;
  core::SprtHypotheses hypotheses() const { return {d0_goals, d1_goals, alpha, beta}; }
  bool operator==(const SprtSettings&) const = default;
};

inline constexpr const char* kSprtSection = "sprt";

inline constexpr core::Field<SprtSettings> kSprtFields[] = {
    {"d0_goals", &SprtSettings::d0_goals, "goals/game", -20.0, 20.0,
     "H0: the first agent's mean goal difference per game <= d0"},
    {"d1_goals", &SprtSettings::d1_goals, "goals/game", -20.0, 20.0,
     "H1: the first agent's mean goal difference per game >= d1 (> d0)"},
    {"alpha", &SprtSettings::alpha, "", 1e-6, 0.5, "false-positive rate: P(accept H1 | d0)"},
    {"beta", &SprtSettings::beta, "", 1e-6, 0.5, "false-negative rate: P(accept H0 | d1)"},
};

/// "sprt.d0_goals", ... (for did-you-mean and the unknown-key check).
std::vector<std::string> SprtKeys();

/// Loads the [sprt] table of `doc` if it has one (every key stated); `enabled` is false when it
/// has none. Problems name the origin (file:line or flag), the key, the value and the range.
SprtSettings LoadSprtSettings(const core::Document& doc);

/// The [sprt] table as TOML (empty when not enabled).
std::string SaveSprtSettings(const SprtSettings& settings);

}  // namespace league
