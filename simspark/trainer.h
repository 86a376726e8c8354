#pragma once
// The trainer commands of SimSpark's monitor port (3200 by default; same 4-byte length framing
// as the agent port), as rcssserver3d 0.6.5-0.7.0's TrainerCommandParser reads them. A trainer
// (a monitor, a referee tool, UT Austin Villa's optimisation agents) sends one or more of them
// in a message:
//
//   (agent (unum 2) (team Left) (pos -12 0 0.4))        place rigidly (keeps the orientation)
//   (agent (unum 2) (team Left) (move -12 0 0.4 -90))   place and turn: raw yaw in degrees of
//                                                       the model frame (0 faces +y, -90 +x)
//   (agent (unum 2) (team Left) (battery 1) (temperature 30))
//   (ball (pos 0 -9 0.042) (vel 0 0 0))                 either or both
//   (playMode PlayOn)                                    SimSpark's play mode names
//   (kickOff Left|Right|None) (dropBall) (reqfullstate) (killsim) (getAck)
//   (time 12.5) (score (left 1) (right 0))
//   (select (unum 2) (team Left)) (kill (unum 2) (team Left)) (repos (unum 2) (team Left))
//
//   std::string m = simspark::WriteTrainerCommand(simspark::MoveAgent{2, agent::Side::kLeft,
//                                                 {-12, 0, 0.4}, -90});
//   simspark::TrainerParse p = simspark::ReadTrainerCommands(m);   // p.commands[0] is MoveAgent
//
// Reading is the server side (holowalk serve): like the real server, a malformed or unknown
// predicate does not stop the rest of the message; each one gives an entry in `errors` naming
// the bytes and what is accepted.

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "agent/percept.h"

namespace simspark {

/// The team words trainer commands use (TrainerCommandParser's team index map).
enum class TrainerTeam { kLeft, kRight, kNone };
std::string_view TrainerTeamName(TrainerTeam team);
TrainerTeam ToTrainerTeam(agent::Side side);

/// (agent (unum N) (team T) ...): `pos` moves the robot rigidly, `move` moves it and sets its
/// yaw; without `unum` and `team` the real server clears the player selection instead.
struct AgentCommand {
  int unum = 0;
  TrainerTeam team = TrainerTeam::kLeft;
  std::optional<Eigen::Vector3d> pos_m;
  std::optional<Eigen::Vector3d> move_pos_m;
  double move_yaw_deg = 0;  ///< model-frame yaw with `move`: 0 faces +y, -90 faces +x
  std::optional<double> battery;
  std::optional<double> temperature;
};

/// Places an agent at `pos_m` facing field direction `facing_deg` (0 = +x, 90 = +y): the raw
/// yaw SimSpark's `move` takes is facing_deg - 90.
AgentCommand MoveAgent(int unum, agent::Side team, const Eigen::Vector3d& pos_m,
                       double facing_deg);

struct BallCommand {
  std::optional<Eigen::Vector3d> pos_m;
  std::optional<Eigen::Vector3d> vel_m_s;
};

/// SimSpark's play modes by the names the trainer and the monitor use: agent::PlayMode's 17 and
/// the two direct free kicks added after 2011 (indices 17 and 18 in 0.7.0).
struct PlayModeCommand {
  std::string name;  ///< one of PlayModeNames()
};

/// SimSpark 0.7.0's play mode names in its enum order (TPlayMode).
const std::vector<std::string>& PlayModeNames();
/// The agent::PlayMode of a SimSpark name; nullopt for names holowalk's world does not have.
std::optional<agent::PlayMode> ToPlayMode(std::string_view name);

struct KickOffCommand {
  TrainerTeam team = TrainerTeam::kNone;
};
struct DropBallCommand {};
struct RequestFullStateCommand {};
struct KillSimCommand {};
struct GetAckCommand {};
struct TimeCommand {
  double time_s = 0;
};
struct ScoreCommand {
  int left = 0;
  int right = 0;
};
/// select, kill and repos name a player (or, without unum/team, the selected one).
struct PlayerCommand {
  enum class Kind { kSelect, kKill, kRepos } kind = Kind::kSelect;
  std::optional<int> unum;
  std::optional<TrainerTeam> team;
};

using TrainerCommand =
    std::variant<AgentCommand, BallCommand, PlayModeCommand, KickOffCommand, DropBallCommand,
                 RequestFullStateCommand, KillSimCommand, GetAckCommand, TimeCommand,
                 ScoreCommand, PlayerCommand>;

/// One command as the real server reads it (numbers with up to 6 significant digits).
std::string WriteTrainerCommand(const TrainerCommand& command);

struct TrainerParse {
  std::vector<TrainerCommand> commands;
  std::vector<std::string> errors;  ///< one per predicate that was skipped
};

/// Reads every command of one monitor-port message. A message that is not S-expressions at all
/// gives one error and no commands.
TrainerParse ReadTrainerCommands(std::string_view message);

}  // namespace simspark
