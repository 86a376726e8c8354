#pragma once
// Set-up shared by the single-robot protocols (speed runs, push trials, learning tasks): a
// simulation that gives its agent ground truth (DESIGN 3, 6.3), play on, and a start pose at the
// field centre facing +x with the start-pose jitter of DESIGN 6.1 drawn from a named stream.

#include <cstdint>
#include <string_view>

#include "referee/field_model.h"
#include "referee/physics_profile.h"
#include "referee/simulation.h"

namespace protocols {

/// A single-robot protocol's simulation: ground truth to the agent, PlayOn, the ball on the
/// field or not.
referee::SimulationConfig SingleRobotConfig(const referee::FieldModel& field, referee::PhysicsProfileKind profile,
                                   uint64_t seed, bool ball_on_field);

/// The field centre facing +x, jittered uniformly by +-position_m in x and y and +-heading_deg,
/// from the stream `stream` of `seed`.
referee::RobotPose JitteredCentrePose(uint64_t seed, std::string_view stream, double jitter_position_m,
                             double jitter_heading_deg);

/// The direction the robot faces (field frame, rad, 0 = +x): its torso's local +y axis.
double Heading(const referee::RobotReadings& readings);

/// Parks the ball far outside play, at rest (protocols with no ball on the field).
void ParkBall(referee::World& world, const referee::FieldModel& field);

}  // namespace protocols
