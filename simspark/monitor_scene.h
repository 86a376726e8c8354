#pragma once
// The monitor stream of SimSpark's monitor port (spark's SparkMonitor, rcssserver3d 0.6.5-0.7.0),
// read into the scene it describes: every node's transform, every mesh, every robot's torso pose,
// the ball, and the game state.
//
// Each message is three S-expressions:
//   ((FieldLength 21) ... (play_modes BeforeKickOff ...) (time 0) (half 1) (score_left 0) ...)
//   (RSG 0 1)   a full description (the first message, and again whenever nodes were added or
//               removed), or (RDS 0 1), an update
//   ((nd TRF (SLT m0 .. m15) (nd SMN (load models/naobody0.obj) (sSc ..) (resetMaterials ..)))
//    (nd Light ...) ...)
// A full description lists every transform (TRF, with its local 4x4 matrix, column-major), mesh
// (SMN or StaticMesh: mesh name, scale, materials, visibility) and light, nested as in the scene
// graph; nodes of other kinds are left out and their children hang from the nearest described
// ancestor. An update lists the same nodes in the same order, as bare (nd ...), carrying only
// what changed: a transform's SLT when an element moved by more than 0.005, a mesh's visibility.
// Game-state predicates come only when they change (time every message).
//
//   simspark::MonitorScene scene;
//   scene.Read(message);                           // each message from the monitor port, in order
//   for (const auto& r : scene.Robots()) r.torso;  // team, number, torso pose in the field frame
//   scene.game().play_mode;                        // "PlayOn"

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "agent/percept.h"

namespace simspark {

class Sexp;

struct SceneNode {
  enum class Kind { kTransform, kMesh, kOther };  ///< kOther: lights and bare nodes
  Kind kind = Kind::kTransform;
  int parent = -1;  ///< index of the nearest described ancestor; -1 at the top
  Eigen::Matrix4d local = Eigen::Matrix4d::Identity();  ///< transforms: the local transform
  std::string mesh;                    ///< meshes: the (load NAME ...) name
  std::vector<std::string> materials;  ///< meshes: (sMat M) or (resetMaterials M ...)
  bool visible = true;
};

struct MonitorGameState {
  double time_s = 0;
  std::string play_mode;  ///< SimSpark's name ("BeforeKickOff", "PlayOn", ...); "" until sent
  int half = 0;
  int score_left = 0;
  int score_right = 0;
  std::string team_left;
  std::string team_right;
  /// The header's numeric parameters (FieldLength, BallRadius, RuleHalfTime, ...).
  std::map<std::string, double> parameters;
  std::vector<std::string> play_modes;  ///< the header's index -> name table
};

/// A robot in the scene, found by its torso mesh (models/naobody*.obj, whose team and number
/// materials the server sets at init: matLeft/matRight, matNumN).
struct SceneRobot {
  agent::Side side = agent::Side::kLeft;
  int unum = 0;          ///< 0 while the robot has not been given a number (before init)
  int robot_type = 0;    ///< N of models/naobodyN.obj
  int torso_node = -1;   ///< the torso body's transform node
  /// Torso centre and orientation, field frame (the model's x right, y forward, z up).
  Eigen::Isometry3d torso = Eigen::Isometry3d::Identity();
};

/// The direction a torso faces in the field frame (rad; 0 = +x): its local +y axis.
double TorsoHeadingRad(const Eigen::Isometry3d& torso);
/// The z component of the torso's up axis (1 upright, 0 lying).
double TorsoUprightness(const Eigen::Isometry3d& torso);

class MonitorScene {
 public:
  /// Reads the next message of the stream. Throws MessageError (simspark/sexp.h) on malformed
  /// text, on an update before any full description, or on an update whose nodes do not match
  /// the scene (ask for a full description with (reqfullstate) and read on).
  void Read(std::string_view message);

  bool has_scene() const { return full_descriptions_ > 0; }
  int full_descriptions() const { return full_descriptions_; }
  int updates() const { return updates_; }
  const MonitorGameState& game() const { return game_; }
  const std::vector<SceneNode>& nodes() const { return nodes_; }

  /// A node's transform in the field frame (the product of its transform ancestors').
  Eigen::Matrix4d WorldTransform(int node) const;
  /// Every robot, in scene order.
  std::vector<SceneRobot> Robots() const;
  /// The robot of this side and number, if it is in the scene.
  std::optional<SceneRobot> FindRobot(agent::Side side, int unum) const;
  /// The ball's centre (the transform above the models/soccerball.obj mesh).
  std::optional<Eigen::Vector3d> BallPosition() const;

 private:
  void ReadPredicates(const Sexp& list, std::string_view message);
  void ReadFull(const Sexp& scene, std::string_view message);
  void ReadUpdate(const Sexp& scene, std::string_view message);

  std::vector<SceneNode> nodes_;
  MonitorGameState game_;
  int full_descriptions_ = 0;
  int updates_ = 0;
};

}  // namespace simspark
