#include "agent/world_model/world_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace agent::world_model {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

bool BeamActs(PlayMode mode) {
  return mode == PlayMode::kBeforeKickOff || mode == PlayMode::kGoalLeft ||
         mode == PlayMode::kGoalRight;
}

/// The mean ground position of a seen player's parts, level frame; nullopt with no parts.
std::optional<Eigen::Vector2d> PlayerRelative(const CameraPose& camera, const SeenPlayer& player) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int count = 0;
  for (const auto& part : player.parts) {
    if (!part) continue;
    sum += ObservationVector(camera, *part).head<2>();
    ++count;
  }
  if (count == 0) return std::nullopt;
  return sum / count;
}

std::shared_ptr<const FieldMap> MapOrBuild(std::shared_ptr<const FieldMap> map,
                                           const FieldDims& dims) {
  return map ? std::move(map) : BuildFieldMap(dims);
}

}  // namespace

Odometry NominalWalkOdometry(double step_x_mm, double step_y_mm, double step_turn_rad,
                             double phase_length_s, double dt_s) {
  if (!(phase_length_s > 0)) return {};
  const double per_phase = dt_s / phase_length_s;
  return {step_x_mm / 1000 * per_phase, step_y_mm / 2000 * per_phase, step_turn_rad * per_phase};
}

WorldModel::WorldModel(WorldModelConfig config, uint64_t seed, std::shared_ptr<const FieldMap> map)
    : config_(std::move(config)),
      map_(MapOrBuild(std::move(map), config_.field)),
      localizer_(config_.localizer, map_, Side::kLeft, core::DeriveSeed(seed, "localizer")) {
  state_.team_name = config_.team_name;
  team_key_ = SayTeamKey(config_.team_name);
}

void WorldModel::NoteBeam(const Beam& beam) {
  if (!BeamActs(state_.play_mode)) return;
  const FieldDims& d = map_->dims;
  const Pose2 pose{std::clamp(beam.x_m, -d.length_m / 2, 0.0),
                   std::clamp(beam.y_m, -d.width_m / 2, d.width_m / 2),
                   WrapAngle(beam.rot_deg * kDegToRad)};
  ResetPose(pose);
  stale_cycles_ = config_.beam_stale_cycles;
}

void WorldModel::ResetPose(const Pose2& pose) {
  localizer_.ResetToPose(pose, config_.beam_sigma_m, config_.beam_sigma_rad);
  const LocalizerEstimate& e = localizer_.estimate();
  state_.self.pose = localizer_.pose();
  state_.self.confidence = e.confidence;
  state_.self.spread_m = e.spread_m;
  state_.self.spread_rad = e.spread_rad;
}

const WorldState& WorldModel::Update(const Percept& percept, const Odometry& odometry) {
  const double dt_s = started_ ? std::clamp(percept.time_s - state_.time_s, 0.0, 1.0) : 0.02;
  const bool first = !started_;
  started_ = true;
  state_.time_s = percept.time_s;
  state_.game_time_s = percept.game_time_s;
  state_.play_mode = percept.play_mode;
  state_.side = percept.side;
  state_.unum = percept.unum;
  localizer_.SetSide(percept.side, /*mirror=*/!first);

  fall_ = UpdateFallDetector(config_.fall, fall_, percept);
  state_.fall = fall_.state;
  state_.fallen = fall_.state != FallState::kUpright;

  const bool has_vision = percept.vision.has_value();
  state_.body = UpdateBody(state_.body, percept, dt_s, has_vision || first);

  // Motion: the caller's step, its turn from the gyro's yaw rate about the vertical.
  Odometry step = odometry;
  if (config_.gyro_turn && state_.body.imu.initialised && percept.gyro_deg_s.allFinite()) {
    const Eigen::Vector3d w =
        state_.body.torso_rotation * ConstructionToRobot(percept.gyro_deg_s) * kDegToRad;
    step.turn_rad = w.z() * dt_s;
  }
  localizer_.Move(step);

  // Vision: ignored while fallen and in the stale frames right after a beam.
  const bool use_vision = has_vision && !state_.fallen && stale_cycles_ <= 0;
  if (stale_cycles_ > 0) --stale_cycles_;
  state_.vision_now = use_vision;
  if (use_vision) {
    localizer_.Observe(MakeObservations(config_.localizer, *percept.vision, state_.body.camera));
    state_.self.last_update_s = percept.time_s;
  }
  const LocalizerEstimate& e = localizer_.estimate();
  state_.self.pose = localizer_.pose();
  state_.self.confidence = e.confidence;
  state_.self.spread_m = e.spread_m;
  state_.self.spread_rad = e.spread_rad;
  if (config_.use_ground_truth && percept.truth) {
    const Eigen::Vector2d p =
        FieldToTeam(percept.side, Eigen::Vector2d(percept.truth->torso_position_m.head<2>()));
    const double heading =
        percept.truth->torso_yaw_rad + (percept.side == Side::kRight ? std::numbers::pi : 0.0);
    state_.self.pose = {p.x(), p.y(), WrapAngle(heading)};
    state_.self.confidence = 1.0;
    state_.self.spread_m = state_.self.spread_rad = 0.0;
  }
  state_.self.torso_height_m = state_.body.torso_height_m;

  UpdateBall(percept, dt_s, use_vision);
  UpdatePlayers(percept, use_vision);
  UpdateHeard(percept);
  UpdateAges();
  return state_;
}

void WorldModel::UpdateBall(const Percept& percept, double dt_s, bool use_vision) {
  ball_ = PredictBall(config_.ball, ball_, dt_s);
  state_.ball.seen_now = false;
  const Pose2& pose = state_.self.pose;
  if (use_vision && percept.vision->ball) {
    const Eigen::Vector2d rel =
        ObservationVector(state_.body.camera, *percept.vision->ball).head<2>();
    const double sigma = std::hypot(BallMeasurementSigma(config_.ball, rel.norm()),
                                    state_.self.spread_m + rel.norm() * state_.self.spread_rad);
    ball_ = ObserveBall(config_.ball, ball_, ToTeam(pose, rel), sigma, percept.time_s);
    state_.ball.seen_now = true;
  }
  if (config_.use_ground_truth && percept.truth && percept.truth->ball_position_m) {
    const Eigen::Vector2d p =
        FieldToTeam(percept.side, Eigen::Vector2d(percept.truth->ball_position_m->head<2>()));
    ball_ = ObserveBall(config_.ball, ball_, p, 0.005, percept.time_s);
  }
  BallEstimate& b = state_.ball;
  b.known = ball_.initialised;
  b.position_m = ball_.position_m;
  b.velocity_m_s = ball_.velocity_m_s;
  b.relative_m = ToRelative(pose, ball_.position_m);
  b.last_seen_s = ball_.last_seen_s;
  b.sigma_m = std::sqrt(std::max(0.0, ball_.var_p));
  b.confidence = BallConfidence(config_.ball, ball_, percept.time_s);
}

void WorldModel::UpdatePlayers(const Percept& percept, bool use_vision) {
  if (!use_vision) return;
  const CameraPose& camera = state_.body.camera;
  for (const SeenPlayer& player : percept.vision->players) {
    const auto rel = PlayerRelative(camera, player);
    if (!rel) continue;
    // The agent's own arms and feet: they tell the team name when it is not configured.
    if (player.unum == percept.unum && rel->norm() < config_.self_part_distance_m &&
        (state_.team_name.empty() || player.team == state_.team_name)) {
      if (state_.team_name.empty()) {
        state_.team_name = player.team;
        team_key_ = SayTeamKey(player.team);
      }
      continue;
    }
    if (state_.team_name.empty()) continue;  // cannot tell the teams apart yet
    if (player.unum < 1 || player.unum > kMaxUnum) continue;
    const bool teammate = player.team == state_.team_name;
    if (teammate && player.unum == percept.unum) continue;
    PlayerEstimate& p =
        (teammate ? state_.teammates : state_.opponents)[static_cast<size_t>(player.unum - 1)];
    p.known = true;
    p.position_m = ToTeam(state_.self.pose, *rel);
    p.last_seen_s = percept.time_s;
    p.heard = false;
  }
}

void WorldModel::UpdateHeard(const Percept& percept) {
  if (state_.team_name.empty()) return;
  for (const HeardMessage& heard : percept.heard) {
    if (heard.self) continue;
    const auto m = DecodeSay(heard.message, team_key_);
    if (!m || m->unum == percept.unum) continue;
    PlayerEstimate& p = state_.teammates[static_cast<size_t>(m->unum - 1)];
    if (!p.known || heard.time_s >= p.last_seen_s) {
      p.known = true;
      p.position_m = m->position_m;
      p.last_seen_s = heard.time_s;
      p.heard = true;
      p.fallen = m->fallen;
    }
    // A fresher ball than the own: fuse it, moved on to now by the friction model.
    if (m->has_ball) {
      const double seen_s = heard.time_s - m->ball_age_s;
      if (!ball_.initialised || seen_s > ball_.last_seen_s + config_.heard_ball_newer_s) {
        BallState reported;
        reported.initialised = true;
        reported.position_m = m->ball_position_m;
        reported.velocity_m_s = m->ball_velocity_m_s;
        const Eigen::Vector2d now =
            PredictBallPosition(config_.ball, reported, percept.time_s - seen_s);
        ball_ = ObserveBall(config_.ball, ball_, now, config_.heard_ball_sigma_m, seen_s);
        BallEstimate& b = state_.ball;
        b.known = true;
        b.position_m = ball_.position_m;
        b.velocity_m_s = ball_.velocity_m_s;
        b.relative_m = ToRelative(state_.self.pose, ball_.position_m);
        b.last_seen_s = ball_.last_seen_s;
        b.sigma_m = std::sqrt(std::max(0.0, ball_.var_p));
        b.confidence = BallConfidence(config_.ball, ball_, percept.time_s);
      }
    }
  }
}

void WorldModel::UpdateAges() {
  const double now = state_.time_s;
  state_.ball.age_s = state_.ball.known ? now - state_.ball.last_seen_s : 1e9;
  for (auto* team : {&state_.teammates, &state_.opponents}) {
    for (PlayerEstimate& p : *team) p.age_s = p.known ? now - p.last_seen_s : 1e9;
  }
}

SayMessage WorldModel::OwnMessage() const {
  SayMessage m;
  m.unum = state_.unum;
  m.position_m = state_.self.pose.position();
  m.heading_rad = state_.self.pose.heading_rad;
  m.confidence = state_.self.confidence;
  m.fallen = state_.fallen;
  m.has_ball = state_.ball.known;
  m.ball_position_m = state_.ball.position_m;
  m.ball_velocity_m_s = state_.ball.velocity_m_s;
  m.ball_age_s = state_.ball.age_s;
  return m;
}

std::string WorldModel::SayText() const { return EncodeSay(OwnMessage(), team_key_); }

}  // namespace agent::world_model
