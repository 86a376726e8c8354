#include "agent/world_model/field_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace agent::world_model {

std::array<Eigen::Vector3d, kNumLandmarks> TeamLandmarks(const FieldDims& dims, Side side) {
  auto out = FieldLandmarks(dims);
  for (auto& p : out) p = FieldToTeam(side, p);
  return out;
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
