#pragma once
// Test-side renderer for the world-model tests: builds Percepts of a robot at a known pose
// with SimSpark's vision rules written out independently of agent/world_model/ (and of
// referee/): head-relative polar (distance m, horizontal deg positive left, vertical deg),
// 120 deg view cones, objects closer than 0.1 m dropped, the true distance kept for points,
// the calibration offset (U(-5, 5) mm per axis) added to the relative vector of points and
// subtracted from the camera for lines, lines clipped to the view pyramid on the 0.1 m focal
// plane, and noise N(0, 0.0965 %) of the distance, N(0, 0.1480 deg) horizontal and
// N(0, 0.1225 deg) vertical (simspark-2011.md 3.1, 5.3). Field values are the 2011 field's.

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "agent/percept.h"
#include "core/random.h"

namespace wm_test {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDeg = kPi / 180.0;

/// A pose in the team frame (own goal at -x).
struct TruePose {
  double x_m = 0;
  double y_m = 0;
  double heading_rad = 0;
};

/// The body's state that the percept shows besides the pose.
struct BodyPose {
  double head_yaw_deg = 0;
  double head_pitch_deg = -15;
  double tilt_rad = 0;             ///< leaning forward
  double roll_rad = 0;             ///< leaning right
  double torso_height_m = 0.3623;  ///< what the bent legs below give
  double turn_rate_rad_s = 0;      ///< gyro yaw rate
  Eigen::Vector3d accel_extra_m_s2 =
      Eigen::Vector3d::Zero();  ///< torso's own acceleration, robot frame
};

/// A seen player: team, unum, field-frame position of its torso centre.
struct OtherRobot {
  std::string team;
  int unum = 0;
  Eigen::Vector2d field_position_m = Eigen::Vector2d::Zero();
};

inline Eigen::Matrix3d Rz(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}
inline Eigen::Matrix3d Ry(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
}
inline Eigen::Matrix3d Rx(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

/// Team-frame pose to the field frame of `side`.
inline TruePose ToField(agent::Side side, const TruePose& p) {
  if (side == agent::Side::kLeft) return p;
  return {-p.x_m, -p.y_m, p.heading_rad + kPi};
}

/// The 2011 field's landmarks (F1L, F2L, F1R, F2R, G1L, G2L, G1R, G2R) and 21 lines, field frame.
inline std::vector<Eigen::Vector3d> Landmarks2011() {
  return {{-10.5, 7, 0},      {-10.5, -7, 0},      {10.5, 7, 0},      {10.5, -7, 0},
          {-10.5, 1.05, 0.8}, {-10.5, -1.05, 0.8}, {10.5, 1.05, 0.8}, {10.5, -1.05, 0.8}};
}
inline std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> Lines2011() {
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> l;
  auto seg = [&](double a, double b, double c, double d) {
    l.push_back({Eigen::Vector3d(a, b, 0), Eigen::Vector3d(c, d, 0)});
  };
  seg(-10.5, 7, 10.5, 7);
  seg(-10.5, -7, 10.5, -7);
  seg(-10.5, -7, -10.5, 7);
  seg(10.5, -7, 10.5, 7);
  seg(0, -7, 0, 7);
  for (double s : {-1.0, 1.0}) {
    seg(s * 8.7, -1.95, s * 8.7, 1.95);
    seg(s * 10.5, 1.95, s * 8.7, 1.95);
    seg(s * 10.5, -1.95, s * 8.7, -1.95);
  }
  for (int i = 0; i < 10; ++i) {
    const double a0 = 2 * kPi * i / 10, a1 = 2 * kPi * (i + 1) / 10;
    seg(1.8 * std::cos(a0), 1.8 * std::sin(a0), 1.8 * std::cos(a1), 1.8 * std::sin(a1));
  }
  return l;
}

class Renderer {
 public:
  Renderer(agent::Side side, uint64_t seed, bool noise = true)
      : side_(side), noise_(noise), rng_(seed) {
    if (noise_)
      calibration_ = {rng_.Uniform(-0.005, 0.005), rng_.Uniform(-0.005, 0.005),
                      rng_.Uniform(-0.005, 0.005)};
  }

  /// Camera pose in the field frame (axes: forward, left, up of the head).
  Eigen::Isometry3d Camera(const TruePose& team_pose, const BodyPose& body) const {
    const TruePose f = ToField(side_, team_pose);
    const Eigen::Matrix3d torso = Rz(f.heading_rad) * Ry(body.tilt_rad) * Rx(body.roll_rad);
    const Eigen::Matrix3d yaw = Rz(body.head_yaw_deg * kDeg),
                          pitch = Ry(-body.head_pitch_deg * kDeg);
    const Eigen::Vector3d in_torso =
        Eigen::Vector3d(0, 0, 0.09) +
        yaw * (Eigen::Vector3d(0, 0, 0.06) + pitch * Eigen::Vector3d(0, 0, 0.005));
    Eigen::Isometry3d cam = Eigen::Isometry3d::Identity();
    cam.linear() = torso * yaw * pitch;
    cam.translation() = Eigen::Vector3d(f.x_m, f.y_m, body.torso_height_m) + torso * in_torso;
    return cam;
  }

  /// One percept. `ball_field_m` and `robots` are in the field frame.
  agent::Percept Make(double time_s, const TruePose& team_pose, const BodyPose& body,
                      bool with_vision, std::optional<Eigen::Vector3d> ball_field_m = std::nullopt,
                      const std::vector<OtherRobot>& robots = {}) {
    agent::Percept p;
    p.time_s = time_s;
    p.game_time_s = time_s;
    p.play_mode = agent::PlayMode::kPlayOn;
    p.side = side_;
    p.unum = unum;
    SetStandingJoints(p);
    p.joint_deg[0] = body.head_yaw_deg;
    p.joint_deg[1] = body.head_pitch_deg;
    const Eigen::Matrix3d level = Ry(body.tilt_rad) * Rx(body.roll_rad);
    const Eigen::Vector3d up =
        level.transpose() * Eigen::Vector3d(0, 0, 9.81) + body.accel_extra_m_s2;
    const Eigen::Vector3d w =
        level.transpose() * Eigen::Vector3d(0, 0, body.turn_rate_rad_s / kDeg);
    p.accel_m_s2 = {-up.y(), up.x(), up.z()};  // robot (x fwd, y left) -> SimSpark (x right, y fwd)
    p.gyro_deg_s = {-w.y(), w.x(), w.z()};
    if (!with_vision) return p;
    const Eigen::Isometry3d cam = Camera(team_pose, body);
    agent::Vision v;
    const auto landmarks = Landmarks2011();
    for (size_t i = 0; i < landmarks.size(); ++i) v.landmarks[i] = SeePoint(cam, landmarks[i]);
    if (ball_field_m) v.ball = SeePoint(cam, *ball_field_m);
    for (const OtherRobot& r : robots) {
      agent::SeenPlayer sp;
      sp.team = r.team;
      sp.unum = r.unum;
      const Eigen::Vector3d base(r.field_position_m.x(), r.field_position_m.y(), 0);
      sp.parts[0] = SeePoint(cam, base + Eigen::Vector3d(0, 0, 0.52));  // head
      sp.parts[3] = SeePoint(cam, base + Eigen::Vector3d(0.03, 0.05, 0.02));
      sp.parts[4] = SeePoint(cam, base + Eigen::Vector3d(-0.03, -0.05, 0.02));
      bool any = false;
      for (const auto& part : sp.parts) any = any || part.has_value();
      if (any) v.players.push_back(sp);
    }
    for (const auto& [a, b] : Lines2011()) {
      if (auto line = SeeLine(cam, a, b)) v.lines.push_back(*line);
    }
    p.vision = v;
    return p;
  }

  int unum = 2;

 private:
  static void SetStandingJoints(agent::Percept& p) {
    // Bent legs with flat feet: hip pitch +25, knee -50, ankle pitch +25 (deg), both legs.
    for (int j : {8, 14}) p.joint_deg[static_cast<size_t>(j)] = 25;
    for (int j : {9, 15}) p.joint_deg[static_cast<size_t>(j)] = -50;
    for (int j : {10, 16}) p.joint_deg[static_cast<size_t>(j)] = 25;
  }

  static agent::Polar ToPolar(const Eigen::Vector3d& v) {
    return {v.norm(), std::atan2(v.y(), v.x()) / kDeg,
            std::atan2(v.z(), std::hypot(v.x(), v.y())) / kDeg};
  }
  static bool InView(const agent::Polar& p) {
    return p.distance_m > 0.1 && std::abs(p.horizontal_deg) <= 60 && std::abs(p.vertical_deg) <= 60;
  }
  agent::Polar Noisy(agent::Polar p) {
    if (!noise_) return p;
    p.distance_m += rng_.Normal(0, 0.0965) * p.distance_m / 100;
    p.horizontal_deg += rng_.Normal(0, 0.1480);
    p.vertical_deg += rng_.Normal(0, 0.1225);
    return p;
  }
  std::optional<agent::Polar> SeePoint(const Eigen::Isometry3d& cam, const Eigen::Vector3d& point) {
    const Eigen::Vector3d rel = point - cam.translation();
    agent::Polar polar = ToPolar(cam.linear().transpose() * (rel + calibration_));
    if (!InView(polar)) return std::nullopt;
    polar.distance_m = rel.norm();
    return Noisy(polar);
  }
  std::optional<agent::SeenLine> SeeLine(const Eigen::Isometry3d& cam, const Eigen::Vector3d& a,
                                         const Eigen::Vector3d& b) {
    const Eigen::Vector3d c = cam.translation() - calibration_;
    const Eigen::Vector3d pa = cam.linear().transpose() * (a - c),
                          pb = cam.linear().transpose() * (b - c);
    // Liang-Barsky against the view pyramid: x >= 0.1, |y| <= tan60 x, |z| <= tan60 x.
    const double t60 = std::tan(60 * kDeg) * (1 - 1e-9);
    const Eigen::Vector3d d = pb - pa;
    double t0 = 0, t1 = 1;
    auto clip = [&](double value_at_a, double slope) {  // keep value_at_a + t slope >= 0
      if (std::abs(slope) < 1e-15) return value_at_a >= 0;
      const double t = -value_at_a / slope;
      if (slope > 0)
        t0 = std::max(t0, t);
      else
        t1 = std::min(t1, t);
      return t0 <= t1;
    };
    if (!clip(pa.x() - 0.1, d.x()) || !clip(t60 * pa.x() - pa.y(), t60 * d.x() - d.y()) ||
        !clip(t60 * pa.x() + pa.y(), t60 * d.x() + d.y()) ||
        !clip(t60 * pa.x() - pa.z(), t60 * d.x() - d.z()) ||
        !clip(t60 * pa.x() + pa.z(), t60 * d.x() + d.z())) {
      return std::nullopt;
    }
    if (t1 - t0 < 1e-6) return std::nullopt;
    return agent::SeenLine{Noisy(ToPolar(pa + t0 * d)), Noisy(ToPolar(pa + t1 * d))};
  }

  agent::Side side_;
  bool noise_;
  core::Rng rng_;
  Eigen::Vector3d calibration_ = Eigen::Vector3d::Zero();
};

/// Heading error wrapped to [-pi, pi).
inline double HeadingError(double a, double b) {
  double d = std::fmod(a - b + kPi, 2 * kPi);
  if (d < 0) d += 2 * kPi;
  return d - kPi;
}

}  // namespace wm_test
