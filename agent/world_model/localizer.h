#pragma once
// Self-localisation in the team frame (own goal at -x): a particle filter over (x, y, heading)
// (Monte Carlo localisation, as UT's PFLocalization, utaustinvilla-walk.md 6) with
// * an odometry motion model: the per-cycle steps are accumulated and applied, with noise
//   proportional to the motion plus a per-cycle drift, at the next vision frame;
// * a measurement model on the ground plane: named landmarks (the four flags and the four
//   goal-post tops: their names are global, so there is no symmetry ambiguity) compared
//   radially and tangentially, and points sampled along the seen line segments scored by
//   their distance to the nearest field line (FieldMap's grid). Each observation's term is a
//   Gaussian truncated at `outlier_sigmas` (robust to a wrong or clipped observation);
// * systematic resampling when the effective sample size drops, with roughening;
// * recovery (augmented MCL with sensor resetting): short- and long-term averages of the
//   per-observation likelihood; when the short one falls below the long one (a referee move,
//   an unannounced beam) or the best particle explains the frame badly, a share of the
//   particles is replaced by poses drawn from the current observations (two landmarks fix the
//   pose, one landmark gives a circle of poses, none a uniform draw).
//
// SimSpark's vision noise is tiny (simspark-2011.md 5.3: distance N(0, 0.0965 %) of d, angles
// N(0, 0.1480 deg) horizontal and N(0, 0.1225 deg) vertical, a calibration offset up to 5 mm
// per axis), so the measurement sigmas are dominated by the agent's own errors (the torso
// tilt estimate, walking sway, the head's motion): they are floors of those values inflated,
// and stated in LocalizerParams.
//
// Cost (measured by tests/agent/world_model_bench_test.cpp): N particles x (landmarks + line
// points) cheap terms per vision frame, and nothing but an odometry accumulation on the other
// cycles.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "agent/percept.h"
#include "agent/world_model/camera.h"
#include "agent/world_model/field_map.h"
#include "core/random.h"

namespace agent::world_model {

/// A robot pose on the ground: the torso centre's projection and the heading (rad, 0 = +x,
/// counter-clockwise positive), in the team frame.
struct Pose2 {
  double x_m = 0;
  double y_m = 0;
  double heading_rad = 0;
  bool operator==(const Pose2&) const = default;
  Eigen::Vector2d position() const { return {x_m, y_m}; }
};

/// The torso's motion over one cycle (or several) in the robot frame at its start: forward and
/// left displacement and the turn (counter-clockwise positive).
struct Odometry {
  double forward_m = 0;
  double left_m = 0;
  double turn_rad = 0;
  bool operator==(const Odometry&) const = default;
};

/// Angle wrapped to [-pi, pi).
double WrapAngle(double rad);

/// `pose` moved by `step` (SE(2) composition).
Pose2 Compose(const Pose2& pose, const Odometry& step);
/// Two steps in sequence as one.
Odometry Compose(const Odometry& first, const Odometry& second);
/// A relative (level-frame) ground vector in the team frame for a pose.
Eigen::Vector2d ToTeam(const Pose2& pose, const Eigen::Vector2d& relative_m);
/// A team-frame point relative to a pose (level frame).
Eigen::Vector2d ToRelative(const Pose2& pose, const Eigen::Vector2d& team_m);

struct LocalizerParams {
  int particles = 100;
  // Motion model (per vision update; sigmas add in quadrature).
  double odometry_translation_noise = 0.2;    ///< sigma per metre moved (x and y)
  double odometry_rotation_noise = 0.1;       ///< sigma per radian turned
  double odometry_turn_per_metre_rad = 0.05;  ///< heading sigma per metre moved
  double drift_m_per_cycle = 0.003;           ///< translation sigma per cycle (also roughening)
  double drift_rad_per_cycle = 0.003;         ///< heading sigma per cycle
  double roughen_m = 0.02;                    ///< translation sigma added at every update
  double roughen_rad = 0.01;                  ///< heading sigma added at every update
  // Landmark measurement (radial / tangential in the ground plane).
  double landmark_distance_sigma_m = 0.06;         ///< floor
  double landmark_distance_sigma_fraction = 0.03;  ///< per metre of distance
  double landmark_bearing_sigma_rad = 0.035;       ///< ~2 deg (reference 0.148 deg, inflated)
  // Line measurement.
  double line_sigma_m = 0.08;               ///< floor
  double line_sigma_fraction = 0.03;        ///< per metre of distance
  double line_point_spacing_m = 1.5;        ///< sample a seen segment about this often
  int max_line_points = 16;                 ///< per frame (evenly thinned beyond)
  double max_line_point_distance_m = 12.0;  ///< farther line points are ignored
  double outlier_sigmas = 3.0;              ///< a term is capped at this many sigmas
  // Resampling and recovery.
  double resample_ess_fraction = 0.5;  ///< resample when ESS < fraction * N
  double fast_average_rate = 0.3;      ///< augmented-MCL short-term average rate
  double slow_average_rate = 0.03;     ///< long-term average rate
  double max_injection_fraction = 0.5;
  double bad_fit_sigmas = 2.0;  ///< best particle's rms residual beyond this: inject at most
  double injection_sigma_m = 0.05;
  double injection_sigma_rad = 0.03;
  double uniform_margin_m = 1.0;  ///< uniform draws cover the field plus this
  double cluster_radius_m = 0.5;  ///< the estimate averages particles this near the best
  double cluster_radius_rad = 0.35;
};

/// Observations of one frame, on the ground plane relative to the torso centre (level frame).
struct LandmarkObservation {
  int landmark = 0;  ///< Landmark index
  Eigen::Vector2d relative_m = Eigen::Vector2d::Zero();
};
struct Observations {
  std::vector<LandmarkObservation> landmarks;
  std::vector<Eigen::Vector2d> line_points_m;
  bool empty() const { return landmarks.empty() && line_points_m.empty(); }
};

/// The frame's observations from vision and the camera pose in the level frame.
Observations MakeObservations(const LocalizerParams& params, const Vision& vision,
                              const CameraPose& camera_in_level);

struct Particle {
  double x_m = 0;
  double y_m = 0;
  double heading_rad = 0;
  double weight = 0;  ///< normalised
};

/// What the filter believes after an update.
struct LocalizerEstimate {
  Pose2 pose;                 ///< at the last vision update (odometry since then not applied)
  double spread_m = 10.0;     ///< rms position spread of the estimate's cluster
  double spread_rad = 3.14;   ///< rms heading spread of the cluster
  double cluster_mass = 0.0;  ///< weight share of the cluster (1 = unimodal)
  double fit = 0.0;           ///< likeliest particle's per-observation likelihood (1 = perfect)
  double confidence = 0.0;    ///< [0, 1]: cluster_mass x fit
  int injected = 0;           ///< particles replaced at the last update
};

class Localizer {
 public:
  Localizer(const LocalizerParams& params, std::shared_ptr<const FieldMap> map, Side side,
            uint64_t seed);

  /// Particles uniform over the field (plus margin) with uniform headings.
  void ResetUniform();
  /// Particles around a known pose (after a beam), Gaussian spread.
  void ResetToPose(const Pose2& pose, double sigma_m, double sigma_rad);
  /// Changes the team frame. With `mirror` the particles are mirrored (the robot did not move,
  /// its frame did); without, they stay (a pose given before the side was known).
  void SetSide(Side side, bool mirror);

  /// One cycle's motion (accumulated until the next Observe).
  void Move(const Odometry& step);
  /// A vision frame: motion update, measurement update, resampling, recovery.
  void Observe(const Observations& observations);

  /// The current pose: the last update's estimate moved by the odometry since.
  Pose2 pose() const { return Compose(estimate_.pose, pending_); }
  const LocalizerEstimate& estimate() const { return estimate_; }
  const std::vector<Particle>& particles() const { return particles_; }
  const LocalizerParams& params() const { return params_; }
  Side side() const { return side_; }

 private:
  void ApplyMotion();
  double LogLikelihood(const Particle& p, const Observations& obs) const;
  void UpdateEstimate(int best);
  void Resample(const Observations& obs, int inject);
  Particle DrawFromObservations(const Observations& obs);
  Particle DrawUniform();

  LocalizerParams params_;
  std::shared_ptr<const FieldMap> map_;
  Side side_;
  std::array<Eigen::Vector3d, kNumLandmarks> landmarks_;  ///< team frame
  core::Rng rng_;
  std::vector<Particle> particles_;
  std::vector<double> log_likelihood_;  ///< scratch
  std::vector<double> cos_, sin_;       ///< scratch: the particles' heading cosines and sines
  std::vector<Particle> scratch_;
  Odometry pending_;
  int pending_cycles_ = 0;
  double w_fast_ = 0;
  double w_slow_ = 0;
  LocalizerEstimate estimate_;
};

}  // namespace agent::world_model
