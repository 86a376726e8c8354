#include "protocols/solo_walker.h"

#include <memory>
#include <utility>

#include "protocols/single_robot.h"

namespace protocols {

SoloWalker AddSoloWalker(referee::Simulation& sim, const referee::FieldModel& field,
                         const agent::walk::WalkParams& walk, const referee::RobotPose& pose) {
  agent::WalkerConfig walker_config;
  walker_config.walk = walk;
  auto walker_owned = std::make_unique<agent::Walker>(walker_config);
  SoloWalker solo;
  solo.walker = walker_owned.get();
  solo.robot =
      sim.AddRobot(referee::RobotSetup{"holowalk", agent::Side::kLeft, 2, pose}, std::move(walker_owned));
  ParkBall(sim.mutable_world(), field);  // no ball on the field
  return solo;
}

}  // namespace protocols
