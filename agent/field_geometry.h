#pragma once
// The soccer field's geometry: dimensions, goals, the eight named landmarks and the lines vision
// reports. The one source of these numbers for both the referee's field model
// (referee/field_model.h adds the rules, ball and walls) and the agents' field map
// (agent/world_model/field_map.h). The 2011 field (21 x 14 m) is the default; 2012's 30 x 20 m
// is FieldGeometry2012().
//
// Values copied into the project from rcssserver3d 0.6.5 (R065 naosoccersim.rb, soccer.rsg,
// goal.rsg) and 0.6.6, as tabulated in simspark-2011.md sections 3.1 (2011), 3.2 (2012) and 8:
// corner flags F1L (-L/2, +W/2, 0), F2L (-L/2, -W/2, 0), F1R (+L/2, +W/2, 0), F2R (+L/2, -W/2, 0);
// goal-post tops G1L (-L/2, +g/2, h), G2L (-L/2, -g/2, h), G1R, G2R; 21 lines on the 2011 field.
// The landmark names are global (field frame): the right team sees F1L at its own (+L/2, -W/2).
//
// Field frame: x toward the right team's goal, y left as seen by the left team, z up.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "agent/percept.h"

namespace agent {

/// The field's geometry (a model value).
struct FieldGeometry {
  double length_m = 21.0;     ///< along x
  double width_m = 14.0;      ///< along y
  double goal_width_m = 2.1;  ///< between the posts
  double goal_depth_m = 0.6;
  double goal_height_m = 0.8;  ///< goal-post top landmarks
  double goal_post_thickness_m = 0.04;
  double penalty_depth_m = 1.8;              ///< drawn penalty line from the goal line
  double drawn_penalty_half_width_m = 1.95;  ///< 2011 drew the stubs at |y| = 1.95 (a bug)
  double centre_circle_radius_m = 1.8;       ///< drawn as a polygon
  int centre_circle_segments = 10;

  double half_length_m() const { return length_m / 2; }
  double half_width_m() const { return width_m / 2; }
  bool operator==(const FieldGeometry&) const = default;
};

/// The 2011 competition field (21 x 14 m).
FieldGeometry FieldGeometry2011();
/// The 2012 field (30 x 20 m, centre circle 2.0, true penalty lines at +-3.0).
FieldGeometry FieldGeometry2012();

/// A field line on the ground (z 0).
struct FieldLine {
  Eigen::Vector2d begin_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d end_m = Eigen::Vector2d::Zero();
};

/// Landmark positions in the field frame (flags at z 0, goal-post tops at the goal height), in
/// Landmark order.
std::array<Eigen::Vector3d, kNumLandmarks> FieldLandmarks(const FieldGeometry& field);

/// The line segments vision reports (21 on the 2011 field), field frame: touch lines, goal
/// lines, halfway line, penalty lines and the centre-ring chords. The set is symmetric under the
/// team mirror (x, y -> -x, -y).
std::vector<FieldLine> FieldLines(const FieldGeometry& field);

}  // namespace agent
