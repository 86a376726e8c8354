#pragma once
// One agent's world model from the Percept alone (DESIGN 3: no ground truth, except in the
// single-robot protocols when `use_ground_truth` is set): its own pose in the team frame (own
// goal at -x) from the localiser, the ball from its filter, teammates and opponents from vision
// and teammates from say messages, the fallen flag and the game state.
//
//   auto map = world_model::BuildFieldMap(world_model::FieldDims2011());  // share among agents
//   world_model::WorldModel wm({.team_name = "holowalk"}, core::DeriveSeed(seed, "wm/left/3"),
//   map); wm.NoteBeam(beam);                         // whenever the agent sends a beam const
//   WorldState& w = wm.Update(percept, odometry);   // every cycle if (IsSayTurn(w.time_s, w.unum,
//   9)) action.say = wm.SayText();
//
// Odometry is the torso's motion over the last cycle in the robot frame (e.g. the walk
// engine's nominal step velocity times 0.02 s). By default its turn is replaced by the gyro's
// yaw rate (the 2011 gyro has no noise), which is better than any model of the walk.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>

#include "agent/fall.h"
#include "agent/nao_model.h"
#include "agent/percept.h"
#include "agent/world_model/ball_filter.h"
#include "agent/world_model/camera.h"
#include "agent/world_model/field_map.h"
#include "agent/world_model/localizer.h"
#include "agent/world_model/say_codec.h"

namespace agent::world_model {

struct WorldModelConfig {
  std::string team_name;  ///< own team (tells teammates in vision; keys say messages). Empty:
                          ///< learnt when the agent sees its own arm or foot
  FieldDims field{};      ///< used when no map is passed in
  LocalizerParams localizer{};
  BallFilterParams ball{};
  FallParams fall{};
  bool gyro_turn = true;          ///< odometry turn from the gyro instead of the caller's
  bool use_ground_truth = false;  ///< single-robot protocols only: pose and ball from `truth`
  double beam_sigma_m = 0.03;     ///< particle spread around a beam pose
  double beam_sigma_rad = 0.03;
  int beam_stale_cycles = 2;           ///< vision frames this many cycles after a beam are stale
  double heard_ball_sigma_m = 0.3;     ///< a teammate's ball report's position sigma
  double heard_ball_newer_s = 0.5;     ///< used when this much fresher than the own sighting
  double self_part_distance_m = 0.45;  ///< a seen own-unum player this near is the agent itself
};

/// The agent itself.
struct SelfEstimate {
  Pose2 pose;                 ///< team frame, torso centre on the ground
  double torso_height_m = 0;  ///< from the legs' kinematics
  double confidence = 0;      ///< localiser confidence [0, 1]
  double spread_m = 0;
  double spread_rad = 0;
  double last_update_s = -1;  ///< time of the last vision update
};

struct BallEstimate {
  bool known = false;                                      ///< seen (or heard) at least once
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();    ///< team frame
  Eigen::Vector2d velocity_m_s = Eigen::Vector2d::Zero();  ///< team frame
  Eigen::Vector2d relative_m = Eigen::Vector2d::Zero();    ///< level frame (x forward, y left)
  double last_seen_s = -1;  ///< time of the last sighting (own or heard)
  double age_s = 1e9;       ///< time since then
  double sigma_m = 1e3;     ///< position sigma
  double confidence = 0;    ///< [0, 1]
  bool seen_now = false;    ///< seen in this cycle's vision frame
};

struct PlayerEstimate {
  bool known = false;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  ///< team frame
  double last_seen_s = -1;
  double age_s = 1e9;
  bool heard = false;   ///< the latest came from a say message (else vision)
  bool fallen = false;  ///< from a say message
};

struct WorldState {
  double time_s = 0;
  double game_time_s = 0;
  PlayMode play_mode = PlayMode::kBeforeKickOff;
  Side side = Side::kLeft;
  int unum = 0;
  bool fallen = false;
  FallState fall = FallState::kUpright;
  bool vision_now = false;  ///< this cycle carried a (used) vision frame
  SelfEstimate self;
  BallEstimate ball;
  std::array<PlayerEstimate, kMaxUnum>
      teammates{};  ///< index unum - 1; the agent's own stays unknown
  std::array<PlayerEstimate, kMaxUnum> opponents{};
  BodyEstimate body;
  std::string team_name;  ///< as configured or learnt
};

/// The torso's nominal motion over `dt_s` for a walk step (per phase of `phase_length_s`): the
/// torso moves step_x per phase forward but half of step_y sideways (DESIGN 6.2,
/// utaustinvilla-walk.md 2.5). E.g. NominalWalkOdometry(walker.status().step.x_mm, ...y_mm,
/// ...turn_rad, params.phase_length_s, 0.02) while walking, zero while standing or fallen.
Odometry NominalWalkOdometry(double step_x_mm, double step_y_mm, double step_turn_rad,
                             double phase_length_s, double dt_s);

class WorldModel {
 public:
  /// `map` may be shared by many agents; null builds one for config.field.
  WorldModel(WorldModelConfig config, uint64_t seed, std::shared_ptr<const FieldMap> map = nullptr);

  /// One cycle.
  const WorldState& Update(const Percept& percept, const Odometry& odometry);

  /// The agent sent this beam (team coordinates): where the play mode lets it act, the pose is
  /// known (clamped to the own half, as the server does).
  void NoteBeam(const Beam& beam);
  /// Puts the localiser at a pose (tests, protocols).
  void ResetPose(const Pose2& pose);

  /// This agent's message (call in its say turn).
  SayMessage OwnMessage() const;
  std::string SayText() const;

  const WorldState& state() const { return state_; }
  const Localizer& localizer() const { return localizer_; }
  const BallState& ball_filter() const { return ball_; }
  const WorldModelConfig& config() const { return config_; }

 private:
  void UpdateBall(const Percept& percept, double dt_s, bool use_vision);
  void UpdatePlayers(const Percept& percept, bool use_vision);
  void UpdateHeard(const Percept& percept);
  void UpdateAges();

  WorldModelConfig config_;
  std::shared_ptr<const FieldMap> map_;
  Localizer localizer_;
  BallState ball_;
  FallDetector fall_;
  WorldState state_;
  bool started_ = false;
  int stale_cycles_ = 0;
  uint16_t team_key_ = 0;
};

}  // namespace agent::world_model
