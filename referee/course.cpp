#include "referee/course.h"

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
#include "referee/single_robot.h"
#include "referee/speed_run.h"

namespace referee {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

double WrapPi(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

const std::vector<std::string>& SegmentKeys() {
  static const std::vector<std::string> keys = {"name", "trajectory", "type",     "x_m",
                                                "y_m",  "duration_s", "direction", "relative"};
  return keys;
}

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

Course ParseCourse(std::string_view text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw core::UsageError("{}:{}: {}", source, e.source().begin.line, e.description());
  }
  std::vector<std::string> problems;
  Course course;
  course.origin = source;
  course.content_hash = core::ContentHash(text);
  for (const auto& [key, node] : root) {
    if (key.str() != "course" && key.str() != "segment")
      problems.push_back(fmt::format("unknown table `{}`{}; a course has [course] and [[segment]]",
                                     key.str(),
                                     core::DidYouMean(key.str(), {"course", "segment"})));
  }
  const auto* head = root["course"].as_table();
  if (!head) {
    problems.push_back("missing [course] table (name, label, description)");
  } else {
    for (const auto& [key, node] : *head) {
      const std::string k(key.str());
      const auto* s = node.as_string();
      if (k != "name" && k != "label" && k != "description") {
        problems.push_back(fmt::format("[course] has unknown key `{}`{}", k,
                                       core::DidYouMean(k, {"name", "label", "description"})));
      } else if (!s) {
        problems.push_back(fmt::format("[course] `{}` must be a string", k));
      } else if (k == "name") {
        course.name = s->get();
      } else if (k == "label") {
        course.label = s->get();
      } else {
        course.description = s->get();
      }
    }
    if (course.name.empty()) problems.push_back("[course] `name` is missing or empty");
    if (course.label.empty()) problems.push_back("[course] `label` is missing or empty");
  }
  const auto* segments = root["segment"].as_array();
  if (!segments || segments->empty()) {
    problems.push_back("no [[segment]] entries; a course needs at least one");
  } else {
    std::set<std::string> names;
    int index = 0;
    for (const auto& node : *segments) {
      ++index;
      const auto* table = node.as_table();
      const int line = static_cast<int>(node.source().begin.line);
      const std::string where = fmt::format("{}:{}: segment {}", source, line, index);
      if (!table) {
        problems.push_back(fmt::format("{} is not a table", where));
        continue;
      }
      for (const auto& [key, value] : *table) {
        const std::string k(key.str());
        if (std::find(SegmentKeys().begin(), SegmentKeys().end(), k) == SegmentKeys().end())
          problems.push_back(
              fmt::format("{}: unknown key `{}`{}", where, k, core::DidYouMean(k, SegmentKeys())));
      }
      CourseSegment segment;
      segment.name = (*table)["name"].value_or(std::string());
      segment.trajectory = (*table)["trajectory"].value_or(std::string());
      const std::string type = (*table)["type"].value_or(std::string());
      if (segment.name.empty()) problems.push_back(fmt::format("{}: `name` is missing", where));
      if (!names.insert(segment.name).second)
        problems.push_back(fmt::format("{}: name `{}` is used twice", where, segment.name));
      if (segment.trajectory.empty())
        problems.push_back(fmt::format("{}: `trajectory` (Figure 2's kind) is missing", where));
      if (type == "stop") {
        segment.stop = true;
      } else if (type != "active") {
        problems.push_back(fmt::format("{}: `type` = \"{}\"; accepted: active, stop", where, type));
      }
      const auto duration = (*table)["duration_s"].value<double>();
      if (!duration || !(*duration > 0) || !std::isfinite(*duration)) {
        problems.push_back(
            fmt::format("{}: `duration_s` must be a positive number of seconds", where));
      } else {
        segment.duration_s = *duration;
      }
      const auto x = (*table)["x_m"].value<double>();
      const auto y = (*table)["y_m"].value<double>();
      if (!segment.stop) {
        if (!x || !y || !std::isfinite(*x) || !std::isfinite(*y)) {
          problems.push_back(
              fmt::format("{}: an active target needs numbers `x_m` and `y_m`", where));
        } else {
          segment.target_m = Eigen::Vector2d(*x, *y);
        }
      } else if (x || y) {
        problems.push_back(
            fmt::format("{}: a stop target has no position (remove x_m, y_m)", where));
      }
      if (const auto* relative = table->get("relative")) {
        if (!relative->is_boolean()) {
          problems.push_back(fmt::format("{}: `relative` must be true or false", where));
        } else {
          segment.relative = relative->as_boolean()->get();
          if (segment.relative && segment.stop)
            problems.push_back(fmt::format("{}: a stop target cannot be relative (it has no position)", where));
        }
      }
      const std::string direction = (*table)["direction"].value_or(std::string());
      if (direction == "forward") {
        segment.direction = WalkDirection::kForward;
      } else if (direction == "backward") {
        segment.direction = WalkDirection::kBackward;
      } else if (direction == "sideways") {
        segment.direction = WalkDirection::kSideways;
      } else if (!direction.empty()) {
        problems.push_back(fmt::format(
            "{}: `direction` = \"{}\"; accepted: forward, backward, sideways", where, direction));
      }
      if (segment.stop && segment.direction != WalkDirection::kNone)
        problems.push_back(fmt::format("{}: a stop target cannot be a weighted walk", where));
      course.segments.push_back(std::move(segment));
    }
  }
  for (const auto d :
       {WalkDirection::kForward, WalkDirection::kBackward, WalkDirection::kSideways}) {
    const auto n = std::count_if(course.segments.begin(), course.segments.end(),
                                 [&](const CourseSegment& s) { return s.direction == d; });
    if (n > 1)
      problems.push_back(fmt::format("{} segments are marked direction = \"{}\"; at most one is", n,
                                     WalkDirectionName(d)));
  }
  if (!problems.empty())
    throw core::UsageError("course {}:\n  {}", source, core::Join(problems, "\n  "));
  return course;
}

Course LoadCourseFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw core::UsageError("cannot read course file `{}`", path.string());
  std::stringstream text;
  text << in.rdbuf();
  return ParseCourse(text.str(), path.string());
}

std::filesystem::path SourceCoursesDir() {
  // This file lives in <source>/referee/; the courses in <source>/params/courses.
  return std::filesystem::path(__FILE__).parent_path().parent_path() / "params" / "courses";
}

Course LoadCourse(const std::string& name_or_path) {
  if (name_or_path.find('/') != std::string::npos ||
      (name_or_path.size() > 5 && name_or_path.ends_with(".toml")))
    return LoadCourseFile(name_or_path);
  const auto path = SourceCoursesDir() / (name_or_path + ".toml");
  if (std::filesystem::exists(path)) return LoadCourseFile(path);
  std::vector<std::string> known;
  if (std::filesystem::is_directory(SourceCoursesDir()))
    for (const auto& entry : std::filesystem::directory_iterator(SourceCoursesDir()))
      if (entry.path().extension() == ".toml") known.push_back(entry.path().stem().string());
  std::sort(known.begin(), known.end());
  throw core::UsageError("unknown course `{}`{}; courses in {}: {}", name_or_path,
                         core::DidYouMean(name_or_path, known), SourceCoursesDir().string(),
                         core::Join(known, ", "));
}

// --- task agent --------------------------------------------------------------------------------

std::string_view TaskPolicyName(TaskPolicy policy) {
  return policy == TaskPolicy::kTurnToward ? "turn-toward" : "holonomic";
}

TaskPolicy TaskPolicyByName(std::string_view name) {
  if (name == "holonomic") return TaskPolicy::kHolonomic;
  if (name == "turn-toward") return TaskPolicy::kTurnToward;
  throw core::UsageError("policy `{}` is not a movement policy{}; accepted: holonomic, turn-toward",
                         name, core::DidYouMean(name, {"holonomic", "turn-toward"}));
}

TaskSetRole SwitchSet(const TaskWalkSets& sets, TaskSetRole current, double target_bearing_deg,
                      std::optional<double> ball_distance_m) {
  // Final's rule (DESIGN 5, paper 5.2-5.3) with hysteresis: enter positioning at 0.8 m, leave
  // beyond 0.9 m; enter sprint within 15 deg, leave beyond 20 deg.
  if (sets.positioning && ball_distance_m) {
    const double limit = current == TaskSetRole::kPositioning ? 0.9 : 0.8;
    if (*ball_distance_m <= limit) return TaskSetRole::kPositioning;
  }
  if (sets.sprint) {
    const double limit = current == TaskSetRole::kSprint ? 20.0 : 15.0;
    if (std::abs(target_bearing_deg) <= limit) return TaskSetRole::kSprint;
  }
  return TaskSetRole::kGoToTarget;
}

namespace {
const agent::walk::WalkParams& SetFor(const TaskWalkSets& sets, TaskSetRole role) {
  if (role == TaskSetRole::kSprint && sets.sprint) return *sets.sprint;
  if (role == TaskSetRole::kPositioning && sets.positioning) return *sets.positioning;
  return sets.go_to_target;
}
}  // namespace

TaskMover::TaskMover(TaskWalkSets sets, TaskPolicy policy)
    : sets_(std::move(sets)), policy_(policy), walker_(sets_.go_to_target) {}

agent::Action TaskMover::Think(const agent::Percept& percept) {
  if (percept.truth) {
    const Eigen::Vector2d self = percept.truth->torso_position_m.head<2>();
    const double yaw = percept.truth->torso_yaw_rad;
    auto relative = [&](const Eigen::Vector2d& field_point) {
      const Eigen::Vector2d d = field_point - self;
      return Eigen::Vector2d(std::cos(yaw) * d.x() + std::sin(yaw) * d.y(),
                             -std::sin(yaw) * d.x() + std::cos(yaw) * d.y());
    };
    if (goal_.kind == TaskGoal::Kind::kStand) {
      if (!standing_) walker_.SetCommand(agent::WalkCommand{});  // walk in place, then stand
      standing_ = true;
    } else {
      standing_ = false;
      const Eigen::Vector2d rel = relative(goal_.target_m);
      const double distance = rel.norm();
      const double bearing_deg = std::atan2(rel.y(), rel.x()) / kDegToRad;
      std::optional<double> ball_distance;
      if (percept.truth->ball_position_m)
        ball_distance = (percept.truth->ball_position_m->head<2>() - self).norm();
      const TaskSetRole role =
          SwitchSet(sets_, role_, distance > 1e-3 ? bearing_deg : 0.0, ball_distance);
      if (role != role_) {
        walker_.SetParams(SetFor(sets_, role));
        role_ = role;
      }
      agent::TargetCommand command;
      command.x_m = rel.x();
      command.y_m = rel.y();
      command.slow_radius_m = goal_.through ? 1e-3 : 0.3;
      command.arrive_radius_m = goal_.through ? 0.0 : 0.05;
      if (goal_.face_point_m) {
        const Eigen::Vector2d f = relative(*goal_.face_point_m);
        command.heading_deg = std::atan2(f.y(), f.x()) / kDegToRad;
      } else if (policy_ == TaskPolicy::kTurnToward && distance > kStraightRadiusM) {
        command.heading_deg = bearing_deg;
      } else if (goal_.heading_rad) {
        command.heading_deg = WrapPi(*goal_.heading_rad - yaw) / kDegToRad;
      }
      walker_.SetTarget(command);
    }
  }
  ++role_cycles_[static_cast<size_t>(role_)];
  return walker_.Think(percept);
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
                          const TaskWalkSets& sets) {
  const auto wall_start = std::chrono::steady_clock::now();
  CourseRunResult result;
  result.seed = config.seed;
  result.segments = AllFallenSegments(course);  // overwritten segment by segment as they run

  Simulation sim(SingleRobotConfig(config.field, config.profile, config.seed, false));

  // Start frame: the field centre facing +x; the robot starts there with the jitter.
  const Eigen::Vector3d start = JitteredStart(config.seed, Eigen::Vector3d::Zero(),
                                              config.jitter_position_m, config.jitter_heading_deg);
  RobotPose pose;
  pose.torso_position_m.x() = start.x();
  pose.torso_position_m.y() = start.y();
  pose.heading_rad = start.z();
  auto mover_owned = std::make_unique<TaskMover>(sets, config.policy);
  TaskMover* mover = mover_owned.get();
  const RobotId robot =
      sim.AddRobot(RobotSetup{"holowalk", agent::Side::kLeft, 2, pose}, std::move(mover_owned));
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
    const bool fallen = IsFallen(r.torso_pose.translation().z(), TorsoUprightness(r));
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
    mover->SetGoal(TaskGoal{});
    const auto stand_cycles = static_cast<int64_t>(std::llround(config.stand_s / World::kStepS));
    for (int64_t i = 0; i < stand_cycles; ++i) step();
    for (current = 0; current < course.segments.size(); ++current) {
      const CourseSegment& segment = course.segments[current];
      SegmentMeasurement m;
      m.name = segment.name;
      m.stop = segment.stop;
      m.direction = segment.direction;
      m.duration_s = segment.duration_s;
      m.t_taken_s = segment.duration_s;
      const auto cycles = static_cast<int64_t>(std::llround(segment.duration_s / World::kStepS));
      const Eigen::Vector2d target =
          segment.relative ? (torso_xy() + segment.target_m).eval() : segment.target_m;
      const double d0 = segment.stop ? 0.0 : (target - torso_xy()).norm();
      double d_at_reach = 0.0;
      const double heading_at_start = Heading(sim.world().Readings(robot));
      TaskGoal goal;
      if (!segment.stop) {
        goal.kind = TaskGoal::Kind::kGoTo;
        goal.target_m = target;
        // Holonomic: walk straight at the target with orientation unchanged (DESIGN 5), i.e.
        // hold the heading the segment starts with; a free heading would let a walk that turns
        // reach a sideways target partly walking forward.
        if (config.policy == TaskPolicy::kHolonomic) goal.heading_rad = heading_at_start;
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
            m.t_taken_s = static_cast<double>(i + 1) * World::kStepS;
            d_at_reach = d;
            mover->SetGoal(TaskGoal{});  // told to stop until the next segment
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

}  // namespace referee
