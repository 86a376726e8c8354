#include "agent/field_geometry.h"

#include <cmath>
#include <numbers>

namespace agent {

FieldGeometry FieldGeometry2011() { return FieldGeometry{}; }

FieldGeometry FieldGeometry2012() {
  FieldGeometry f;
  f.length_m = 30.0;
  f.width_m = 20.0;
  f.drawn_penalty_half_width_m = 3.0;
  f.centre_circle_radius_m = 2.0;
  return f;
}

std::array<Eigen::Vector3d, kNumLandmarks> FieldLandmarks(const FieldGeometry& f) {
  const double x = f.half_length_m(), y = f.half_width_m(), g = f.goal_width_m / 2,
               z = f.goal_height_m;
  // F1L, F2L, F1R, F2R, G1L, G2L, G1R, G2R
  return {Eigen::Vector3d(-x, y, 0), Eigen::Vector3d(-x, -y, 0), Eigen::Vector3d(x, y, 0),
          Eigen::Vector3d(x, -y, 0), Eigen::Vector3d(-x, g, z),  Eigen::Vector3d(-x, -g, z),
          Eigen::Vector3d(x, g, z),  Eigen::Vector3d(x, -g, z)};
}

std::vector<FieldLine> FieldLines(const FieldGeometry& f) {
  const double x = f.half_length_m(), y = f.half_width_m();
  auto seg = [](double x0, double y0, double x1, double y1) {
    return FieldLine{Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y1)};
  };
  std::vector<FieldLine> lines;
  lines.push_back(seg(-x, y, x, y));  // touch lines
  lines.push_back(seg(-x, -y, x, -y));
  lines.push_back(seg(-x, -y, -x, y));  // goal lines
  lines.push_back(seg(x, -y, x, y));
  lines.push_back(seg(0, -y, 0, y));  // halfway line
  const double px = x - f.penalty_depth_m, py = f.drawn_penalty_half_width_m;
  for (const double s : {-1.0, 1.0}) {  // penalty front line and two stubs per side
    lines.push_back(seg(s * px, -py, s * px, py));
    lines.push_back(seg(s * x, py, s * px, py));
    lines.push_back(seg(s * x, -py, s * px, -py));
  }
  const int n = f.centre_circle_segments;
  const double r = f.centre_circle_radius_m;
  for (int i = 0; i < n; ++i) {
    const double a0 = 2 * std::numbers::pi * i / n, a1 = 2 * std::numbers::pi * (i + 1) / n;
    lines.push_back(seg(r * std::cos(a0), r * std::sin(a0), r * std::cos(a1), r * std::sin(a1)));
  }
  return lines;
}

}  // namespace agent
