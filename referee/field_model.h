#pragma once
// The soccer field as a model value: the field geometry (dimensions, goals, landmarks and the
// lines vision reports: agent/field_geometry.h, shared with the agents) plus what only the
// referee knows: rule distances, the ball and the boundary walls. The 2011 field (21 x 14 m) is
// the default; 2012's 30 x 20 m is a configuration.
// Values copied into the project from rcssserver3d 0.6.5 (R065 naosoccersim.rb, soccer.rsg,
// goal.rsg) and 0.6.6, as tabulated in simspark-2011.md sections 3.1-3.2 and 8.
// Field frame: x toward the right team's goal, y left (seen from the left team), z up.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "agent/field_geometry.h"
#include "agent/percept.h"

namespace referee {

struct LineSegment {
  Eigen::Vector3d begin_m;
  Eigen::Vector3d end_m;
};

/// The geometry's fields (length_m, width_m, goal_*, penalty_depth_m, drawn_penalty_half_width_m,
/// centre_circle_*) come from agent::FieldGeometry.
struct FieldModel : agent::FieldGeometry {
  std::string name = "2011";
  double penalty_width_m = 6.0;      ///< rule area width (PenaltyWidth 3.9 + goal width 2.1)
  double free_kick_distance_m = 1.3;
  double free_kick_move_distance_m = 1.5;
  double goal_kick_distance_m = 1.0;
  double ball_radius_m = 0.042;
  double ball_mass_kg = 0.026;
  double ball_linear_drag = 0.01;     ///< force = -c v
  double ball_angular_drag = 0.00005; ///< torque = -c w
  double end_wall_x_m = 17.493;       ///< boundary walls (1 x 1 m cross-section, centred z 0)
  double side_wall_y_m = 17.5;

  bool operator==(const FieldModel&) const = default;
};

/// The 2011 competition field.
FieldModel Field2011();
/// The 2012 field: 30 x 20, free-kick distance 2.0, centre circle 2.0, true penalty lines.
FieldModel Field2012();
/// "2011" or "2012"; any other name is a usage error naming what is accepted.
FieldModel FieldByName(const std::string& name);

/// Landmark positions (flags at z 0, goal-post tops at the goal height), in Landmark order.
std::array<Eigen::Vector3d, agent::kNumLandmarks> LandmarkPositions(const FieldModel& field);

/// The line segments vision reports (21 on the 2011 field): touch lines, goal lines, halfway
/// line, penalty lines and the centre-ring chords, at z 0.
std::vector<LineSegment> FieldLines(const FieldModel& field);

}  // namespace referee
