#include "simspark/monitor_scene.h"

#include <cmath>

#include <fmt/format.h>

#include "simspark/sexp.h"

namespace simspark {

namespace {

constexpr std::string_view kTorsoMeshPrefix = "models/naobody";
constexpr std::string_view kBallMesh = "models/soccerball.obj";

bool IsNode(const Sexp& item) { return item.is_list() && item.head() == "nd"; }

bool StartsWith(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

SceneNode::Kind KindOf(const Sexp& nd, std::string_view message) {
  if (nd.size() < 2 || !nd[1].is_atom()) return SceneNode::Kind::kOther;
  const std::string& word = nd[1].text();
  if (word == "TRF") return SceneNode::Kind::kTransform;
  if (word == "SMN" || word == "StaticMesh") return SceneNode::Kind::kMesh;
  if (word == "Light" || word == "BN") return SceneNode::Kind::kOther;
  throw ErrorAt(message, nd[1].offset(),
                fmt::format("`{}` is not a scene node kind (accepted: TRF, SMN, StaticMesh, "
                            "Light, BN)",
                            word));
}

Eigen::Matrix4d ReadMatrix(const Sexp& slt, std::string_view message) {
  if (slt.size() != 17)
    throw ErrorAt(message, slt.offset(),
                  fmt::format("(SLT ...) takes 16 numbers, got {}", slt.size() - 1));
  Eigen::Matrix4d m;
  for (int i = 0; i < 16; ++i)  // column-major, as salt::Matrix stores it
    m(i % 4, i / 4) = ParseNumber(slt[static_cast<size_t>(i) + 1], message, "an (SLT) element");
  return m;
}

bool ReadVisible(const Sexp& item, std::string_view message) {
  if (item.size() != 2) throw ErrorAt(message, item.offset(), "(setVisible v) takes one value");
  return ParseInteger(item[1], message, "(setVisible 0|1)", 0, 1) == 1;
}

/// Mesh properties of a full description's (nd SMN ...) or (nd StaticMesh ...).
void ReadMesh(const Sexp& nd, std::string_view message, SceneNode& node) {
  for (const Sexp& item : nd.items()) {
    if (!item.is_list()) continue;
    const std::string_view head = item.head();
    if (head == "load") {
      if (item.size() < 2 || !item[1].is_atom())
        throw ErrorAt(message, item.offset(), "(load NAME ...) needs a mesh name");
      node.mesh = item[1].text();
    } else if (head == "sMat" || head == "resetMaterials") {
      for (size_t i = 1; i < item.size(); ++i)
        if (item[i].is_atom()) node.materials.push_back(item[i].text());
    } else if (head == "setVisible") {
      node.visible = ReadVisible(item, message);
    }
  }
}

/// Appends `nd` and its descendants to `nodes` (depth first, as the server lists them).
void AddNodes(const Sexp& nd, int parent, std::string_view message,
              std::vector<SceneNode>& nodes) {
  SceneNode node;
  node.kind = KindOf(nd, message);
  node.parent = parent;
  if (node.kind == SceneNode::Kind::kTransform) {
    const Sexp* slt = nd.Find("SLT");
    if (!slt) throw ErrorAt(message, nd.offset(), "a full description's (nd TRF) has no (SLT)");
    node.local = ReadMatrix(*slt, message);
  } else if (node.kind == SceneNode::Kind::kMesh) {
    ReadMesh(nd, message, node);
  }
  const int index = static_cast<int>(nodes.size());
  nodes.push_back(std::move(node));
  for (const Sexp& child : nd.items())
    if (IsNode(child)) AddNodes(child, index, message, nodes);
}

/// Applies an update's `nd` (and its descendants) to the nodes from `next` on.
void UpdateNodes(const Sexp& nd, int parent, std::string_view message,
                 std::vector<SceneNode>& nodes, size_t& next) {
  if (next >= nodes.size())
    throw ErrorAt(message, nd.offset(),
                  fmt::format("the update describes more nodes than the scene's {}",
                              nodes.size()));
  const int index = static_cast<int>(next++);
  SceneNode& node = nodes[static_cast<size_t>(index)];
  const bool names_mesh = nd.size() >= 2 && nd[1].is_atom();
  if (node.parent != parent || (names_mesh && node.kind != SceneNode::Kind::kMesh))
    throw ErrorAt(message, nd.offset(),
                  fmt::format("update node {} does not match the scene's node there", index));
  for (const Sexp& item : nd.items()) {
    if (!item.is_list()) continue;
    if (item.head() == "SLT") {
      if (node.kind != SceneNode::Kind::kTransform)
        throw ErrorAt(message, item.offset(),
                      fmt::format("update gives (SLT) to node {}, which is not a transform",
                                  index));
      node.local = ReadMatrix(item, message);
    } else if (item.head() == "setVisible") {
      node.visible = ReadVisible(item, message);
    } else if (item.head() == "nd") {
      UpdateNodes(item, index, message, nodes, next);
    }
  }
}

int NearestTransform(const std::vector<SceneNode>& nodes, int node) {
  for (int i = nodes[static_cast<size_t>(node)].parent; i >= 0;
       i = nodes[static_cast<size_t>(i)].parent)
    if (nodes[static_cast<size_t>(i)].kind == SceneNode::Kind::kTransform) return i;
  return -1;
}

int TrailingNumber(std::string_view text, std::string_view prefix) {
  if (!StartsWith(text, prefix)) return -1;
  int n = 0;
  size_t i = prefix.size();
  if (i >= text.size() || !std::isdigit(static_cast<unsigned char>(text[i]))) return -1;
  for (; i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])) && n < 1000; ++i)
    n = n * 10 + (text[i] - '0');
  return n;
}

}  // namespace

double TorsoHeadingRad(const Eigen::Isometry3d& torso) {
  const Eigen::Vector3d forward = torso.linear().col(1);
  return std::atan2(forward.y(), forward.x());
}

double TorsoUprightness(const Eigen::Isometry3d& torso) { return torso.linear()(2, 2); }

void MonitorScene::Read(std::string_view message) {
  const std::vector<Sexp> items = ReadSexps(message);
  if (items.size() < 2 || !items[0].is_list() || !items[0].head().empty())
    throw ErrorAt(message, 0,
                  "a monitor message starts with its list of game-state predicates, e.g. "
                  "((time 0) (play_mode 0))");
  ReadPredicates(items[0], message);
  const Sexp& kind = items[1];
  const bool full = kind.is_list() && kind.head() == "RSG";
  if (!full && !(kind.is_list() && kind.head() == "RDS"))
    throw ErrorAt(message, kind.offset(), "expected (RSG 0 1) or (RDS 0 1) after the predicates");
  if (items.size() != 3 || !items[2].is_list())
    throw ErrorAt(message, kind.offset(), "expected the scene's node list after (RSG|RDS 0 1)");
  if (full) {
    ReadFull(items[2], message);
  } else {
    if (!has_scene())
      throw ErrorAt(message, kind.offset(), "an update (RDS) came before any full description");
    ReadUpdate(items[2], message);
  }
}

void MonitorScene::ReadFull(const Sexp& scene, std::string_view message) {
  std::vector<SceneNode> nodes;
  for (const Sexp& nd : scene.items())
    if (IsNode(nd)) AddNodes(nd, -1, message, nodes);
  nodes_ = std::move(nodes);
  ++full_descriptions_;
}

void MonitorScene::ReadUpdate(const Sexp& scene, std::string_view message) {
  std::vector<SceneNode> nodes = nodes_;  // the scene changes only when the whole update reads
  size_t next = 0;
  for (const Sexp& nd : scene.items())
    if (IsNode(nd)) UpdateNodes(nd, -1, message, nodes, next);
  if (next != nodes.size())
    throw ErrorAt(message, scene.offset(),
                  fmt::format("the update describes {} nodes, the scene has {}", next,
                              nodes.size()));
  nodes_ = std::move(nodes);
  ++updates_;
}

void MonitorScene::ReadPredicates(const Sexp& list, std::string_view message) {
  MonitorGameState g = game_;
  for (const Sexp& p : list.items()) {
    if (!p.is_list() || p.size() < 2 || p.head().empty()) continue;
    const std::string_view name = p.head();
    if (name == "play_modes") {
      g.play_modes.clear();
      for (size_t i = 1; i < p.size(); ++i) g.play_modes.push_back(p[i].text());
    } else if (name == "play_mode") {
      const auto index = ParseInteger(p[1], message, "(play_mode N)", 0, 1000);
      if (static_cast<size_t>(index) >= g.play_modes.size())
        throw ErrorAt(message, p[1].offset(),
                      fmt::format("(play_mode {}) is not in the header's {} play_modes", index,
                                  g.play_modes.size()));
      g.play_mode = g.play_modes[static_cast<size_t>(index)];
    } else if (name == "time") {
      g.time_s = ParseNumber(p[1], message, "(time T)");
    } else if (name == "half") {
      g.half = static_cast<int>(ParseInteger(p[1], message, "(half N)", 0, 10));
    } else if (name == "score_left") {
      g.score_left = static_cast<int>(ParseInteger(p[1], message, "(score_left N)", 0, 1'000'000));
    } else if (name == "score_right") {
      g.score_right =
          static_cast<int>(ParseInteger(p[1], message, "(score_right N)", 0, 1'000'000));
    } else if (name == "team_left") {
      g.team_left = p[1].text();
    } else if (name == "team_right") {
      g.team_right = p[1].text();
    } else if (p.size() == 2 && p[1].is_atom()) {
      try {
        g.parameters[std::string(name)] = ParseNumber(p[1], message, name);
      } catch (const MessageError&) {
        // a predicate holowalk does not read (e.g. a rule item's text): not an error
      }
    }
  }
  game_ = std::move(g);
}

Eigen::Matrix4d MonitorScene::WorldTransform(int node) const {
  Eigen::Matrix4d world = Eigen::Matrix4d::Identity();
  for (int i = node; i >= 0; i = nodes_[static_cast<size_t>(i)].parent)
    if (nodes_[static_cast<size_t>(i)].kind == SceneNode::Kind::kTransform)
      world = nodes_[static_cast<size_t>(i)].local * world;
  return world;
}

std::vector<SceneRobot> MonitorScene::Robots() const {
  std::vector<SceneRobot> robots;
  for (int i = 0; i < static_cast<int>(nodes_.size()); ++i) {
    const SceneNode& mesh = nodes_[static_cast<size_t>(i)];
    if (mesh.kind != SceneNode::Kind::kMesh || !StartsWith(mesh.mesh, kTorsoMeshPrefix)) continue;
    const int offset_node = NearestTransform(nodes_, i);
    const int torso_node = offset_node >= 0 ? NearestTransform(nodes_, offset_node) : -1;
    if (torso_node < 0) continue;
    SceneRobot r;
    r.torso_node = torso_node;
    r.robot_type = std::max(0, TrailingNumber(mesh.mesh, kTorsoMeshPrefix));
    for (const auto& m : mesh.materials) {
      if (m == "matRight") r.side = agent::Side::kRight;
      if (const int n = TrailingNumber(m, "matNum"); n > 0) r.unum = n;
    }
    r.torso.matrix() = WorldTransform(torso_node);
    robots.push_back(r);
  }
  return robots;
}

std::optional<SceneRobot> MonitorScene::FindRobot(agent::Side side, int unum) const {
  for (const auto& r : Robots())
    if (r.side == side && r.unum == unum) return r;
  return std::nullopt;
}

std::optional<Eigen::Vector3d> MonitorScene::BallPosition() const {
  for (int i = 0; i < static_cast<int>(nodes_.size()); ++i) {
    const SceneNode& mesh = nodes_[static_cast<size_t>(i)];
    if (mesh.kind != SceneNode::Kind::kMesh || mesh.mesh != kBallMesh) continue;
    const int t = NearestTransform(nodes_, i);
    if (t >= 0) return WorldTransform(t).block<3, 1>(0, 3);
  }
  return std::nullopt;
}

}  // namespace simspark
