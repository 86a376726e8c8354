#include "agent/world_model/ball_filter.h"

#include <algorithm>
#include <cmath>

namespace agent::world_model {

namespace {

/// The transition over dt: p += a v, v *= b, with b = exp(-c dt) and a = (1 - b) / c.
struct Transition {
  double a, b;
};

Transition MakeTransition(double friction_per_s, double dt_s) {
  const double b = std::exp(-friction_per_s * dt_s);
  const double a = friction_per_s > 1e-9 ? (1 - b) / friction_per_s : dt_s;
  return {a, b};
}

}  // namespace

BallState PredictBall(const BallFilterParams& params, const BallState& state, double dt_s) {
  if (!state.initialised || dt_s <= 0) return state;
  const Transition t = MakeTransition(params.friction_per_s, dt_s);
  BallState out = state;
  out.position_m = state.position_m + t.a * state.velocity_m_s;
  out.velocity_m_s = t.b * state.velocity_m_s;
  // P' = F P F^T + Q, F = [1 a; 0 b], Q from white acceleration noise.
  const double q = params.accel_sigma_m_s2 * params.accel_sigma_m_s2;
  const double dt2 = dt_s * dt_s;
  out.var_p = state.var_p + 2 * t.a * state.cov_pv + t.a * t.a * state.var_v + q * dt2 * dt_s / 3;
  out.cov_pv = t.b * (state.cov_pv + t.a * state.var_v) + q * dt2 / 2;
  out.var_v = t.b * t.b * state.var_v + q * dt_s;
  return out;
}

double BallMeasurementSigma(const BallFilterParams& params, double distance_m) {
  return params.measurement_sigma_m + params.measurement_sigma_fraction * distance_m;
}

BallState ObserveBall(const BallFilterParams& params, const BallState& state,
                      const Eigen::Vector2d& position_m, double sigma_m, double time_s) {
  const double r = sigma_m * sigma_m;
  BallState out = state;
  out.last_seen_s = time_s;
  const Eigen::Vector2d innovation = position_m - state.position_m;
  const double s = state.var_p + r;
  const bool jump = innovation.squaredNorm() / s > params.gate_sigmas * params.gate_sigmas;
  if (!state.initialised || jump) {
    out.initialised = true;
    out.position_m = position_m;
    out.velocity_m_s.setZero();
    out.var_p = r;
    out.cov_pv = 0;
    out.var_v = params.initial_velocity_sigma_m_s * params.initial_velocity_sigma_m_s;
    out.sightings = 1;
    return out;
  }
  const double kp = state.var_p / s, kv = state.cov_pv / s;
  out.position_m = state.position_m + kp * innovation;
  out.velocity_m_s = state.velocity_m_s + kv * innovation;
  const double speed = out.velocity_m_s.norm();
  if (speed > params.max_speed_m_s) out.velocity_m_s *= params.max_speed_m_s / speed;
  // P' = (I - K H) P.
  out.var_p = (1 - kp) * state.var_p;
  out.cov_pv = (1 - kp) * state.cov_pv;
  out.var_v = state.var_v - kv * state.cov_pv;
  ++out.sightings;
  return out;
}

Eigen::Vector2d PredictBallPosition(const BallFilterParams& params, const BallState& state,
                                    double horizon_s) {
  const Transition t = MakeTransition(params.friction_per_s, std::max(0.0, horizon_s));
  return state.position_m + t.a * state.velocity_m_s;
}

Eigen::Vector2d BallRestPosition(const BallFilterParams& params, const BallState& state) {
  if (params.friction_per_s <= 1e-9) return state.position_m;
  return state.position_m + state.velocity_m_s / params.friction_per_s;
}

double BallConfidence(const BallFilterParams& params, const BallState& state, double time_s) {
  if (!state.initialised) return 0.0;
  const double age = std::max(0.0, time_s - state.last_seen_s);
  const double sigma = std::sqrt(std::max(0.0, state.var_p));
  return std::exp(-age / params.confidence_time_s) / (1.0 + sigma / 0.5);
}

}  // namespace agent::world_model
