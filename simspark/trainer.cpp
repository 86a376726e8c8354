#include "simspark/trainer.h"

#include <algorithm>
#include <type_traits>

#include <fmt/format.h>

#include "simspark/sexp.h"

namespace simspark {

namespace {

constexpr int kDecimals = 4;

std::string_view AcceptedTeams() { return "Left, Right, None"; }

TrainerTeam ParseTeam(const Sexp& atom, std::string_view message, std::string_view what) {
  if (atom.is_atom()) {
    if (atom.text() == "Left") return TrainerTeam::kLeft;
    if (atom.text() == "Right") return TrainerTeam::kRight;
    if (atom.text() == "None") return TrainerTeam::kNone;
  }
  throw ErrorAt(message, atom.offset(),
                fmt::format("{} `{}` is not a team (accepted: {})", what, ToText(atom),
                            AcceptedTeams()));
}

/// The one value of (name v): the item after the head.
const Sexp& OneValue(const Sexp& list, std::string_view message, std::string_view what) {
  if (list.size() != 2)
    throw ErrorAt(message, list.offset(),
                  fmt::format("{} takes one value, got {}", what, list.size() - 1));
  return list[1];
}

Eigen::Vector3d ParseVector(const Sexp& list, size_t first, std::string_view message,
                            std::string_view what) {
  if (list.size() < first + 3)
    throw ErrorAt(message, list.offset(), fmt::format("{} needs x y z", what));
  return {ParseNumber(list[first], message, what), ParseNumber(list[first + 1], message, what),
          ParseNumber(list[first + 2], message, what)};
}

void ParsePlayerId(const Sexp& command, std::string_view message, std::optional<int>& unum,
                   std::optional<TrainerTeam>& team) {
  if (const Sexp* u = command.Find("unum"))
    unum = static_cast<int>(
        ParseInteger(OneValue(*u, message, "(unum)"), message, "(unum N)", -1, 99));
  if (const Sexp* t = command.Find("team"))
    team = ParseTeam(OneValue(*t, message, "(team)"), message, "(team T)");
}

AgentCommand ParseAgent(const Sexp& command, std::string_view message) {
  std::optional<int> unum;
  std::optional<TrainerTeam> team;
  ParsePlayerId(command, message, unum, team);
  if (!unum || !team || *unum < 1)
    throw ErrorAt(message, command.offset(),
                  "(agent ...) needs (unum N) with N >= 1 and (team Left|Right) (without them "
                  "rcssserver3d only clears the player selection, which holowalk does not keep)");
  AgentCommand a;
  a.unum = *unum;
  a.team = *team;
  if (const Sexp* pos = command.Find("pos")) {
    if (pos->size() != 4) throw ErrorAt(message, pos->offset(), "(pos x y z) takes 3 numbers");
    a.pos_m = ParseVector(*pos, 1, message, "(agent (pos x y z))");
  }
  if (const Sexp* move = command.Find("move")) {
    if (move->size() != 5)
      throw ErrorAt(message, move->offset(), "(move x y z yaw) takes 4 numbers");
    a.move_pos_m = ParseVector(*move, 1, message, "(agent (move x y z yaw))");
    a.move_yaw_deg = ParseNumber((*move)[4], message, "the yaw of (agent (move x y z yaw))");
  }
  if (const Sexp* b = command.Find("battery"))
    a.battery = ParseNumber(OneValue(*b, message, "(battery)"), message, "(battery v)");
  if (const Sexp* t = command.Find("temperature"))
    a.temperature =
        ParseNumber(OneValue(*t, message, "(temperature)"), message, "(temperature v)");
  return a;
}

BallCommand ParseBall(const Sexp& command, std::string_view message) {
  BallCommand b;
  if (const Sexp* pos = command.Find("pos")) {
    if (pos->size() != 4) throw ErrorAt(message, pos->offset(), "(pos x y z) takes 3 numbers");
    b.pos_m = ParseVector(*pos, 1, message, "(ball (pos x y z))");
  }
  if (const Sexp* vel = command.Find("vel")) {
    if (vel->size() != 4) throw ErrorAt(message, vel->offset(), "(vel x y z) takes 3 numbers");
    b.vel_m_s = ParseVector(*vel, 1, message, "(ball (vel x y z))");
  }
  return b;
}

PlayModeCommand ParsePlayMode(const Sexp& command, std::string_view message) {
  const Sexp& name = OneValue(command, message, "(playMode NAME)");
  const auto& names = PlayModeNames();
  if (!name.is_atom() || std::find(names.begin(), names.end(), name.text()) == names.end()) {
    std::string accepted;
    for (const auto& n : names) accepted += (accepted.empty() ? "" : ", ") + n;
    throw ErrorAt(message, name.offset(),
                  fmt::format("`{}` is not a play mode (accepted: {})", ToText(name), accepted));
  }
  return PlayModeCommand{name.text()};
}

ScoreCommand ParseScore(const Sexp& command, std::string_view message) {
  const Sexp* left = command.Find("left");
  const Sexp* right = command.Find("right");
  if (!left || !right)
    throw ErrorAt(message, command.offset(), "(score (left N) (right M)) needs both scores");
  return ScoreCommand{
      static_cast<int>(ParseInteger(OneValue(*left, message, "(left)"), message,
                                    "(score (left N))", 0, 1'000'000)),
      static_cast<int>(ParseInteger(OneValue(*right, message, "(right)"), message,
                                    "(score (right M))", 0, 1'000'000))};
}

TrainerCommand ParseCommand(const Sexp& command, std::string_view message) {
  const std::string_view head = command.is_list() ? command.head() : std::string_view();
  if (head == "agent") return ParseAgent(command, message);
  if (head == "ball") return ParseBall(command, message);
  if (head == "playMode") return ParsePlayMode(command, message);
  if (head == "kickOff")
    return KickOffCommand{ParseTeam(OneValue(command, message, "(kickOff T)"), message,
                                    "(kickOff T)")};
  if (head == "dropBall") return DropBallCommand{};
  if (head == "reqfullstate") return RequestFullStateCommand{};
  if (head == "killsim") return KillSimCommand{};
  if (head == "getAck") return GetAckCommand{};
  if (head == "time") {
    const double t = ParseNumber(OneValue(command, message, "(time T)"), message, "(time T)");
    if (t < 0) throw ErrorAt(message, command.offset(), "(time T) must not be negative");
    return TimeCommand{t};
  }
  if (head == "score") return ParseScore(command, message);
  PlayerCommand p;
  if (head == "select") p.kind = PlayerCommand::Kind::kSelect;
  else if (head == "kill") p.kind = PlayerCommand::Kind::kKill;
  else if (head == "repos") p.kind = PlayerCommand::Kind::kRepos;
  else
    throw ErrorAt(message, command.offset(),
                  fmt::format("`{}` is not a trainer command (accepted: agent, ball, playMode, "
                              "kickOff, dropBall, reqfullstate, killsim, getAck, time, score, "
                              "select, kill, repos)",
                              Excerpt(ToText(command), 0, 30)));
  ParsePlayerId(command, message, p.unum, p.team);
  return p;
}

void WriteVector(SexpWriter& w, std::string_view name, const Eigen::Vector3d& v) {
  w.Open(name).Number(v.x()).Number(v.y()).Number(v.z()).Close();
}

void WritePlayerId(SexpWriter& w, std::optional<int> unum, std::optional<TrainerTeam> team) {
  if (unum) w.Open("unum").Integer(*unum).Close();
  if (team) w.Open("team").Atom(TrainerTeamName(*team)).Close();
}

}  // namespace

std::string_view TrainerTeamName(TrainerTeam team) {
  switch (team) {
    case TrainerTeam::kLeft: return "Left";
    case TrainerTeam::kRight: return "Right";
    case TrainerTeam::kNone: break;
  }
  return "None";
}

TrainerTeam ToTrainerTeam(agent::Side side) {
  return side == agent::Side::kLeft ? TrainerTeam::kLeft : TrainerTeam::kRight;
}

AgentCommand MoveAgent(int unum, agent::Side team, const Eigen::Vector3d& pos_m,
                       double facing_deg) {
  AgentCommand a;
  a.unum = unum;
  a.team = ToTrainerTeam(team);
  a.move_pos_m = pos_m;
  a.move_yaw_deg = facing_deg - 90.0;
  return a;
}

const std::vector<std::string>& PlayModeNames() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> names;
    for (int i = 0; i <= static_cast<int>(agent::PlayMode::kFreeKickRight); ++i)
      names.emplace_back(agent::PlayModeName(static_cast<agent::PlayMode>(i)));
    names.emplace_back("direct_free_kick_left");
    names.emplace_back("direct_free_kick_right");
    return names;
  }();
  return kNames;
}

std::optional<agent::PlayMode> ToPlayMode(std::string_view name) {
  for (int i = 0; i <= static_cast<int>(agent::PlayMode::kFreeKickRight); ++i)
    if (agent::PlayModeName(static_cast<agent::PlayMode>(i)) == name)
      return static_cast<agent::PlayMode>(i);
  return std::nullopt;
}

std::string WriteTrainerCommand(const TrainerCommand& command) {
  SexpWriter w(kDecimals);
  std::visit(
      [&](const auto& c) {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, AgentCommand>) {
          w.Open("agent");
          WritePlayerId(w, c.unum, c.team);
          if (c.pos_m) WriteVector(w, "pos", *c.pos_m);
          if (c.move_pos_m) {
            w.Open("move").Number(c.move_pos_m->x()).Number(c.move_pos_m->y());
            w.Number(c.move_pos_m->z()).Number(c.move_yaw_deg).Close();
          }
          if (c.battery) w.Open("battery").Number(*c.battery).Close();
          if (c.temperature) w.Open("temperature").Number(*c.temperature).Close();
          w.Close();
        } else if constexpr (std::is_same_v<T, BallCommand>) {
          w.Open("ball");
          if (c.pos_m) WriteVector(w, "pos", *c.pos_m);
          if (c.vel_m_s) WriteVector(w, "vel", *c.vel_m_s);
          w.Close();
        } else if constexpr (std::is_same_v<T, PlayModeCommand>) {
          w.Open("playMode").Atom(c.name).Close();
        } else if constexpr (std::is_same_v<T, KickOffCommand>) {
          w.Open("kickOff").Atom(TrainerTeamName(c.team)).Close();
        } else if constexpr (std::is_same_v<T, DropBallCommand>) {
          w.Open("dropBall").Close();
        } else if constexpr (std::is_same_v<T, RequestFullStateCommand>) {
          w.Open("reqfullstate").Close();
        } else if constexpr (std::is_same_v<T, KillSimCommand>) {
          w.Open("killsim").Close();
        } else if constexpr (std::is_same_v<T, GetAckCommand>) {
          w.Open("getAck").Close();
        } else if constexpr (std::is_same_v<T, TimeCommand>) {
          w.Open("time").Number(c.time_s).Close();
        } else if constexpr (std::is_same_v<T, ScoreCommand>) {
          w.Open("score").Open("left").Integer(c.left).Close();
          w.Open("right").Integer(c.right).Close().Close();
        } else {
          static_assert(std::is_same_v<T, PlayerCommand>);
          const char* name = c.kind == PlayerCommand::Kind::kSelect ? "select"
                             : c.kind == PlayerCommand::Kind::kKill ? "kill"
                                                                     : "repos";
          w.Open(name);
          WritePlayerId(w, c.unum, c.team);
          w.Close();
        }
      },
      command);
  return w.take();
}

TrainerParse ReadTrainerCommands(std::string_view message) {
  TrainerParse parse;
  std::vector<Sexp> items;
  try {
    items = ReadSexps(message);
  } catch (const MessageError& e) {
    parse.errors.emplace_back(fmt::format("trainer message: {}", e.what()));
    return parse;
  }
  for (const Sexp& item : items) {
    try {
      parse.commands.push_back(ParseCommand(item, message));
    } catch (const MessageError& e) {
      parse.errors.emplace_back(fmt::format("trainer command skipped: {}", e.what()));
    }
  }
  return parse;
}

}  // namespace simspark
