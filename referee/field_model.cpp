#include "referee/field_model.h"

#include "core/error.h"

namespace referee {

FieldModel Field2011() { return FieldModel{}; }

FieldModel Field2012() {
  FieldModel f;
  static_cast<agent::FieldGeometry&>(f) = agent::FieldGeometry2012();
  f.name = "2012";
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
  return agent::FieldLandmarks(f);
}

std::vector<LineSegment> FieldLines(const FieldModel& f) {
  std::vector<LineSegment> lines;
  for (const agent::FieldLine& line : agent::FieldLines(f)) {
    lines.push_back(LineSegment{Eigen::Vector3d(line.begin_m.x(), line.begin_m.y(), 0),
                                Eigen::Vector3d(line.end_m.x(), line.end_m.y(), 0)});
  }
  return lines;
}

}  // namespace referee
