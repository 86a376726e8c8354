#pragma once
// What the agent knows of the field: its dimensions, the eight named landmarks and the lines
// vision reports, in the team frame (own goal at -x), and a precomputed distance-to-nearest-line
// grid for the localiser's line measurements. A model value: built once (a few ms) and shared,
// read-only, by every agent on the same field (std::shared_ptr<const FieldMap>).
//
// The geometry (dimensions, landmarks, lines) is agent/field_geometry.h, shared with the
// referee's field model.
//
// Field frame: x toward the right team's goal, y left as seen by the left team, z up. Team frame:
// the field frame for the left team, rotated by 180 deg (x, y -> -x, -y) for the right team, so
// that in both the own goal is at -x (the frame of `beam`).

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "agent/field_geometry.h"
#include "agent/percept.h"

namespace agent::world_model {

/// The agent's names for the shared field geometry (agent/field_geometry.h).
using FieldDims = FieldGeometry;
using Segment2 = FieldLine;
using agent::FieldLandmarks;
using agent::FieldLines;

/// The 2011 competition field (21 x 14 m).
inline FieldDims FieldDims2011() { return FieldGeometry2011(); }
/// The 2012 field (30 x 20 m, circle 2.0, true penalty lines at +-3.0).
inline FieldDims FieldDims2012() { return FieldGeometry2012(); }

/// A field-frame point in the team frame of `side` (and back: the map is its own inverse).
inline Eigen::Vector2d FieldToTeam(Side side, const Eigen::Vector2d& p) {
  return side == Side::kLeft ? p : Eigen::Vector2d(-p);
}
inline Eigen::Vector3d FieldToTeam(Side side, const Eigen::Vector3d& p) {
  return side == Side::kLeft ? p : Eigen::Vector3d(-p.x(), -p.y(), p.z());
}

/// Landmark positions in the team frame of `side`, in Landmark order.
std::array<Eigen::Vector3d, kNumLandmarks> TeamLandmarks(const FieldDims& dims, Side side);

/// Distance from a point to a segment.
double SegmentDistance(const Segment2& segment, const Eigen::Vector2d& p);

/// The field with its line-distance grid. The grid covers the field plus a margin, sampled at
/// cell corners; LineDistance interpolates bilinearly and grows linearly outside the grid.
struct FieldMap {
  FieldDims dims;
  std::vector<Segment2> lines;
  double cell_m = 0.1;
  double inv_cell_m = 10.0;                                 ///< 1 / cell_m
  Eigen::Vector2d grid_origin_m = Eigen::Vector2d::Zero();  ///< corner (0, 0) of the grid
  int nx = 0;                                               ///< grid corners along x
  int ny = 0;                                               ///< grid corners along y
  std::vector<float> line_distance_m;                       ///< nx * ny, x fastest

  /// Distance (m) from p (field or team frame) to the nearest line, interpolated. Inline: the
  /// localiser calls it for every particle and line point.
  double LineDistance(const Eigen::Vector2d& p) const;
};

inline double FieldMap::LineDistance(const Eigen::Vector2d& p) const {
  const double gx = (p.x() - grid_origin_m.x()) * inv_cell_m;
  const double gy = (p.y() - grid_origin_m.y()) * inv_cell_m;
  const double max_x = nx - 1, max_y = ny - 1;
  double outside = 0;
  double cx = gx, cy = gy;
  if (!(gx >= 0 && gx < max_x && gy >= 0 && gy < max_y)) {
    // Outside the grid the distance grows (at least) with the distance to the grid's edge.
    cx = std::clamp(gx, 0.0, max_x - 1e-9);
    cy = std::clamp(gy, 0.0, max_y - 1e-9);
    outside = std::hypot(gx - cx, gy - cy) * cell_m;
  }
  const int ix = static_cast<int>(cx), iy = static_cast<int>(cy);
  const double fx = cx - ix, fy = cy - iy;
  const float* row = line_distance_m.data() + static_cast<size_t>(iy) * nx + ix;
  const double d00 = row[0], d10 = row[1], d01 = row[nx], d11 = row[nx + 1];
  const double inside = (d00 * (1 - fx) + d10 * fx) * (1 - fy) + (d01 * (1 - fx) + d11 * fx) * fy;
  return inside + outside;
}

/// Builds a map (cell 0.1 m, margin 2 m: about 5 ms and 150 kB for the 2011 field).
std::shared_ptr<const FieldMap> BuildFieldMap(const FieldDims& dims, double cell_m = 0.1,
                                              double margin_m = 2.0);

}  // namespace agent::world_model
