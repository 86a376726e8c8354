#include "simspark/effectors.h"

#include <fmt/format.h>

#include "simspark/sexp.h"

namespace simspark {

namespace {

class EffectorReader {
 public:
  explicit EffectorReader(std::string_view m) : m_(m) {}

  EffectorMessage Run() {
    for (const Sexp& item : ReadSexps(m_)) {
      if (!item.is_list() || item.head().empty())
        throw ErrorAt(m_, item.offset(), "expected an effector (a list starting with its name)");
      Effector(item);
    }
    return std::move(out_);
  }

 private:
  [[noreturn]] void Fail(const Sexp& at, std::string_view what) const {
    throw ErrorAt(m_, at.offset(), what);
  }

  void Count(const Sexp& e, size_t n) const {
    if (e.size() != n + 1)
      Fail(e, fmt::format("({} ...) has {} values, expected {}", e.head(), e.size() - 1, n));
    for (size_t i = 1; i < e.size(); ++i)
      if (!e[i].is_atom()) Fail(e[i], fmt::format("({} ...) values must be atoms", e.head()));
  }

  void Effector(const Sexp& e) {
    const std::string_view name = e.head();
    for (int j = 0; j < agent::kNumJoints; ++j) {
      if (agent::kEffectorNames[static_cast<size_t>(j)] == name) {
        Count(e, 1);
        out_.joint_velocity_rad_s[static_cast<size_t>(j)] =
            ParseNumber(e[1], m_, fmt::format("the velocity of ({} ...)", name));
        return;
      }
    }
    if (name == "syn") {
      Count(e, 0);
      out_.syn = true;
    } else if (name == "beam") {
      Count(e, 3);
      out_.beam = agent::Beam{ParseNumber(e[1], m_, "(beam X ...)"), ParseNumber(e[2], m_, "(beam . Y .)"),
                              ParseNumber(e[3], m_, "(beam ... ROT)")};
    } else if (name == "say") {
      Count(e, 1);
      out_.say = e[1].text();
    } else if (name == "scene") {
      Scene(e);
    } else if (name == "init") {
      Init(e);
    } else {
      out_.skipped.emplace_back(name);
    }
  }

  void Scene(const Sexp& e) {
    if (e.size() != 2 && e.size() != 3) Fail(e, "(scene PATH [TYPE]) expected");
    Count(e, e.size() - 1);
    simspark::Scene s;
    s.path = e[1].text();
    if (e.size() == 3) s.robot_type = static_cast<int>(ParseInteger(e[2], m_, "(scene PATH TYPE)", 0, 99));
    out_.scene = std::move(s);
  }

  void Init(const Sexp& e) {
    for (size_t i = 1; i < e.size(); ++i) {
      const Sexp& kv = e[i];
      if (kv.size() != 2 || !kv[1].is_atom()) Fail(kv, "expected (unum N) or (teamname T) in (init ...)");
      if (kv.head() == "unum") {
        out_.init_unum = static_cast<int>(ParseInteger(kv[1], m_, "(init (unum ...))", 0, 99));
      } else if (kv.head() == "teamname") {
        out_.init_team = kv[1].text();
      } else {
        out_.skipped.push_back(fmt::format("init {}", kv.head()));
      }
    }
  }

  std::string_view m_;
  EffectorMessage out_;
};

}  // namespace

std::string WriteScene(const Scene& scene) {
  SexpWriter w;
  w.Open("scene").Atom(scene.path);
  if (scene.robot_type) w.Integer(*scene.robot_type);
  w.Close();
  return w.take();
}

std::string WriteInit(int unum, std::string_view team) {
  SexpWriter w;
  w.Open("init").Open("unum").Integer(unum).Close().Open("teamname").Atom(team).Close().Close();
  return w.take();
}

std::string WriteEffectors(const agent::Action& action, bool sync) {
  SexpWriter w(4);
  for (int j = 0; j < agent::kNumJoints; ++j)
    w.Open(agent::kEffectorNames[static_cast<size_t>(j)])
        .Number(action.joint_velocity_rad_s[static_cast<size_t>(j)])
        .Close();
  if (action.beam) w.Open("beam").Number(action.beam->x_m).Number(action.beam->y_m).Number(action.beam->rot_deg).Close();
  if (action.say) w.Open("say").Atom(*action.say).Close();
  if (sync) w.Open("syn").Close();
  return w.take();
}

EffectorMessage ReadEffectors(std::string_view message) { return EffectorReader(message).Run(); }

}  // namespace simspark
