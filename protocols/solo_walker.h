#pragma once
// One walking robot alone on the field: the set-up shared by the single-robot protocols that drive
// an agent::Walker directly (speed runs, push recovery). The robot is "holowalk", left team,
// number 2; the ball is parked far outside play.

#include "agent/walk/walk_params.h"
#include "agent/walker.h"
#include "referee/field_model.h"
#include "referee/simulation.h"
#include "referee/world.h"

namespace protocols {

struct SoloWalker {
  referee::RobotId robot;
  agent::Walker* walker = nullptr;  ///< owned by the simulation
};

/// Adds a robot controlled by a Walker running `walk` to `sim` at `pose`, and parks the ball.
SoloWalker AddSoloWalker(referee::Simulation& sim, const referee::FieldModel& field,
                         const agent::walk::WalkParams& walk, const referee::RobotPose& pose);

}  // namespace protocols
