#include "simspark/perceptors.h"

#include <array>

#include <fmt/format.h>

#include "simspark/sexp.h"

namespace simspark {

namespace {

using agent::PlayMode;

// The play modes by the names GS sends (rcssserver3d soccertypes.h STR_PM_*).
struct ModeName {
  std::string_view name;
  PlayMode mode;
};
constexpr std::array<ModeName, 19> kModeNames = {{
    {"BeforeKickOff", PlayMode::kBeforeKickOff},
    {"KickOff_Left", PlayMode::kKickOffLeft},
    {"KickOff_Right", PlayMode::kKickOffRight},
    {"PlayOn", PlayMode::kPlayOn},
    {"KickIn_Left", PlayMode::kKickInLeft},
    {"KickIn_Right", PlayMode::kKickInRight},
    {"corner_kick_left", PlayMode::kCornerKickLeft},
    {"corner_kick_right", PlayMode::kCornerKickRight},
    {"goal_kick_left", PlayMode::kGoalKickLeft},
    {"goal_kick_right", PlayMode::kGoalKickRight},
    {"offside_left", PlayMode::kOffsideLeft},
    {"offside_right", PlayMode::kOffsideRight},
    {"GameOver", PlayMode::kGameOver},
    {"Goal_Left", PlayMode::kGoalLeft},
    {"Goal_Right", PlayMode::kGoalRight},
    {"free_kick_left", PlayMode::kFreeKickLeft},
    {"free_kick_right", PlayMode::kFreeKickRight},
    // Servers since 2014: the 2011 enum has no direct free kick; the nearest is a free kick.
    {"direct_free_kick_left", PlayMode::kFreeKickLeft},
    {"direct_free_kick_right", PlayMode::kFreeKickRight},
}};

constexpr std::array<std::string_view, agent::kNumBodyParts> kPartNames = {
    "head", "rlowerarm", "llowerarm", "rfoot", "lfoot"};

// Reads one perceptor message; `m` is the whole message (for error excerpts).
class PerceptorReader {
 public:
  explicit PerceptorReader(std::string_view m) : m_(m) {}

  PerceptorMessage Run() {
    for (const Sexp& item : ReadSexps(m_)) {
      if (!item.is_list() || item.head().empty())
        throw ErrorAt(m_, item.offset(), "expected a perceptor (a list starting with its name)");
      Perceptor(item);
    }
    return std::move(out_);
  }

 private:
  [[noreturn]] void Fail(const Sexp& at, std::string_view what) const {
    throw ErrorAt(m_, at.offset(), what);
  }

  double Number(const Sexp& atom, std::string_view what) const { return ParseNumber(atom, m_, what); }

  // The list (NAME a b ...) inside `parent`, which must have exactly `n` values after the name.
  const Sexp& Values(const Sexp& parent, std::string_view name, size_t n) const {
    const Sexp* s = parent.Find(name);
    if (s == nullptr)
      Fail(parent, fmt::format("({} ...) lacks ({}{})", parent.head(), name, n ? " ..." : ""));
    if (s->size() != n + 1)
      Fail(*s, fmt::format("({} ...) has {} values, expected {}", name, s->size() - 1, n));
    return *s;
  }

  std::string_view AtomAt(const Sexp& list, size_t i, std::string_view what) const {
    if (i >= list.size() || !list[i].is_atom()) Fail(list, fmt::format("{}: expected a name", what));
    return list[i].text();
  }

  Eigen::Vector3d Vector(const Sexp& parent, std::string_view name) const {
    const Sexp& v = Values(parent, name, 3);
    const std::string what = fmt::format("({} {} ...)", parent.head(), name);
    return {Number(v[1], what), Number(v[2], what), Number(v[3], what)};
  }

  agent::Polar Pol(const Sexp& pol) const {
    if (pol.head() != "pol" || pol.size() != 4)
      Fail(pol, "expected (pol DISTANCE HORIZONTAL VERTICAL)");
    return {Number(pol[1], "a polar distance"), Number(pol[2], "a polar horizontal angle"),
            Number(pol[3], "a polar vertical angle")};
  }

  // rcssserver3d sends (pol nan nan nan) for what its vision could not place (a line whose
  // clipped end is degenerate, seen in 0.7.1 games several times a minute): the item is not
  // seen this cycle. Only the literal nan of all three values reads so; any other value that is
  // not a finite number stays a MessageError.
  static bool IsNan(const Sexp& atom) {
    if (!atom.is_atom()) return false;
    std::string_view t = atom.text();
    if (!t.empty() && (t.front() == '-' || t.front() == '+')) t.remove_prefix(1);
    return t.size() == 3 && (t[0] | 0x20) == 'n' && (t[1] | 0x20) == 'a' && (t[2] | 0x20) == 'n';
  }

  std::optional<agent::Polar> SeenPol(const Sexp& pol) const {
    if (pol.head() == "pol" && pol.size() == 4 && IsNan(pol[1]) && IsNan(pol[2]) && IsNan(pol[3]))
      return std::nullopt;
    return Pol(pol);
  }

  std::optional<agent::Polar> OnePol(const Sexp& item) const {
    if (item.size() != 2 || !item[1].is_list())
      Fail(item, fmt::format("({} ...) must hold one (pol d h v)", item.head()));
    return SeenPol(item[1]);
  }

  void Unseen(std::string_view where) { out_.skipped.push_back(fmt::format("{} (pol nan)", where)); }

  void Perceptor(const Sexp& p) {
    const std::string_view name = p.head();
    if (name == "time") return Time(p);
    if (name == "GS") return GameState(p);
    if (name == "GYR") return Gyro(p);
    if (name == "ACC") return Accel(p);
    if (name == "HJ") return Joint(p);
    if (name == "FRP") return Foot(p);
    if (name == "See") return See(p);
    if (name == "hear") return Hear(p);
    out_.skipped.emplace_back(name);
  }

  void Time(const Sexp& p) {
    out_.percept.time_s = Number(Values(p, "now", 1)[1], "(time (now ...))");
    out_.has_time = true;
  }

  void GameState(const Sexp& p) {
    out_.has_game_state = true;
    for (size_t i = 1; i < p.size(); ++i) {
      const Sexp& e = p[i];
      const std::string_view key = e.head();
      if (e.size() != 2 || !e[1].is_atom()) Fail(e, "expected (KEY VALUE) in (GS ...)");
      if (key == "t") {
        out_.percept.game_time_s = Number(e[1], "(GS (t ...))");
      } else if (key == "pm") {
        const auto mode = PlayModeFromName(e[1].text());
        if (!mode) Fail(e[1], fmt::format("unknown play mode `{}`", Excerpt(e[1].text(), 0, 32)));
        out_.percept.play_mode = *mode;
        out_.play_mode_name = e[1].text();
      } else if (key == "unum") {
        out_.unum = static_cast<int>(ParseInteger(e[1], m_, "(GS (unum ...))", 0, 99));
      } else if (key == "team") {
        const std::string& t = e[1].text();
        if (t != "left" && t != "right") Fail(e[1], "(GS (team ...)) must be left or right");
        out_.side = t == "left" ? agent::Side::kLeft : agent::Side::kRight;
      } else if (key == "sl" || key == "sr") {
        const int score = static_cast<int>(ParseInteger(e[1], m_, "a GS score", 0, 1'000'000));
        (key == "sl" ? out_.score_left : out_.score_right) = score;
      } else {
        out_.skipped.push_back(fmt::format("GS {}", key));
      }
    }
  }

  void Gyro(const Sexp& p) { out_.percept.gyro_deg_s = Vector(p, "rt"); }
  void Accel(const Sexp& p) { out_.percept.accel_m_s2 = Vector(p, "a"); }

  void Joint(const Sexp& p) {
    const std::string_view name = AtomAt(Values(p, "n", 1), 1, "(HJ (n ...))");
    const double angle = Number(Values(p, "ax", 1)[1], fmt::format("the angle of joint {}", name));
    for (int j = 0; j < agent::kNumJoints; ++j) {
      if (agent::kPerceptorNames[static_cast<size_t>(j)] == name) {
        out_.percept.joint_deg[static_cast<size_t>(j)] = angle;
        ++out_.joints;
        return;
      }
    }
    out_.skipped.push_back(fmt::format("HJ {}", name));
  }

  void Foot(const Sexp& p) {
    const std::string_view name = AtomAt(Values(p, "n", 1), 1, "(FRP (n ...))");
    agent::FootForce f;
    f.centre_m = Vector(p, "c");
    f.force_n = Vector(p, "f");
    if (name == "lf") {
      out_.percept.left_foot = f;
    } else if (name == "rf") {
      out_.percept.right_foot = f;
    } else {
      out_.skipped.push_back(fmt::format("FRP {}", name));
    }
  }

  void See(const Sexp& p) {
    agent::Vision v;
    for (size_t i = 1; i < p.size(); ++i) {
      const Sexp& item = p[i];
      const std::string_view name = item.head();
      if (name.empty()) Fail(item, "expected a named item in (See ...)");
      if (name == "B") {
        v.ball = OnePol(item);
        if (!v.ball) Unseen("See B");
      } else if (name == "P") {
        v.players.push_back(Player(item));
      } else if (name == "L") {
        if (item.size() != 3 || !item[1].is_list() || !item[2].is_list())
          Fail(item, "(L ...) must hold two (pol d h v)");
        const auto a = SeenPol(item[1]);
        const auto b = SeenPol(item[2]);
        if (a && b) {
          v.lines.push_back({*a, *b});
        } else {
          Unseen("See L");
        }
      } else if (!Landmark(item, v)) {
        out_.skipped.push_back(fmt::format("See {}", name));
      }
    }
    out_.percept.vision = std::move(v);
  }

  bool Landmark(const Sexp& item, agent::Vision& v) {
    for (int i = 0; i < agent::kNumLandmarks; ++i) {
      if (agent::kLandmarkNames[static_cast<size_t>(i)] == item.head()) {
        v.landmarks[static_cast<size_t>(i)] = OnePol(item);
        if (!v.landmarks[static_cast<size_t>(i)]) Unseen(fmt::format("See {}", item.head()));
        return true;
      }
    }
    return false;
  }

  agent::SeenPlayer Player(const Sexp& item) {
    agent::SeenPlayer player;
    bool has_id = false;
    for (size_t i = 1; i < item.size(); ++i) {
      const Sexp& e = item[i];
      const std::string_view key = e.head();
      if (key == "team") {
        player.team = std::string(AtomAt(e, 1, "(P (team ...))"));
      } else if (key == "id") {
        if (e.size() != 2) Fail(e, "(P (id ...)) must hold one number");
        player.unum = static_cast<int>(ParseInteger(e[1], m_, "(P (id ...))", 0, 99));
        has_id = true;
      } else if (!Part(e, player)) {
        if (key.empty()) Fail(e, "expected a named item in (P ...)");
        out_.skipped.push_back(fmt::format("P {}", key));
      }
    }
    if (player.team.empty() || !has_id) Fail(item, "(P ...) lacks (team ...) or (id ...)");
    return player;
  }

  bool Part(const Sexp& e, agent::SeenPlayer& player) {
    for (int i = 0; i < agent::kNumBodyParts; ++i) {
      if (kPartNames[static_cast<size_t>(i)] == e.head()) {
        player.parts[static_cast<size_t>(i)] = OnePol(e);
        if (!player.parts[static_cast<size_t>(i)]) Unseen(fmt::format("P {}", e.head()));
        return true;
      }
    }
    return false;
  }

  void Hear(const Sexp& p) {
    // (hear T self|DIR MSG) or, labelled, (hear TEAM T self|DIR MSG).
    if (p.size() != 4 && p.size() != 5)
      Fail(p, fmt::format("(hear ...) has {} values, expected 3 or 4", p.size() - 1));
    for (size_t i = 1; i < p.size(); ++i)
      if (!p[i].is_atom()) Fail(p[i], "(hear ...) values must be atoms");
    const size_t first = p.size() == 5 ? 2 : 1;
    agent::HeardMessage h;
    h.time_s = Number(p[first], "the time of a heard message");
    h.self = p[first + 1].text() == "self";
    if (!h.self) h.direction_deg = Number(p[first + 1], "the direction of a heard message");
    h.message = p[first + 2].text();
    out_.percept.heard.push_back(std::move(h));
    out_.hear_teams.push_back(p.size() == 5 ? p[1].text() : std::string());
  }

  std::string_view m_;
  PerceptorMessage out_;
};

void WriteVector(SexpWriter& w, std::string_view name, const Eigen::Vector3d& v) {
  w.Open(name).Float(v.x()).Float(v.y()).Float(v.z()).Close();
}

void WritePol(SexpWriter& w, const agent::Polar& p) {
  w.Open("pol").Float(p.distance_m).Float(p.horizontal_deg).Float(p.vertical_deg).Close();
}

void WriteVision(SexpWriter& w, const agent::Vision& v,
                 const std::optional<PerceptorExtras::SeeTruth>& truth) {
  w.Open("See");
  for (int i = 0; i < agent::kNumLandmarks; ++i) {
    const auto& l = v.landmarks[static_cast<size_t>(i)];
    if (!l) continue;
    w.Open(agent::kLandmarkNames[static_cast<size_t>(i)]);
    WritePol(w, *l);
    w.Close();
  }
  if (v.ball) {
    w.Open("B");
    WritePol(w, *v.ball);
    w.Close();
  }
  for (const agent::SeenPlayer& p : v.players) {
    w.Open("P").Open("team").Atom(p.team).Close().Open("id").Integer(p.unum).Close();
    for (int i = 0; i < agent::kNumBodyParts; ++i) {
      const auto& part = p.parts[static_cast<size_t>(i)];
      if (!part) continue;
      w.Open(kPartNames[static_cast<size_t>(i)]);
      WritePol(w, *part);
      w.Close();
    }
    w.Close();
  }
  for (const agent::SeenLine& l : v.lines) {
    w.Open("L");
    WritePol(w, l.begin);
    WritePol(w, l.end);
    w.Close();
  }
  if (truth) {
    const auto vec = [&w](std::string_view name, const Eigen::Vector3d& x) {
      w.Open(name).Float(x.x()).Float(x.y()).Float(x.z()).Close();
    };
    vec("mypos", truth->my_pos_m);
    w.Open("myorien").Float(truth->my_orien_deg).Close();
    vec("ballpos", truth->ball_pos_m);
  }
  w.Close();
}

void WriteFoot(SexpWriter& w, std::string_view name, const std::optional<agent::FootForce>& f) {
  if (!f) return;
  w.Open("FRP").Open("n").Atom(name).Close();
  WriteVector(w, "c", f->centre_m);
  WriteVector(w, "f", f->force_n);
  w.Close();
}

}  // namespace

std::optional<agent::PlayMode> PlayModeFromName(std::string_view name) {
  for (const ModeName& m : kModeNames)
    if (m.name == name) return m.mode;
  return std::nullopt;
}

PerceptorMessage ReadPerceptors(std::string_view message) { return PerceptorReader(message).Run(); }

agent::Percept PerceptTracker::Complete(const PerceptorMessage& message) {
  if (message.side) side_ = message.side;
  if (message.unum) unum_ = message.unum;
  if (message.score_left) score_left_ = *message.score_left;
  if (message.score_right) score_right_ = *message.score_right;
  agent::Percept p = message.percept;
  p.side = side_.value_or(agent::Side::kLeft);
  p.unum = unum_.value_or(0);
  return p;
}

std::string WritePerceptors(const agent::Percept& p, const PerceptorStyle& style,
                            const PerceptorExtras& extras) {
  SexpWriter w;
  w.Open("time").Open("now").Float(p.time_s).Close().Close();
  w.Open("GS");
  if (extras.announce_side_unum) {
    w.Open("unum").Integer(p.unum).Close();
    w.Open("team").Atom(p.side == agent::Side::kLeft ? "left" : "right").Close();
  }
  if (style.score) {
    w.Open("sl").Integer(extras.score_left).Close();
    w.Open("sr").Integer(extras.score_right).Close();
  }
  w.Open("t").Float(p.game_time_s).Close();
  w.Open("pm").Atom(agent::PlayModeName(p.play_mode)).Close();
  w.Close();
  w.Open("GYR").Open("n").Atom("torso").Close();
  WriteVector(w, "rt", p.gyro_deg_s);
  w.Close();
  w.Open("ACC").Open("n").Atom("torso").Close();
  WriteVector(w, "a", p.accel_m_s2);
  w.Close();
  for (int j = 0; j < agent::kNumJoints; ++j) {
    w.Open("HJ").Open("n").Atom(agent::kPerceptorNames[static_cast<size_t>(j)]).Close();
    w.Open("ax").Float(p.joint_deg[static_cast<size_t>(j)]).Close().Close();
  }
  WriteFoot(w, "lf", p.left_foot);
  WriteFoot(w, "rf", p.right_foot);
  if (p.vision) WriteVision(w, *p.vision, extras.see_truth);
  for (size_t i = 0; i < p.heard.size(); ++i) {
    const agent::HeardMessage& h = p.heard[i];
    w.Open("hear");
    if (style.label_hear) w.Atom(i < extras.hear_teams.size() ? extras.hear_teams[i] : "unknown");
    w.Float(h.time_s);
    if (h.self) {
      w.Atom("self");
    } else {
      w.Float(h.direction_deg);
    }
    w.Atom(h.message);
    w.Close();
  }
  return w.take();
}

}  // namespace simspark
