#include "protocols/course.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <numbers>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/hash.h"
#include "core/random.h"
#include "core/text.h"
#include "referee/simulation.h"
#include "protocols/single_robot.h"
#include "protocols/speed_run.h"

namespace protocols {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

double WrapPi(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

}  // namespace

std::string_view WalkDirectionName(WalkDirection direction) {
  switch (direction) {
    case WalkDirection::kForward:
      return "forward";
    case WalkDirection::kBackward:
      return "backward";
    case WalkDirection::kSideways:
      return "sideways";
    case WalkDirection::kNone:
      break;
  }
  return "";
}

double Course::ActiveSeconds() const {
  double sum = 0;
  for (const auto& s : segments) sum += s.stop ? 0.0 : s.duration_s;
  return sum;
}

double Course::StopSeconds() const {
  double sum = 0;
  for (const auto& s : segments) sum += s.stop ? s.duration_s : 0.0;
  return sum;
}

std::vector<std::string> Course::Trajectories() const {
  std::vector<std::string> out;
  for (const auto& s : segments)
    if (std::find(out.begin(), out.end(), s.trajectory) == out.end()) out.push_back(s.trajectory);
  return out;
}

// --- course scenario -------------------------------------------------------------------------

Eigen::Vector3d JitteredStart(uint64_t seed, const Eigen::Vector3d& nominal, double position_m,
                              double heading_deg) {
  core::Rng jitter(core::DeriveSeed(seed, "task/start-jitter"));
  const double dx = jitter.Uniform(-position_m, position_m);
  const double dy = jitter.Uniform(-position_m, position_m);
  const double dh = jitter.Uniform(-heading_deg, heading_deg) * kDegToRad;
  return Eigen::Vector3d(nominal.x() + dx, nominal.y() + dy, nominal.z() + dh);
}

std::vector<SegmentMeasurement> AllFallenSegments(const Course& course) {
  std::vector<SegmentMeasurement> out;
  for (const auto& s : course.segments) {
    SegmentMeasurement m;
    m.name = s.name;
    m.stop = s.stop;
    m.direction = s.direction;
    m.duration_s = s.duration_s;
    m.t_taken_s = s.duration_s;
    m.fell = true;
    m.aborted = true;
    out.push_back(m);
  }
  return out;
}

CourseRunResult RunCourse(const Course& course, const CourseRunConfig& config,
                          const agent::behavior::TaskWalkSets& sets) {
  const auto wall_start = std::chrono::steady_clock::now();
  CourseRunResult result;
  result.seed = config.seed;
  result.segments = AllFallenSegments(course);  // overwritten segment by segment as they run

  referee::Simulation sim(SingleRobotConfig(config.field, config.profile, config.seed, false));

  // Start frame: the field centre facing +x; the robot starts there with the jitter.
  const Eigen::Vector3d start = JitteredStart(config.seed, Eigen::Vector3d::Zero(),
                                              config.jitter_position_m, config.jitter_heading_deg);
  referee::RobotPose pose;
  pose.torso_position_m.x() = start.x();
  pose.torso_position_m.y() = start.y();
  pose.heading_rad = start.z();
  auto mover_owned = std::make_unique<agent::behavior::TaskMover>(sets, config.policy);
  agent::behavior::TaskMover* mover = mover_owned.get();
  const referee::RobotId robot =
      sim.AddRobot(referee::RobotSetup{"holowalk", agent::Side::kLeft, 2, pose}, std::move(mover_owned));
  sim.mutable_world().SetBall(
      Eigen::Vector3d(-config.field.half_length_m() - 4.0, config.field.half_width_m() + 4.0,
                      config.field.ball_radius_m),
      Eigen::Vector3d::Zero());

  bool was_fallen = false;
  Eigen::Vector2d last_xy = sim.world().Readings(robot).torso_pose.translation().head<2>();
  // One cycle; returns (fall began this cycle, ground path length this cycle).
  auto step = [&]() {
    sim.Cycle();
    if (config.observer) config.observer(sim);
    const auto& r = sim.world().Readings(robot);
    const bool fallen = referee::IsFallen(r);
    const bool began = fallen && !was_fallen;
    if (began) ++result.falls;
    was_fallen = fallen;
    const Eigen::Vector2d xy = r.torso_pose.translation().head<2>();
    const double moved = (xy - last_xy).norm();
    last_xy = xy;
    return std::pair<bool, double>(began, moved);
  };
  auto torso_xy = [&] {
    return sim.world().Readings(robot).torso_pose.translation().head<2>().eval();
  };

  size_t current = 0;
  try {
    mover->SetGoal(agent::behavior::TaskGoal{});
    const auto stand_cycles = static_cast<int64_t>(std::llround(config.stand_s / referee::World::kStepS));
    for (int64_t i = 0; i < stand_cycles; ++i) step();
    for (current = 0; current < course.segments.size(); ++current) {
      const CourseSegment& segment = course.segments[current];
      SegmentMeasurement m;
      m.name = segment.name;
      m.stop = segment.stop;
      m.direction = segment.direction;
      m.duration_s = segment.duration_s;
      m.t_taken_s = segment.duration_s;
      const auto cycles = static_cast<int64_t>(std::llround(segment.duration_s / referee::World::kStepS));
      const Eigen::Vector2d target =
          segment.relative ? (torso_xy() + segment.target_m).eval() : segment.target_m;
      const double d0 = segment.stop ? 0.0 : (target - torso_xy()).norm();
      double d_at_reach = 0.0;
      const double heading_at_start = Heading(sim.world().Readings(robot));
      agent::behavior::TaskGoal goal;
      if (!segment.stop) {
        goal.kind = agent::behavior::TaskGoal::Kind::kGoTo;
        goal.target_m = target;
        // Holonomic: walk straight at the target with orientation unchanged (DESIGN 5), i.e.
        // hold the heading the segment starts with; a free heading would let a walk that turns
        // reach a sideways target partly walking forward.
        if (config.policy == agent::behavior::TaskPolicy::kHolonomic) goal.heading_rad = heading_at_start;
      }
      mover->SetGoal(goal);
      for (int64_t i = 0; i < cycles; ++i) {
        const auto [began, moved] = step();
        m.fell = m.fell || began;
        m.d_moved_m += moved;
        if (!segment.stop && !m.reached) {
          const double d = (target - torso_xy()).norm();
          if (d <= config.reach_radius_m) {
            m.reached = true;
            m.t_taken_s = static_cast<double>(i + 1) * referee::World::kStepS;
            d_at_reach = d;
            mover->SetGoal(agent::behavior::TaskGoal{});  // told to stop until the next segment
          }
        }
      }
      m.heading_change_deg = WrapPi(Heading(sim.world().Readings(robot)) - heading_at_start) / kDegToRad;
      if (!segment.stop) {
        const double d_end = m.reached ? d_at_reach : (target - torso_xy()).norm();
        m.d_target_m = d0 - d_end;
      }
      result.segments[current] = m;
    }
  } catch (const core::Error& e) {
    if (e.kind() != core::ErrorKind::kPhysics) throw;
    result.physics_failure = true;
    result.error = e.what();
    for (size_t i = current; i < result.segments.size(); ++i) {
      result.segments[i].fell = true;
      result.segments[i].aborted = true;
    }
  }
  result.simulated_s = sim.world().time_s();
  result.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace protocols
