#pragma once
// What `holowalk speed` prints of the campaign it just ran (league/speed_campaign.h): per
// direction the mean speed (deg/s for turns) with its standard error, the mean drift across the
// direction and the falls, plus sideways = the per-trial mean of left and right when both ran
// (DESIGN 6.2); or one JSON line per direction with every trial. Stored campaigns have their own
// report (reports/speed_report.h).

#include <string>
#include <vector>

#include "league/speed_campaign.h"
#include "params/walk_source.h"

namespace reports {

/// The table, then which set an agent walked with, then a line naming walk, profile and seed.
std::string RenderSpeedRunTable(const league::SpeedRunConfig& config,
                                const params::WalkSource& walk,
                                const std::vector<league::DirectionTrials>& directions);

/// One JSON object a line, one line per direction.
std::string RenderSpeedRunJson(const league::SpeedRunConfig& config,
                               const params::WalkSource& walk,
                               const std::vector<league::DirectionTrials>& directions);

}  // namespace reports
