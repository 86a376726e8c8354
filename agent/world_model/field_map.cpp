#include "agent/world_model/field_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.h"

namespace agent::world_model {

FieldDims FieldDims2011() { return FieldDims{}; }

FieldDims FieldDims2012() {
  FieldDims d;
  d.length_m = 30.0;
  d.width_m = 20.0;
  d.drawn_penalty_half_width_m = 3.0;
  d.centre_circle_radius_m = 2.0;
  return d;
}

std::array<Eigen::Vector3d, kNumLandmarks> FieldLandmarks(const FieldDims& d) {
  const double x = d.length_m / 2, y = d.width_m / 2, g = d.goal_width_m / 2, z = d.goal_height_m;
  // F1L, F2L, F1R, F2R, G1L, G2L, G1R, G2R
  return {Eigen::Vector3d(-x, y, 0), Eigen::Vector3d(-x, -y, 0), Eigen::Vector3d(x, y, 0),
          Eigen::Vector3d(x, -y, 0), Eigen::Vector3d(-x, g, z),  Eigen::Vector3d(-x, -g, z),
          Eigen::Vector3d(x, g, z),  Eigen::Vector3d(x, -g, z)};
}

std::array<Eigen::Vector3d, kNumLandmarks> TeamLandmarks(const FieldDims& dims, Side side) {
  auto out = FieldLandmarks(dims);
  for (auto& p : out) p = FieldToTeam(side, p);
  return out;
}

std::vector<Segment2> FieldLines(const FieldDims& d) {
  const double x = d.length_m / 2, y = d.width_m / 2;
  auto seg = [](double x0, double y0, double x1, double y1) {
    return Segment2{Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y1)};
  };
  std::vector<Segment2> lines;
  lines.push_back(seg(-x, y, x, y));  // touch lines
  lines.push_back(seg(-x, -y, x, -y));
  lines.push_back(seg(-x, -y, -x, y));  // goal lines
  lines.push_back(seg(x, -y, x, y));
  lines.push_back(seg(0, -y, 0, y));  // halfway line
  const double px = x - d.penalty_depth_m, py = d.drawn_penalty_half_width_m;
  for (const double s : {-1.0, 1.0}) {  // penalty front line and two stubs per side
    lines.push_back(seg(s * px, -py, s * px, py));
    lines.push_back(seg(s * x, py, s * px, py));
    lines.push_back(seg(s * x, -py, s * px, -py));
  }
  const int n = d.centre_circle_segments;
  const double r = d.centre_circle_radius_m;
  for (int i = 0; i < n; ++i) {
    const double a0 = 2 * std::numbers::pi * i / n, a1 = 2 * std::numbers::pi * (i + 1) / n;
    lines.push_back(seg(r * std::cos(a0), r * std::sin(a0), r * std::cos(a1), r * std::sin(a1)));
  }
  return lines;
}

double SegmentDistance(const Segment2& s, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = s.end_m - s.begin_m;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - s.begin_m).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (s.begin_m + t * d - p).norm();
}

std::shared_ptr<const FieldMap> BuildFieldMap(const FieldDims& dims, double cell_m,
                                              double margin_m) {
  if (!(cell_m > 0.005 && cell_m < 1.0)) {
    throw core::UsageError("field map cell {} m is outside (0.005, 1.0) m", cell_m);
  }
  auto map = std::make_shared<FieldMap>();
  map->dims = dims;
  map->lines = FieldLines(dims);
  map->cell_m = cell_m;
  map->inv_cell_m = 1.0 / cell_m;
  const double hx = dims.length_m / 2 + margin_m, hy = dims.width_m / 2 + margin_m;
  map->grid_origin_m = Eigen::Vector2d(-hx, -hy);
  map->nx = static_cast<int>(std::ceil(2 * hx / cell_m)) + 1;
  map->ny = static_cast<int>(std::ceil(2 * hy / cell_m)) + 1;
  map->line_distance_m.resize(static_cast<size_t>(map->nx) * map->ny);
  for (int iy = 0; iy < map->ny; ++iy) {
    for (int ix = 0; ix < map->nx; ++ix) {
      const Eigen::Vector2d p = map->grid_origin_m + cell_m * Eigen::Vector2d(ix, iy);
      double best = std::numeric_limits<double>::infinity();
      for (const Segment2& s : map->lines) best = std::min(best, SegmentDistance(s, p));
      map->line_distance_m[static_cast<size_t>(iy) * map->nx + ix] = static_cast<float>(best);
    }
  }
  return map;
}

}  // namespace agent::world_model
