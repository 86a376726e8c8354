#include "simspark/monitor_log.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "simspark/sexp.h"

namespace simspark {

namespace {

using agent::Body;

constexpr int kDecimals = 4;            ///< SLT and positions: 0.1 mm, rotation entries 1e-4
constexpr double kUnchangedBelow = 0.005;  ///< as the server: an SLT is resent when any entry moved more

std::array<double, 16> ColumnMajor(const Eigen::Isometry3d& pose) {
  std::array<double, 16> m{};
  const Eigen::Matrix4d& t = pose.matrix();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[static_cast<size_t>(4 * c + r)] = t(r, c);
  return m;
}

bool Changed(const std::array<double, 16>& a, const std::array<double, 16>& b) {
  for (size_t i = 0; i < 16; ++i)
    if (std::abs(a[i] - b[i]) > kUnchangedBelow) return true;
  return false;
}

void Slt(SexpWriter& w, const std::array<double, 16>& m) {
  w.Open("SLT");
  for (const double v : m) w.Number(v);
  w.Close();
}

// The fixed transform the server puts between a body and its naobody/naohead mesh:
// setLocalRotation -90 0 180 = Rx(-90 deg) Ry(0) Rz(180 deg) (salt post-multiplies).
Eigen::Isometry3d TurnedMesh() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.rotate(Eigen::AngleAxisd(-std::numbers::pi / 2, Eigen::Vector3d::UnitX()));
  t.rotate(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()));
  return t;
}

std::string TeamMaterial(agent::Side side) { return side == agent::Side::kLeft ? "matLeft" : "matRight"; }


void Load(SexpWriter& w, std::string_view load) {
  w.Open("load");
  size_t at = 0;
  while (at < load.size()) {
    const size_t end = std::min(load.find(' ', at), load.size());
    w.Atom(load.substr(at, end - at));
    at = end + 1;
  }
  w.Close();
}

// A mesh node; `full`: the header's description, else the update's bare "(nd SMN)".
void MeshNode(SexpWriter& w, const NaoBodyMesh& mesh, const MonitorRobot* robot, bool full,
              bool visible = true) {
  w.Open("nd").Atom(mesh.single_material ? "SMN" : "StaticMesh");
  if (full) {
    w.Open("setVisible").Integer(visible ? 1 : 0).Close();
    if (!visible) w.Open("setTransparent").Close();
    Load(w, mesh.load);
    w.Open("sSc").Number(mesh.scale[0]).Number(mesh.scale[1]).Number(mesh.scale[2]).Close();
    w.Open(mesh.single_material ? "sMat" : "resetMaterials");
    for (const std::string& m : mesh.materials) {
      if (robot && m == "matTeam") w.Atom(TeamMaterial(robot->side));
      else if (robot && m == "matNum") w.Atom(fmt::format("matNum{}", robot->unum));
      else w.Atom(m);
    }
    w.Close();
  }
  w.Close();
}

// A transform node: its SLT when the header describes it or it moved. `last` is updated.
void OpenTransform(SexpWriter& w, const Eigen::Isometry3d& pose, bool full,
                   std::array<double, 16>& last) {
  const auto m = ColumnMajor(pose);
  w.Open("nd");
  if (full) w.Atom("TRF");
  if (full || Changed(m, last)) {
    Slt(w, m);
    last = m;
  }
}

// A fixed transform (identity or the turned mesh's): described in the header only.
void OpenFixed(SexpWriter& w, const Eigen::Isometry3d& pose, bool full) {
  w.Open("nd");
  if (full) {
    w.Atom("TRF");
    Slt(w, ColumnMajor(pose));
  }
}

void BodyNode(SexpWriter& w, const MonitorRobot& robot, Body body, bool full,
              std::array<double, 16>& last) {
  OpenTransform(w, robot.bodies[static_cast<size_t>(body)], full, last);
  const NaoBodyMesh mesh = NaoMeshOf(body);
  if (mesh.turned) {
    OpenFixed(w, TurnedMesh(), full);
    MeshNode(w, mesh, &robot, full);
    w.Close();
  } else {
    MeshNode(w, mesh, &robot, full);
  }
  if (body == Body::kTorso) {  // the monitor's selection marker, hidden
    OpenFixed(w, Eigen::Isometry3d::Identity(), full);
    MeshNode(w, {"StdUnitCylinder 1 1", {0.2, 0.2, 0.02}, false, true, {"matSelect"}}, nullptr, full,
             /*visible=*/false);
    w.Close();
  }
  w.Close();
}

void BallNode(SexpWriter& w, const MonitorLog& log, const Eigen::Vector3d& ball, bool full,
              std::array<double, 16>& last) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = ball;
  OpenTransform(w, pose, full, last);
  const double r = log.ball_radius_m;
  MeshNode(w, {"models/soccerball.obj", {r, r, r}, false, false, {"soccerball_rcs-soccerball.png"}},
           nullptr, full);
  w.Close();
}

void GameState(SexpWriter& w, const MonitorLog& log, const MonitorFrame& f, const MonitorFrame* before) {
  w.Open();
  if (!before) {
    const auto& g = log.field;
    auto param = [&](const char* name, double v) { w.Open(name).Number(v).Close(); };
    param("FieldLength", g.length_m);
    param("FieldWidth", g.width_m);
    param("FieldHeight", 40.0);
    param("GoalWidth", g.goal_width_m);
    param("GoalDepth", g.goal_depth_m);
    param("GoalHeight", g.goal_height_m);
    param("BorderSize", 0.0);
    param("FreeKickDistance", log.free_kick_distance_m);
    param("AgentRadius", 0.4);
    param("BallRadius", log.ball_radius_m);
    param("BallMass", log.ball_mass_kg);
    param("RuleHalfTime", log.half_time_s);
    w.Open("play_modes");
    for (int m = 0; m <= static_cast<int>(agent::PlayMode::kFreeKickRight); ++m)
      w.Atom(agent::PlayModeName(static_cast<agent::PlayMode>(m)));
    w.Close();
  }
  w.Open("time").Number(f.time_s).Close();
  if (!before) {
    w.Open("team_left").Atom(log.team_left).Close();
    w.Open("team_right").Atom(log.team_right).Close();
  }
  if (!before || before->half != f.half) w.Open("half").Integer(f.half).Close();
  if (!before || before->score_left != f.score_left) w.Open("score_left").Integer(f.score_left).Close();
  if (!before || before->score_right != f.score_right)
    w.Open("score_right").Integer(f.score_right).Close();
  if (!before || before->play_mode != f.play_mode)
    w.Open("play_mode").Integer(static_cast<int>(f.play_mode)).Close();
  w.Close();
}

// --- reading ------------------------------------------------------------------------------

void Flatten(const Sexp& node, int depth, int parent, std::vector<MonitorNode>& out) {
  MonitorNode n;
  n.depth = depth;
  n.parent = parent;
  size_t first = 1;
  if (node.size() > 1 && node[1].is_atom()) {
    n.kind = node[1].text();
    first = 2;
  }
  const int self = static_cast<int>(out.size());
  out.push_back(n);
  for (size_t i = first; i < node.size(); ++i) {
    const Sexp& item = node[i];
    if (!item.is_list()) continue;
    const std::string_view head = item.head();
    if (head == "nd") {
      Flatten(item, depth + 1, self, out);
    } else if (head == "SLT") {
      if (item.size() != 17) throw ErrorAt("", item.offset(), "an SLT without 16 numbers");
      out[static_cast<size_t>(self)].has_transform = true;
      for (size_t k = 0; k < 16; ++k)
        out[static_cast<size_t>(self)].transform[k] = ParseNumber(item[k + 1], "", "an SLT entry");
    } else if (head == "load" && item.size() > 1) {
      std::string load = item[1].text();
      for (size_t k = 2; k < item.size(); ++k) load += " " + item[k].text();
      out[static_cast<size_t>(self)].mesh = load;
    } else if (head == "sMat" || head == "resetMaterials") {
      for (size_t k = 1; k < item.size(); ++k) out[static_cast<size_t>(self)].materials.push_back(item[k].text());
    }
  }
}

MonitorMessage ReadMessage(std::string_view line) {
  const std::vector<Sexp> items = ReadSexps(line);
  MonitorMessage m;
  size_t i = 0;
  if (i < items.size() && items[i].is_list() && (items[i].size() == 0 || items[i][0].is_list())) {
    for (const Sexp& p : items[i].items()) {
      if (!p.is_list() || p.head().empty()) continue;
      std::vector<std::string> args;
      for (size_t k = 1; k < p.size(); ++k) args.push_back(p[k].is_atom() ? p[k].text() : ToText(p[k]));
      m.state[std::string(p.head())] = std::move(args);
    }
    ++i;
  }
  if (i >= items.size() || (items[i].head() != "RSG" && items[i].head() != "RDS"))
    throw ErrorAt(line, i < items.size() ? items[i].offset() : line.size(),
                  "expected (RSG 0 1) or (RDS 0 1) after the game state");
  m.full = items[i].head() == "RSG";
  ++i;
  if (i >= items.size() || !items[i].is_list()) throw ErrorAt(line, line.size(), "expected the scene list");
  for (const Sexp& node : items[i].items())
    if (node.is_list() && node.head() == "nd") Flatten(node, 0, -1, m.nodes);
  return m;
}

}  // namespace

NaoBodyMesh NaoMeshOf(Body body) {
  const std::string name(agent::Spec(body).name);
  const auto model = [&](std::string_view stem, double scale, std::vector<std::string> materials) {
    return NaoBodyMesh{fmt::format("models/{}.obj", stem), {scale, scale, scale}, false, false,
                       std::move(materials)};
  };
  const auto sphere = [](const char* material) {
    return NaoBodyMesh{"StdUnitSphere", {0.01, 0.01, 0.01}, false, true, {material}};
  };
  const std::string side(1, name[0]);  // "l" or "r"
  switch (body) {
    case Body::kTorso: {
      NaoBodyMesh m = model("naobody0", 0.1, {"matNum", "matTeam", "matType0", "naowhite"});
      m.turned = true;
      return m;
    }
    case Body::kNeck: return {"StdCapsule 0.015 0.08", {1, 1, 1}, false, true, {"matDarkGrey"}};
    case Body::kHead: {
      NaoBodyMesh m = model("naohead", 0.1, {"matTeam", "naoblack", "naogrey", "naowhite"});
      m.turned = true;
      return m;
    }
    case Body::kLUpperArm:
    case Body::kRUpperArm: return model(side + "upperarm0", 0.07, {"matTeam", "matType0", "naowhite"});
    case Body::kLLowerArm:
    case Body::kRLowerArm: return model(side + "lowerarm", 0.05, {"matTeam", "naowhite"});
    case Body::kRThigh: return model("rthigh", 0.07, {"matNum", "matTeam", "naowhite"});
    case Body::kLThigh: return model("lthigh", 0.07, {"matTeam", "naowhite"});
    case Body::kLShank:
    case Body::kRShank: return model(side + "shank0", 0.08, {"matTeam", "matType0", "naowhite"});
    case Body::kLFoot:
    case Body::kRFoot: return model(side + "foot", 0.08, {"matTeam", "naowhite"});
    case Body::kLAnkle:
    case Body::kRAnkle: return sphere("matRed");
    default: return sphere("matYellow");  // shoulders, elbows, hips: mass-only joint spheres
  }
}

std::vector<MonitorBody> NaoMonitorParts(const std::array<Eigen::Isometry3d, agent::kNumBodies>& bodies,
                                         agent::Side side, int unum) {
  std::vector<MonitorBody> parts;
  for (const Body body : ServerBodyOrder()) {
    const NaoBodyMesh mesh = NaoMeshOf(body);
    if (body == Body::kTorso || mesh.single_material) continue;
    MonitorBody part;
    part.mesh = mesh.load;
    part.pose = bodies[static_cast<size_t>(body)];
    if (mesh.turned) part.pose = part.pose * TurnedMesh();
    part.scale = Eigen::Vector3d(mesh.scale[0], mesh.scale[1], mesh.scale[2]);
    for (const std::string& m : mesh.materials) {
      if (m == "matTeam") part.materials.push_back(std::string(TeamMaterial(side)));
      else if (m == "matNum") part.materials.push_back(fmt::format("matNum{}", unum));
      else part.materials.push_back(m);
    }
    parts.push_back(std::move(part));
  }
  return parts;
}

const std::array<Body, agent::kNumBodies>& ServerBodyOrder() {
  static const std::array<Body, agent::kNumBodies> order = {
      Body::kTorso,     Body::kNeck,      Body::kHead,      Body::kRShoulder, Body::kRUpperArm,
      Body::kRElbow,    Body::kRLowerArm, Body::kLShoulder, Body::kLUpperArm, Body::kLElbow,
      Body::kLLowerArm, Body::kRHip1,     Body::kRHip2,     Body::kRThigh,    Body::kRShank,
      Body::kRAnkle,    Body::kRFoot,     Body::kLHip1,     Body::kLHip2,     Body::kLThigh,
      Body::kLShank,    Body::kLAnkle,    Body::kLFoot};
  return order;
}

std::string WriteMonitorLog(const MonitorLog& log) {
  std::string out;
  if (log.frames.empty()) return out;
  const size_t robots = log.frames.front().robots.size();
  std::vector<std::array<std::array<double, 16>, agent::kNumBodies>> last(robots);
  std::array<double, 16> last_ball{};
  const MonitorFrame* before = nullptr;
  for (const MonitorFrame& f : log.frames) {
    if (f.robots.size() != robots)
      throw core::RuntimeError("monitor log: frame at {} s has {} robots, the first {}", f.time_s,
                               f.robots.size(), robots);
    const bool full = before == nullptr;
    SexpWriter w(kDecimals);
    GameState(w, log, f, before);
    w.Open(full ? "RSG" : "RDS").Integer(0).Integer(1).Close();
    w.Open();
    BallNode(w, log, f.ball_m, full, last_ball);
    for (size_t r = 0; r < robots; ++r) {
      OpenFixed(w, Eigen::Isometry3d::Identity(), full);
      for (const Body b : ServerBodyOrder())
        BodyNode(w, f.robots[r], b, full, last[r][static_cast<size_t>(b)]);
      w.Close();
    }
    w.Close();
    out += w.str();
    out += '\n';
    before = &f;
  }
  return out;
}

std::vector<MonitorMessage> ReadMonitorLog(std::string_view text) {
  std::vector<MonitorMessage> out;
  size_t line_no = 0;
  size_t at = 0;
  while (at < text.size()) {
    size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(at, end - at);
    ++line_no;
    at = end + 1;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    try {
      out.push_back(ReadMessage(line));
    } catch (const MessageError& e) {
      throw MessageError(e.offset(), fmt::format("monitor log line {}: {}", line_no, e.what()));
    }
  }
  return out;
}

std::vector<std::vector<MonitorNode>> ResolveMonitorScenes(const std::vector<MonitorMessage>& messages) {
  std::vector<std::vector<MonitorNode>> scenes;
  std::vector<MonitorNode> scene;
  for (size_t i = 0; i < messages.size(); ++i) {
    const MonitorMessage& m = messages[i];
    if (m.full) {
      scene = m.nodes;
    } else {
      if (scene.empty()) throw MessageError(0, fmt::format("monitor message {}: an update before any full scene", i + 1));
      if (m.nodes.size() != scene.size())
        throw MessageError(0, fmt::format("monitor message {}: an update of {} nodes for a scene of {}",
                                          i + 1, m.nodes.size(), scene.size()));
      for (size_t k = 0; k < scene.size(); ++k)
        if (m.nodes[k].has_transform) {
          scene[k].transform = m.nodes[k].transform;
          scene[k].has_transform = true;
        }
    }
    scenes.push_back(scene);
  }
  return scenes;
}

Eigen::Isometry3d NodeTransform(const MonitorNode& node) {
  Eigen::Matrix4d t;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) t(r, c) = node.transform[static_cast<size_t>(4 * c + r)];
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = t.block<3, 3>(0, 0);
  pose.translation() = t.block<3, 1>(0, 3);
  return pose;
}

}  // namespace simspark
