#include "simspark/monitor_writer.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "simspark/trainer.h"

namespace simspark {

namespace {

/// An element must move this much before an update carries the transform (SparkMonitor's).
constexpr double kUpdatePrecision = 0.005;
constexpr double kTorsoMeshScale = 0.1;  ///< nao_hetero.rsg: setScale $TorsoLength
constexpr double kBallRadiusM = 0.042;

/// Numbers as the real server's streams print floats: up to 6 significant digits.
std::string Num(double v) { return fmt::format("{:g}", std::isfinite(v) ? v : 0.0); }

/// The torso mesh's display rotation: setLocalRotation -90 0 180 (x, then y, then z, degrees).
Eigen::Matrix4d TorsoMeshOffset() {
  const double d = std::numbers::pi / 180.0;
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(180 * d, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(0, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(-90 * d, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = r;
  return m;
}

std::string Mesh(const std::string& name, const Eigen::Vector3d& scale,
                 const std::vector<std::string>& materials, bool full) {
  if (!full) return "(nd StaticMesh)";
  std::string out = fmt::format("(nd StaticMesh (setVisible 1) (load {}) (sSc {} {} {})", name,
                                Num(scale.x()), Num(scale.y()), Num(scale.z()));
  if (!materials.empty()) {
    out += " (resetMaterials";
    for (const auto& m : materials) out += " " + m;
    out += ")";
  }
  return out + ")";
}

std::string Layout(const MonitorSnapshot& s) {
  std::string layout;
  for (const auto& r : s.robots) {
    layout += fmt::format("{}{}:{}:", r.side == agent::Side::kLeft ? 'L' : 'R', r.unum,
                          r.robot_type);
    for (const auto& p : r.parts) layout += p.mesh + ",";
    layout += ";";
  }
  return layout + (s.ball_m ? "ball" : "");
}

}  // namespace

MonitorParameters Field2011Parameters() {
  // rcssserver3d 0.6.5's naosoccersim.rb, in GameStateItem's order.
  return {{"FieldLength", 21.0},       {"FieldWidth", 14.0},       {"FieldHeight", 40.0},
          {"GoalWidth", 2.1},          {"GoalDepth", 0.6},         {"GoalHeight", 0.8},
          {"BorderSize", 0.0},         {"FreeKickDistance", 1.3},  {"WaitBeforeKickOff", 2.0},
          {"AgentRadius", 0.4},        {"BallRadius", kBallRadiusM}, {"BallMass", 0.026},
          {"RuleGoalPauseTime", 3.0},  {"RuleKickInPauseTime", 1.0}, {"RuleHalfTime", 300.0}};
}

MonitorStreamWriter::MonitorStreamWriter(MonitorParameters parameters)
    : parameters_(std::move(parameters)) {}

std::string MonitorStreamWriter::Next(const MonitorSnapshot& snapshot) {
  const std::string layout = Layout(snapshot);
  const bool full = full_requested_ || layout != layout_;
  if (full) {
    layout_ = layout;
    sent_.clear();
    full_requested_ = false;
  }
  std::string out = Predicates(snapshot, full);
  out += full ? "(RSG 0 1)" : "(RDS 0 1)";
  out += Scene(snapshot, full);
  return out;
}

std::string MonitorStreamWriter::Predicates(const MonitorSnapshot& s, bool full) {
  std::string out = "(";
  if (full) {
    for (const auto& [name, value] : parameters_) out += fmt::format("({} {})", name, Num(value));
    out += "(play_modes";
    for (const auto& m : PlayModeNames()) out += " " + m;
    out += ")";
    last_play_mode_.reset();
    last_half_.reset();
    last_score_left_.reset();
    last_score_right_.reset();
    sent_team_left_ = sent_team_right_ = false;
  }
  out += fmt::format("(time {})", Num(s.time_s));
  if (!sent_team_left_ && !s.team_left.empty()) {
    out += fmt::format("(team_left {})", s.team_left);
    sent_team_left_ = true;
  }
  if (!sent_team_right_ && !s.team_right.empty()) {
    out += fmt::format("(team_right {})", s.team_right);
    sent_team_right_ = true;
  }
  if (last_half_ != s.half) out += fmt::format("(half {})", s.half);
  if (last_score_left_ != s.score_left) out += fmt::format("(score_left {})", s.score_left);
  if (last_score_right_ != s.score_right) out += fmt::format("(score_right {})", s.score_right);
  if (last_play_mode_ != s.play_mode) {
    const auto& names = PlayModeNames();
    const auto it = std::find(names.begin(), names.end(), s.play_mode);
    out += fmt::format("(play_mode {})", it == names.end() ? 0 : it - names.begin());
  }
  last_half_ = s.half;
  last_score_left_ = s.score_left;
  last_score_right_ = s.score_right;
  last_play_mode_ = s.play_mode;
  return out + ")";
}

void MonitorStreamWriter::Transform(std::string& out, size_t& next, const Eigen::Matrix4d& m,
                                    bool full) {
  out += full ? "(nd TRF" : "(nd";
  bool send = full || next >= sent_.size();
  if (!send) send = (m - sent_[next]).cwiseAbs().maxCoeff() > kUpdatePrecision;
  if (send) {
    out += " (SLT";
    for (int i = 0; i < 16; ++i) out += " " + Num(m(i % 4, i / 4));
    out += ")";
    if (next >= sent_.size()) sent_.resize(next + 1);
    sent_[next] = m;
  }
  ++next;
}

std::string MonitorStreamWriter::Scene(const MonitorSnapshot& s, bool full) {
  static const Eigen::Matrix4d kOffset = TorsoMeshOffset();
  std::string out = "(";
  size_t next = 0;
  for (const auto& r : s.robots) {
    Transform(out, next, r.torso.matrix(), full);
    Transform(out, next, kOffset, full);
    const std::vector<std::string> materials = {
        r.side == agent::Side::kLeft ? "matLeft" : "matRight", fmt::format("matNum{}", r.unum)};
    out += Mesh(fmt::format("models/naobody{}.obj", r.robot_type),
                Eigen::Vector3d::Constant(kTorsoMeshScale), materials, full);
    out += "))";
    for (const auto& p : r.parts) {
      Transform(out, next, p.pose.matrix(), full);
      out += Mesh(p.mesh, p.scale, p.materials, full) + ")";
    }
  }
  if (s.ball_m) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.block<3, 1>(0, 3) = *s.ball_m;
    Transform(out, next, m, full);
    out += Mesh("models/soccerball.obj", Eigen::Vector3d::Constant(kBallRadiusM), {}, full) + ")";
  }
  return out + ")";
}

}  // namespace simspark
