#include "referee/field_model.h"

#include <cmath>
#include <numbers>

#include "core/error.h"

namespace referee {

FieldModel Field2011() { return FieldModel{}; }

FieldModel Field2012() {
  FieldModel f;
  f.name = "2012";
  f.length_m = 30.0;
  f.width_m = 20.0;
  f.drawn_penalty_half_width_m = 3.0;
  f.centre_circle_radius_m = 2.0;
  f.free_kick_distance_m = 2.0;
  f.free_kick_move_distance_m = 2.2;
  f.end_wall_x_m = 15.0 + 0.333 * 30.0;
  f.side_wall_y_m = 10.0 + 0.75 * 20.0;
  return f;
}

FieldModel FieldByName(const std::string& name) {
  if (name == "2011") return Field2011();
  if (name == "2012") return Field2012();
  throw core::UsageError("unknown field `{}`; accepted: 2011 (21 x 14 m), 2012 (30 x 20 m)", name);
}

std::array<Eigen::Vector3d, agent::kNumLandmarks> LandmarkPositions(const FieldModel& f) {
  const double x = f.half_length_m(), y = f.half_width_m(), g = f.goal_width_m / 2,
               z = f.goal_height_m;
  // F1L, F2L, F1R, F2R, G1L, G2L, G1R, G2R
  return {Eigen::Vector3d(-x, y, 0), Eigen::Vector3d(-x, -y, 0), Eigen::Vector3d(x, y, 0),
          Eigen::Vector3d(x, -y, 0), Eigen::Vector3d(-x, g, z), Eigen::Vector3d(-x, -g, z),
          Eigen::Vector3d(x, g, z),  Eigen::Vector3d(x, -g, z)};
}

std::vector<LineSegment> FieldLines(const FieldModel& f) {
  const double x = f.half_length_m(), y = f.half_width_m();
  auto seg = [](double x0, double y0, double x1, double y1) {
    return LineSegment{Eigen::Vector3d(x0, y0, 0), Eigen::Vector3d(x1, y1, 0)};
  };
  std::vector<LineSegment> lines;
  lines.push_back(seg(-x, y, x, y));     // touch lines
  lines.push_back(seg(-x, -y, x, -y));
  lines.push_back(seg(-x, -y, -x, y));   // goal lines
  lines.push_back(seg(x, -y, x, y));
  lines.push_back(seg(0, -y, 0, y));     // halfway line
  const double px = x - f.penalty_depth_m, py = f.drawn_penalty_half_width_m;
  for (const double s : {-1.0, 1.0}) {   // penalty lines: front line and two stubs per side
    lines.push_back(seg(s * px, -py, s * px, py));
    lines.push_back(seg(s * x, py, s * px, py));
    lines.push_back(seg(s * x, -py, s * px, -py));
  }
  const int chords = 10;
  for (int i = 0; i < chords; ++i) {
    const double a0 = 2 * std::numbers::pi * i / chords, a1 = 2 * std::numbers::pi * (i + 1) / chords;
    const double r = f.centre_circle_radius_m;
    lines.push_back(seg(r * std::cos(a0), r * std::sin(a0), r * std::cos(a1), r * std::sin(a1)));
  }
  return lines;
}

}  // namespace referee
