#pragma once
// The ball on the ground in the team frame: a constant-velocity Kalman filter with friction
// (velocity decays as exp(-c t), position integrates it), with an innovation gate that resets
// the filter when the ball jumps (a kick, a referee's drop) and an age and confidence.
//
// The process and measurement noise are isotropic, so the 4-state filter (x, y, vx, vy) is two
// identical 2-state filters sharing one 2x2 covariance (exact, and cheap).
//
// Friction: SimSpark drags the ball with -0.01 v N (simspark-2011.md 2.1); for a rolling solid
// sphere (m = 0.026 kg, I = 2/5 m r^2) that is a decay of 0.01 / (1.4 m) = 0.27 /s, and the soft
// ball-ground contact (soft CFM 0.05, 2.2) adds rolling loss. The default 0.5 /s is a guess to
// be fitted against the world's ball-roll measurement; the released UT filter uses a decay
// factor of 0.95 (utaustinvilla-walk.md 6).

#include <Eigen/Core>
#include <limits>

namespace agent::world_model {

struct BallFilterParams {
  double friction_per_s = 0.5;               ///< velocity decay rate c: v' = -c v
  double accel_sigma_m_s2 = 0.3;             ///< white acceleration noise (kicks: the gate)
  double measurement_sigma_m = 0.04;         ///< floor (the own pose's jitter)
  double measurement_sigma_fraction = 0.02;  ///< per metre of distance (own heading error)
  double initial_velocity_sigma_m_s = 1.0;   ///< velocity sigma after a (re)start
  double gate_sigmas = 4.0;                  ///< a sighting this far off restarts the filter
  double max_speed_m_s = 12.0;               ///< velocity estimates are clamped to this
  double confidence_time_s = 3.0;            ///< confidence halves over about 0.7 of this
};

/// The filter's state. Covariance per axis: [var_p cov_pv; cov_pv var_v].
struct BallState {
  bool initialised = false;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity_m_s = Eigen::Vector2d::Zero();
  double var_p = 100.0;
  double cov_pv = 0.0;
  double var_v = 1.0;
  double last_seen_s = -std::numeric_limits<double>::infinity();  ///< time of the last sighting
  int sightings = 0;                                              ///< since the last (re)start
};

/// The filter advanced by dt (no sighting).
BallState PredictBall(const BallFilterParams& params, const BallState& state, double dt_s);

/// The sighting sigma for a ball seen at this distance (m).
double BallMeasurementSigma(const BallFilterParams& params, double distance_m);

/// A sighting of the ball at `position_m` (team frame) with position sigma `sigma_m`, at `time_s`
/// (after PredictBall to that time).
BallState ObserveBall(const BallFilterParams& params, const BallState& state,
                      const Eigen::Vector2d& position_m, double sigma_m, double time_s);

/// Where the ball will be after `horizon_s` with no interference (the friction model).
Eigen::Vector2d PredictBallPosition(const BallFilterParams& params, const BallState& state,
                                    double horizon_s);

/// Where the ball will come to rest.
Eigen::Vector2d BallRestPosition(const BallFilterParams& params, const BallState& state);

/// [0, 1]: from the position sigma and the time since the last sighting.
double BallConfidence(const BallFilterParams& params, const BallState& state, double time_s);

}  // namespace agent::world_model
