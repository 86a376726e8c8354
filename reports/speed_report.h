#pragma once
// The speeds report (DESIGN 6.2, 9; the paper's Table 2) of a speed store (league/speed_store.h):
// one row per campaign (walk and profile) with forward, backward, sideways, left, right and turn
// where measured, each the mean over trials with its standard error (s / sqrt(n)) and the falls
// as "k/n" (trials in which the robot fell / trials). Sideways is the mean of left and right
// (DESIGN 6.2): per trial index, the two share their seed (start pose), so the figure is the
// mean of the n per-pair means (left + right) / 2 over the trial indices where both were played,
// with the standard error of those pair means; its falls count left and right trials, "k/2n".
// A second table lists every stored direction (including --directions ranges). Aborted trials
// (a physics failure ended them; DESIGN 7) are left out of every figure and listed; pending
// trials (planned, not played yet) are counted.

#include <optional>
#include <string>
#include <vector>

#include "core/stats.h"
#include "league/speed_store.h"
#include "reports/table.h"

namespace reports {

struct DirectionSpeed {
  std::string direction;                ///< "forward", ..., "turn", "30 deg"; or "sideways"
  std::optional<double> direction_deg;  ///< empty for sideways
  bool turn = false;                    ///< a turn-in-place direction: figures in deg/s
  std::string set_name;                 ///< the parameter set that walked
  core::Summary speed;                  ///< m/s (deg/s for turn) over the ok trials (pair means
                                        ///< for sideways)
  core::Summary drift;                  ///< drift across the direction, m
  int falls = 0;                        ///< ok trials in which the robot fell
  int trials = 0;                       ///< ok trials (sideways: left + right)
  int aborted = 0;
  int pending = 0;
  int unpaired = 0;  ///< sideways only: ok left/right trials without a partner
};

struct CampaignSpeeds {
  league::SpeedCampaign campaign;
  std::vector<DirectionSpeed> directions;  ///< in the order they were first planned
  std::optional<DirectionSpeed> sideways;  ///< when left and right were both played
  std::vector<std::string> builds;         ///< builds that played its trials
  std::vector<league::SpeedTrialRow> aborted;
  int pending = 0;

  /// The direction named `name`, if stored.
  const DirectionSpeed* Find(const std::string& name) const;
};

CampaignSpeeds ComputeCampaignSpeeds(const league::SpeedCampaign& campaign,
                                     const std::vector<league::SpeedTrialRow>& trials);

/// "0.423 (.006) 0/20": mean, standard error (3 decimals for m/s, 1 for deg/s) and falls.
std::string SpeedCell(const DirectionSpeed& d);

/// Every format of reports/table.h: text, markdown, latex and html show Table 2 and the table of
/// all directions; csv has one row per (walk, direction) with sideways as its own row; json has
/// the numbers.
std::string RenderSpeedReport(Format format, const std::vector<CampaignSpeeds>& campaigns,
                              const std::string& store_path);

}  // namespace reports
