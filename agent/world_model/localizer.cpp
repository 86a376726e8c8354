#include "agent/world_model/localizer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.h"

namespace agent::world_model {

namespace {

constexpr double kPi = std::numbers::pi;

/// A landmark observation prepared for scoring: the landmark, the observed vector, its unit
/// direction and the inverse variances radially and tangentially.
struct PreparedLandmark {
  double lx, ly, rx, ry, ux, uy, inv_var_r, inv_var_t;
};
struct PreparedLinePoint {
  double qx, qy, inv_var;
};

/// A cheap near-normal draw (Irwin-Hall: four uniforms, mean 0, sigma 1, bounded at +-3.46):
/// good enough for motion noise and roughening, and a quarter the cost of a polar-method draw.
double NearNormal(core::Rng& rng) {
  return (rng.Uniform01() + rng.Uniform01() + rng.Uniform01() + rng.Uniform01() - 2.0) *
         1.7320508075688772;
}

}  // namespace

double WrapAngle(double rad) {
  if (rad >= -kPi && rad < kPi) return rad;  // the common case, cheap
  rad = std::fmod(rad + kPi, 2 * kPi);
  if (rad < 0) rad += 2 * kPi;
  return rad - kPi;
}

Pose2 Compose(const Pose2& pose, const Odometry& step) {
  const double c = std::cos(pose.heading_rad), s = std::sin(pose.heading_rad);
  return {pose.x_m + c * step.forward_m - s * step.left_m,
          pose.y_m + s * step.forward_m + c * step.left_m,
          WrapAngle(pose.heading_rad + step.turn_rad)};
}

Odometry Compose(const Odometry& first, const Odometry& second) {
  const double c = std::cos(first.turn_rad), s = std::sin(first.turn_rad);
  return {first.forward_m + c * second.forward_m - s * second.left_m,
          first.left_m + s * second.forward_m + c * second.left_m,
          first.turn_rad + second.turn_rad};
}

Eigen::Vector2d ToTeam(const Pose2& pose, const Eigen::Vector2d& r) {
  const double c = std::cos(pose.heading_rad), s = std::sin(pose.heading_rad);
  return {pose.x_m + c * r.x() - s * r.y(), pose.y_m + s * r.x() + c * r.y()};
}

Eigen::Vector2d ToRelative(const Pose2& pose, const Eigen::Vector2d& p) {
  const double c = std::cos(pose.heading_rad), s = std::sin(pose.heading_rad);
  const double dx = p.x() - pose.x_m, dy = p.y() - pose.y_m;
  return {c * dx + s * dy, -s * dx + c * dy};
}

Observations MakeObservations(const LocalizerParams& params, const Vision& vision,
                              const CameraPose& camera) {
  Observations obs;
  for (int i = 0; i < kNumLandmarks; ++i) {
    const auto& polar = vision.landmarks[static_cast<size_t>(i)];
    if (!polar) continue;
    const Eigen::Vector2d rel = ObservationVector(camera, *polar).head<2>();
    if (rel.norm() > 0.05) obs.landmarks.push_back({i, rel});
  }
  std::vector<Eigen::Vector2d> points;
  for (const SeenLine& line : vision.lines) {
    const Eigen::Vector2d a = ObservationVector(camera, line.begin).head<2>();
    const Eigen::Vector2d b = ObservationVector(camera, line.end).head<2>();
    const int n =
        std::max(1, static_cast<int>(std::ceil((b - a).norm() / params.line_point_spacing_m)));
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / n);
      if (p.norm() <= params.max_line_point_distance_m) points.push_back(p);
    }
  }
  const size_t max_points = static_cast<size_t>(std::max(0, params.max_line_points));
  if (points.size() <= max_points) {
    obs.line_points_m = std::move(points);
  } else {
    const double stride = static_cast<double>(points.size()) / static_cast<double>(max_points);
    for (size_t i = 0; i < max_points; ++i) {
      obs.line_points_m.push_back(points[static_cast<size_t>(static_cast<double>(i) * stride)]);
    }
  }
  return obs;
}

Localizer::Localizer(const LocalizerParams& params, std::shared_ptr<const FieldMap> map, Side side,
                     uint64_t seed)
    : params_(params), map_(std::move(map)), side_(side), rng_(seed) {
  if (params_.particles < 2 || params_.particles > 100000) {
    throw core::UsageError("localizer particles {} is outside 2..100000", params_.particles);
  }
  HOLOWALK_CHECK(map_ != nullptr, "the localizer needs a field map");
  landmarks_ = TeamLandmarks(map_->dims, side_);
  ResetUniform();
}

Particle Localizer::DrawUniform() {
  const double hx = map_->dims.length_m / 2 + params_.uniform_margin_m;
  const double hy = map_->dims.width_m / 2 + params_.uniform_margin_m;
  Particle p;
  p.x_m = rng_.Uniform(-hx, hx);
  p.y_m = rng_.Uniform(-hy, hy);
  p.heading_rad = rng_.Uniform(-kPi, kPi);
  return p;
}

void Localizer::ResetUniform() {
  particles_.assign(static_cast<size_t>(params_.particles), Particle{});
  for (Particle& p : particles_) {
    p = DrawUniform();
    p.weight = 1.0 / params_.particles;
  }
  pending_ = {};
  pending_cycles_ = 0;
  w_fast_ = w_slow_ = 0;
  estimate_ = LocalizerEstimate{};
}

void Localizer::ResetToPose(const Pose2& pose, double sigma_m, double sigma_rad) {
  particles_.assign(static_cast<size_t>(params_.particles), Particle{});
  for (Particle& p : particles_) {
    p.x_m = pose.x_m + rng_.Normal(0, sigma_m);
    p.y_m = pose.y_m + rng_.Normal(0, sigma_m);
    p.heading_rad = WrapAngle(pose.heading_rad + rng_.Normal(0, sigma_rad));
    p.weight = 1.0 / params_.particles;
  }
  pending_ = {};
  pending_cycles_ = 0;
  w_fast_ = w_slow_ = 0;
  estimate_ = LocalizerEstimate{};
  estimate_.pose = {pose.x_m, pose.y_m, WrapAngle(pose.heading_rad)};
  estimate_.spread_m = sigma_m;
  estimate_.spread_rad = sigma_rad;
  estimate_.cluster_mass = estimate_.fit = estimate_.confidence = 1.0;
}

void Localizer::SetSide(Side side, bool mirror) {
  if (side == side_) return;
  side_ = side;
  landmarks_ = TeamLandmarks(map_->dims, side_);
  if (!mirror) return;
  for (Particle& p : particles_) {
    p.x_m = -p.x_m;
    p.y_m = -p.y_m;
    p.heading_rad = WrapAngle(p.heading_rad + kPi);
  }
  Pose2& e = estimate_.pose;
  e = {-e.x_m, -e.y_m, WrapAngle(e.heading_rad + kPi)};
}

void Localizer::Move(const Odometry& step) {
  pending_ = Compose(pending_, step);
  ++pending_cycles_;
}

void Localizer::ApplyMotion() {
  const Odometry& m = pending_;
  const double moved = std::hypot(m.forward_m, m.left_m);
  const double k = pending_cycles_;
  auto sq = [](double v) { return v * v; };
  const double sigma_xy = std::sqrt(sq(params_.odometry_translation_noise * moved) +
                                    k * sq(params_.drift_m_per_cycle) + sq(params_.roughen_m));
  const double sigma_turn =
      std::sqrt(sq(params_.odometry_rotation_noise * m.turn_rad) +
                sq(params_.odometry_turn_per_metre_rad * moved) +
                k * sq(params_.drift_rad_per_cycle) + sq(params_.roughen_rad));
  cos_.resize(particles_.size());
  sin_.resize(particles_.size());
  for (size_t i = 0; i < particles_.size(); ++i) {
    Particle& p = particles_[i];
    const double f = m.forward_m + sigma_xy * NearNormal(rng_);
    const double l = m.left_m + sigma_xy * NearNormal(rng_);
    const double turn = m.turn_rad + sigma_turn * NearNormal(rng_);
    const double c = std::cos(p.heading_rad), s = std::sin(p.heading_rad);
    p.x_m += c * f - s * l;
    p.y_m += s * f + c * l;
    p.heading_rad = WrapAngle(p.heading_rad + turn);
    // The new heading's cosine and sine for the measurement update: the old ones turned by a
    // small angle (Taylor to fifth order, error < 1e-6 below 0.3 rad), else computed afresh.
    if (std::abs(turn) < 0.3) {
      const double t2 = turn * turn;
      const double ct = 1 - t2 / 2 * (1 - t2 / 12), st = turn * (1 - t2 / 6 * (1 - t2 / 20));
      cos_[i] = c * ct - s * st;
      sin_[i] = s * ct + c * st;
    } else {
      cos_[i] = std::cos(p.heading_rad);
      sin_[i] = std::sin(p.heading_rad);
    }
  }
  estimate_.pose = Compose(estimate_.pose, pending_);
  pending_ = {};
  pending_cycles_ = 0;
}

void Localizer::Observe(const Observations& obs) {
  ApplyMotion();
  const size_t n = particles_.size();
  const size_t n_obs = obs.landmarks.size() + obs.line_points_m.size();
  if (n_obs == 0) {
    estimate_.fit *= 0.97;
    estimate_.confidence = estimate_.cluster_mass * estimate_.fit;
    estimate_.injected = 0;
    return;
  }

  // Prepare the observations: positions, directions and inverse variances.
  std::vector<PreparedLandmark> lms;
  lms.reserve(obs.landmarks.size());
  for (const LandmarkObservation& o : obs.landmarks) {
    const double d = o.relative_m.norm();
    const double sr =
        params_.landmark_distance_sigma_m + params_.landmark_distance_sigma_fraction * d;
    const double st =
        params_.landmark_bearing_sigma_rad * d + 0.5 * params_.landmark_distance_sigma_m;
    const Eigen::Vector3d& l = landmarks_[static_cast<size_t>(o.landmark)];
    lms.push_back({l.x(), l.y(), o.relative_m.x(), o.relative_m.y(), o.relative_m.x() / d,
                   o.relative_m.y() / d, 1 / (sr * sr), 1 / (st * st)});
  }
  std::vector<PreparedLinePoint> lps;
  lps.reserve(obs.line_points_m.size());
  for (const Eigen::Vector2d& q : obs.line_points_m) {
    const double s = params_.line_sigma_m + params_.line_sigma_fraction * q.norm();
    lps.push_back({q.x(), q.y(), 1 / (s * s)});
  }
  const double cap = params_.outlier_sigmas * params_.outlier_sigmas;

  // Measurement update (log-likelihoods).
  log_likelihood_.resize(n);
  double max_ll = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) {
    const Particle& p = particles_[i];
    const double c = cos_[i], s = sin_[i];
    double ll = 0;
    for (const PreparedLandmark& o : lms) {
      const double ex = p.x_m + c * o.rx - s * o.ry - o.lx;
      const double ey = p.y_m + s * o.rx + c * o.ry - o.ly;
      const double ux = c * o.ux - s * o.uy, uy = s * o.ux + c * o.uy;
      const double er = ex * ux + ey * uy, et = ex * uy - ey * ux;
      ll -= 0.5 * std::min(er * er * o.inv_var_r + et * et * o.inv_var_t, cap);
    }
    for (const PreparedLinePoint& o : lps) {
      const double d = map_->LineDistance(
          Eigen::Vector2d(p.x_m + c * o.qx - s * o.qy, p.y_m + s * o.qx + c * o.qy));
      ll -= 0.5 * std::min(d * d * o.inv_var, cap);
    }
    log_likelihood_[i] = ll;
    max_ll = std::max(max_ll, ll);
  }

  // Recovery statistics: the prior-weighted per-observation likelihood.
  const double inv_obs = 1.0 / static_cast<double>(n_obs);
  double w_avg = 0;
  for (size_t i = 0; i < n; ++i)
    w_avg += particles_[i].weight * std::exp(log_likelihood_[i] * inv_obs);
  if (w_slow_ <= 0) {
    w_slow_ = w_fast_ = w_avg;
  } else {
    w_slow_ += params_.slow_average_rate * (w_avg - w_slow_);
    w_fast_ += params_.fast_average_rate * (w_avg - w_fast_);
  }

  // Posterior weights.
  double total = 0;
  for (size_t i = 0; i < n; ++i) {
    particles_[i].weight *= std::exp(log_likelihood_[i] - max_ll);
    total += particles_[i].weight;
  }
  double sum_sq = 0;
  int best = 0;  // the posterior's best: the estimate's cluster forms around it
  for (size_t i = 0; i < n; ++i) {
    particles_[i].weight /= total;
    sum_sq += particles_[i].weight * particles_[i].weight;
    if (particles_[i].weight > particles_[static_cast<size_t>(best)].weight)
      best = static_cast<int>(i);
  }
  estimate_.fit = std::exp(max_ll * inv_obs);  // how well the likeliest particle explains the frame
  UpdateEstimate(best);

  // Injection share: the short-term likelihood fell below the long-term one, or even the best
  // particle explains the frame badly.
  double share = w_slow_ > 0 ? std::max(0.0, 1.0 - w_fast_ / w_slow_) : 0.0;
  if (estimate_.fit < std::exp(-0.5 * params_.bad_fit_sigmas * params_.bad_fit_sigmas)) {
    share = params_.max_injection_fraction;
  }
  share = std::min(share, params_.max_injection_fraction);
  const int inject = static_cast<int>(std::lround(share * static_cast<double>(n)));
  const double ess = 1.0 / sum_sq;
  if (inject > 0 || ess < params_.resample_ess_fraction * static_cast<double>(n)) {
    Resample(obs, inject);
  }
  estimate_.injected = inject;
}

void Localizer::UpdateEstimate(int best) {
  const Particle b = particles_[static_cast<size_t>(best)];
  const double r2 = params_.cluster_radius_m * params_.cluster_radius_m;
  auto in_cluster = [&](const Particle& p, double& dh) {
    dh = WrapAngle(p.heading_rad - b.heading_rad);
    const double dx = p.x_m - b.x_m, dy = p.y_m - b.y_m;
    return dx * dx + dy * dy <= r2 && std::abs(dh) <= params_.cluster_radius_rad;
  };
  double mass = 0, sx = 0, sy = 0, sh = 0, sxx = 0, shh = 0;
  for (const Particle& p : particles_) {
    double dh = 0;
    if (!in_cluster(p, dh)) continue;
    const double dx = p.x_m - b.x_m, dy = p.y_m - b.y_m;
    mass += p.weight;
    sx += p.weight * dx;
    sy += p.weight * dy;
    sh += p.weight * dh;
    sxx += p.weight * (dx * dx + dy * dy);
    shh += p.weight * dh * dh;
  }
  // Moments about the best particle give the cluster's mean and spread in one pass.
  const double mx = sx / mass, my = sy / mass, mh = sh / mass;
  estimate_.pose = {b.x_m + mx, b.y_m + my, WrapAngle(b.heading_rad + mh)};
  estimate_.spread_m = std::sqrt(std::max(0.0, sxx / mass - mx * mx - my * my));
  estimate_.spread_rad = std::sqrt(std::max(0.0, shh / mass - mh * mh));
  estimate_.cluster_mass = mass;
  estimate_.confidence = mass * estimate_.fit;
}

Particle Localizer::DrawFromObservations(const Observations& obs) {
  const auto& lm = obs.landmarks;
  if (lm.empty()) return DrawUniform();
  Pose2 pose;
  if (lm.size() >= 2) {
    // Two landmarks fix the heading (the direction between them) and then the position.
    const size_t i = rng_.Below(lm.size());
    size_t j = rng_.Below(lm.size() - 1);
    if (j >= i) ++j;
    const Eigen::Vector2d li = landmarks_[static_cast<size_t>(lm[i].landmark)].head<2>();
    const Eigen::Vector2d lj = landmarks_[static_cast<size_t>(lm[j].landmark)].head<2>();
    const Eigen::Vector2d dl = lj - li, dr = lm[j].relative_m - lm[i].relative_m;
    pose.heading_rad = std::atan2(dl.y(), dl.x()) - std::atan2(dr.y(), dr.x());
    const double c = std::cos(pose.heading_rad), s = std::sin(pose.heading_rad);
    auto from = [&](const Eigen::Vector2d& l, const Eigen::Vector2d& r) {
      return Eigen::Vector2d(l.x() - (c * r.x() - s * r.y()), l.y() - (s * r.x() + c * r.y()));
    };
    const Eigen::Vector2d p = 0.5 * (from(li, lm[i].relative_m) + from(lj, lm[j].relative_m));
    pose.x_m = p.x();
    pose.y_m = p.y();
  } else {
    // One landmark: a circle of poses around it, the heading tied to the position.
    const LandmarkObservation& o = lm.front();
    pose.heading_rad = rng_.Uniform(-kPi, kPi);
    const double c = std::cos(pose.heading_rad), s = std::sin(pose.heading_rad);
    const Eigen::Vector3d& l = landmarks_[static_cast<size_t>(o.landmark)];
    pose.x_m = l.x() - (c * o.relative_m.x() - s * o.relative_m.y());
    pose.y_m = l.y() - (s * o.relative_m.x() + c * o.relative_m.y());
  }
  Particle p;
  p.x_m = pose.x_m + rng_.Normal(0, params_.injection_sigma_m);
  p.y_m = pose.y_m + rng_.Normal(0, params_.injection_sigma_m);
  p.heading_rad = WrapAngle(pose.heading_rad + rng_.Normal(0, params_.injection_sigma_rad));
  return p;
}

void Localizer::Resample(const Observations& obs, int inject) {
  const size_t n = particles_.size();
  const size_t keep = n - static_cast<size_t>(inject);
  scratch_.clear();
  scratch_.reserve(n);
  // Systematic resampling of `keep` particles.
  if (keep > 0) {
    const double step = 1.0 / static_cast<double>(keep);
    double u = rng_.Uniform01() * step, cumulative = particles_[0].weight;
    size_t i = 0;
    for (size_t k = 0; k < keep; ++k) {
      while (u > cumulative && i + 1 < n) cumulative += particles_[++i].weight;
      scratch_.push_back(particles_[i]);
      u += step;
    }
  }
  for (int k = 0; k < inject; ++k) scratch_.push_back(DrawFromObservations(obs));
  for (Particle& p : scratch_) p.weight = 1.0 / static_cast<double>(n);
  particles_.swap(scratch_);
}

}  // namespace agent::world_model
