#include "referee/solo_walker.h"

#include <memory>
#include <utility>

#include "referee/single_robot.h"

namespace referee {

SoloWalker AddSoloWalker(Simulation& sim, const FieldModel& field,
                         const agent::walk::WalkParams& walk, const RobotPose& pose) {
  agent::WalkerConfig walker_config;
  walker_config.walk = walk;
  auto walker_owned = std::make_unique<agent::Walker>(walker_config);
  SoloWalker solo;
  solo.walker = walker_owned.get();
  solo.robot =
      sim.AddRobot(RobotSetup{"holowalk", agent::Side::kLeft, 2, pose}, std::move(walker_owned));
  ParkBall(sim.mutable_world(), field);  // no ball on the field
  return solo;
}

}  // namespace referee
