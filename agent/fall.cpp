#include "agent/fall.h"

#include <cmath>

#include "agent/nao_model.h"

namespace agent {

std::string_view FallStateName(FallState state) {
  switch (state) {
    case FallState::kUpright: return "upright";
    case FallState::kOnFront: return "on-front";
    case FallState::kOnBack: return "on-back";
    case FallState::kOnLeft: return "on-left";
    case FallState::kOnRight: return "on-right";
  }
  return "?";
}

FallState ClassifyFall(const FallParams& p, const Eigen::Vector3d& a, FallState previous) {
  const bool fallen_now = std::abs(a.x()) > p.fallen_accel_m_s2 || std::abs(a.y()) > p.fallen_accel_m_s2;
  if (!fallen_now) {
    // Hysteresis: a fallen robot counts as upright only once its torso is nearly vertical.
    if (previous != FallState::kUpright && a.z() < p.upright_accel_m_s2) return previous;
    return FallState::kUpright;
  }
  if (std::abs(a.x()) >= std::abs(a.y())) return a.x() > 0 ? FallState::kOnBack : FallState::kOnFront;
  return a.y() > 0 ? FallState::kOnRight : FallState::kOnLeft;
}

FallDetector UpdateFallDetector(const FallParams& p, const FallDetector& d, const Percept& percept) {
  FallDetector out = d;
  const Eigen::Vector3d a = ConstructionToRobot(percept.accel_m_s2);
  if (a.allFinite() && a.norm() < p.spurious_accel_m_s2) {
    out.accel_robot_m_s2 = out.initialised ? (1.0 - p.low_pass) * d.accel_robot_m_s2 + p.low_pass * a : a;
    out.initialised = true;
  }
  out.state = ClassifyFall(p, out.accel_robot_m_s2, d.state);
  return out;
}

bool IsStill(const FallParams& p, const Percept& percept) {
  const Eigen::Vector3d& g = percept.gyro_deg_s;
  return g.allFinite() && g.cwiseAbs().maxCoeff() < p.still_gyro_deg_s;
}

}  // namespace agent
