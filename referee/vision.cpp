#include "referee/vision.h"

#include <cmath>
#include <numbers>

namespace referee {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kDegToRad = std::numbers::pi / 180.0;

/// Angle in degrees normalised to [-180, 180) (salt's gNormalizeDeg up to the boundary).
double NormalizeDeg(double deg) {
  deg = std::fmod(deg + 180.0, 360.0);
  if (deg < 0) deg += 360.0;
  return deg - 180.0;
}

/// Camera-frame point visible (SimSpark's CheckVisuable): its polar and whether it is in view.
struct PointView {
  agent::Polar polar;
  bool visible = false;
};

PointView CheckVisible(const VisionConfig& config, const Eigen::Vector3d& camera_vector_m) {
  PointView view;
  view.polar = ToPolar(camera_vector_m);
  view.visible = InView(config, view.polar);
  return view;
}

/// Segment-segment intersection in 2D (endpoints included); nullopt when parallel or apart.
std::optional<Eigen::Vector2d> Intersect(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                                         const Eigen::Vector2d& q0, const Eigen::Vector2d& q1) {
  const Eigen::Vector2d r = p1 - p0, s = q1 - q0, qp = q0 - p0;
  const double denom = r.x() * s.y() - r.y() * s.x();
  if (std::abs(denom) < 1e-15) return std::nullopt;
  const double t = (qp.x() * s.y() - qp.y() * s.x()) / denom;
  const double u = (qp.x() * r.y() - qp.y() * r.x()) / denom;
  if (t < 0.0 || t > 1.0 || u < 0.0 || u > 1.0) return std::nullopt;
  return p0 + t * r;
}

/// The point on the 3D segment e + s (b - e) whose focal-plane projection is `image`.
Eigen::Vector3d BackProject(const Eigen::Vector3d& b, const Eigen::Vector3d& e,
                            const Eigen::Vector2d& image, double focal_length_m) {
  // x f - u y = 0 and z f - v y = 0 along the segment, each linear in s; least squares of both.
  const Eigen::Vector3d d = b - e;
  const double a1 = e.x() * focal_length_m - image.x() * e.y();
  const double c1 = d.x() * focal_length_m - image.x() * d.y();
  const double a2 = e.z() * focal_length_m - image.y() * e.y();
  const double c2 = d.z() * focal_length_m - image.y() * d.y();
  const double norm = c1 * c1 + c2 * c2;
  const double s = norm > 0 ? -(a1 * c1 + a2 * c2) / norm : 0.0;
  return e + s * d;
}

}  // namespace

VisionScene StaticScene(const FieldModel& field) {
  VisionScene scene;
  scene.landmarks_m = LandmarkPositions(field);
  scene.lines = FieldLines(field);
  return scene;
}

Eigen::Vector3d DrawCalibrationOffset(const VisionConfig& config, core::Rng& rng) {
  if (!config.add_noise) return Eigen::Vector3d::Zero();
  const double e = config.calibration_error_m;
  const double x = rng.Uniform(-e, e);
  const double y = rng.Uniform(-e, e);
  const double z = rng.Uniform(-e, e);
  return {x, y, z};
}

agent::Polar ToPolar(const Eigen::Vector3d& v) {
  agent::Polar polar;
  polar.distance_m = v.norm();
  // The camera looks along +y: theta = atan2(y, x) - 90 deg, positive to the left (-x).
  polar.horizontal_deg = NormalizeDeg(std::atan2(v.y(), v.x()) * kRadToDeg - 90.0);
  polar.vertical_deg = std::atan2(v.z(), std::hypot(v.x(), v.y())) * kRadToDeg;
  return polar;
}

bool InView(const VisionConfig& config, const agent::Polar& polar) {
  return polar.distance_m > config.min_distance_m &&
         std::abs(polar.horizontal_deg) <= config.horizontal_cone_deg / 2 &&
         std::abs(polar.vertical_deg) <= config.vertical_cone_deg / 2;
}

agent::Polar AddNoise(const VisionConfig& config, const agent::Polar& polar, core::Rng& rng) {
  agent::Polar noisy = polar;
  noisy.distance_m += rng.Normal(0.0, config.distance_sigma_percent) * polar.distance_m / 100.0;
  noisy.horizontal_deg += rng.Normal(0.0, config.theta_sigma_deg);
  noisy.vertical_deg += rng.Normal(0.0, config.phi_sigma_deg);
  return noisy;
}

std::optional<agent::Polar> SeePoint(const VisionConfig& config,
                                     const Eigen::Isometry3d& camera_pose,
                                     const Eigen::Vector3d& calibration_offset_m,
                                     const Eigen::Vector3d& point_m) {
  const Eigen::Vector3d relative = point_m - camera_pose.translation();
  const Eigen::Vector3d offset_relative =
      config.add_noise ? Eigen::Vector3d(relative + calibration_offset_m) : relative;
  agent::Polar polar = ToPolar(camera_pose.linear().transpose() * offset_relative);
  if (!InView(config, polar)) return std::nullopt;
  polar.distance_m = relative.norm();  // SimSpark keeps the distance of the true vector
  return polar;
}

std::optional<agent::SeenLine> ClipLine(const VisionConfig& config,
                                        const Eigen::Vector3d& begin_camera_m,
                                        const Eigen::Vector3d& end_camera_m) {
  PointView begin = CheckVisible(config, begin_camera_m);
  PointView end = CheckVisible(config, end_camera_m);
  if (!(begin.visible && end.visible)) {
    const double f = config.focal_length_m;
    Eigen::Vector3d b = begin_camera_m, e = end_camera_m;
    // Clip the part behind the focal plane (y < f) away.
    if (b.y() < f && e.y() >= f) {
      b = e + (b - e) * ((f - e.y()) / (b.y() - e.y()));
    } else if (e.y() < f && b.y() >= f) {
      e = b + (e - b) * ((f - b.y()) / (e.y() - b.y()));
    }
    if (b.y() > 0 && e.y() > 0) {
      // Project onto the focal plane (image x right, image y up) and cut with the view
      // rectangle, its edges in SimSpark's order: top, bottom, left, right.
      const Eigen::Vector2d bp = Eigen::Vector2d(b.x(), b.z()) * f / b.y();
      const Eigen::Vector2d ep = Eigen::Vector2d(e.x(), e.z()) * f / e.y();
      const double hx = std::tan(config.horizontal_cone_deg / 2 * kDegToRad) * f;
      const double hy = std::tan(config.vertical_cone_deg / 2 * kDegToRad) * f;
      const Eigen::Vector2d ru(hx, hy), rb(hx, -hy), lu(-hx, hy), lb(-hx, -hy);
      const std::array<std::array<Eigen::Vector2d, 2>, 4> edges = {
          {{lu, ru}, {lb, rb}, {lu, lb}, {ru, rb}}};
      std::array<Eigen::Vector3d, 2> cut;
      int cuts = 0;
      for (int i = 0; i < 4 && cuts < 2; ++i) {
        if (const auto image = Intersect(bp, ep, edges[i][0], edges[i][1])) {
          cut[cuts++] = BackProject(b, e, *image, f);
        }
      }
      if (cuts == 2) {
        begin = {ToPolar(cut[0]), true};
        end = {ToPolar(cut[1]), true};
      } else if (cuts == 1) {
        if (!begin.visible) {
          begin = {ToPolar(cut[0]), true};
        } else {
          end = {ToPolar(cut[0]), true};
        }
      }
    }
  }
  if (!(begin.visible && end.visible)) return std::nullopt;
  return agent::SeenLine{begin.polar, end.polar};
}

agent::Vision See(const VisionConfig& config, const VisionScene& scene,
                  const Eigen::Isometry3d& camera_pose,
                  const Eigen::Vector3d& calibration_offset_m, core::Rng& rng) {
  agent::Vision vision;
  auto noisy = [&](const agent::Polar& polar) {
    return config.add_noise ? AddNoise(config, polar, rng) : polar;
  };
  auto see = [&](const Eigen::Vector3d& point) -> std::optional<agent::Polar> {
    if (auto polar = SeePoint(config, camera_pose, calibration_offset_m, point)) {
      return noisy(*polar);
    }
    return std::nullopt;
  };

  for (int i = 0; i < agent::kNumLandmarks; ++i) {
    vision.landmarks[static_cast<size_t>(i)] = see(scene.landmarks_m[static_cast<size_t>(i)]);
  }
  if (scene.ball_m) vision.ball = see(*scene.ball_m);

  for (const VisibleRobot& robot : scene.robots) {
    agent::SeenPlayer player;
    player.team = robot.team;
    player.unum = robot.unum;
    bool listed = SeePoint(config, camera_pose, calibration_offset_m, robot.torso_position_m)
                      .has_value();
    for (int p = 0; p < agent::kNumBodyParts; ++p) {
      auto& part = player.parts[static_cast<size_t>(p)];
      part = see(robot.part_positions_m[static_cast<size_t>(p)]);
      listed = listed || part.has_value();
    }
    if (listed) vision.players.push_back(std::move(player));
  }

  if (config.sense_lines) {
    // For lines the calibration offset is subtracted from the camera position.
    const Eigen::Vector3d camera_m =
        camera_pose.translation() - (config.add_noise ? calibration_offset_m
                                                      : Eigen::Vector3d::Zero());
    const Eigen::Matrix3d to_camera = camera_pose.linear().transpose();
    for (const LineSegment& line : scene.lines) {
      if (auto seen = ClipLine(config, to_camera * (line.begin_m - camera_m),
                               to_camera * (line.end_m - camera_m))) {
        seen->begin = noisy(seen->begin);
        seen->end = noisy(seen->end);
        vision.lines.push_back(*seen);
      }
    }
  }
  return vision;
}

}  // namespace referee
