#pragma once
// SimSpark monitor logs: the format rcssserver3d's MonitorLogger writes and RoboViz's log mode
// plays. One monitor message per line; each message is the game-state predicates as one list,
// then the scene: "(RSG 0 1)(...)" for a full scene graph, "(RDS 0 1)(...)" for an update that
// lists the same nodes in the same order, carrying (SLT m0 .. m15) (column-major 4x4 local
// transform) only where a transform changed. Node grammar as rcssserver3d's SparkMonitor prints
// it: "(nd TRF (SLT ...) children)" transforms, "(nd SMN (load MESH ...) (sSc x y z) (sMat M))"
// and "(nd StaticMesh ... (resetMaterials ...))" meshes, "(nd Light ...)" lights; in updates
// "(nd" without a kind.
//
// The writer builds the scene a real server shows: the ball, then per robot an identity transform
// holding one transform per body at its field-frame pose, with the server's meshes, team and
// number materials (and the torso's hidden selection marker); it writes with simspark/sexp.h.
// The field, goals, lights and sky are left to the monitor (RoboViz draws its own). The reader reads logs of either origin back into
// per-message node transforms.
//
//   simspark::MonitorLog log;  ... log.frames.push_back(frame);
//   std::string text = simspark::WriteMonitorLog(log);
//   std::vector<simspark::MonitorMessage> m = simspark::ReadMonitorLog(text);

#include <array>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "agent/field_geometry.h"
#include "agent/nao_model.h"
#include "agent/percept.h"
#include "simspark/monitor_writer.h"

namespace simspark {

struct MonitorRobot {
  agent::Side side = agent::Side::kLeft;
  int unum = 1;
  /// Field-frame poses of the 23 bodies (agent/body_pose.h), construction-frame axes.
  std::array<Eigen::Isometry3d, agent::kNumBodies> bodies;
};

struct MonitorFrame {
  double time_s = 0.0;       ///< the server's (time): simulated time
  double game_time_s = 0.0;
  agent::PlayMode play_mode = agent::PlayMode::kBeforeKickOff;
  int half = 1;
  int score_left = 0;
  int score_right = 0;
  Eigen::Vector3d ball_m = Eigen::Vector3d::Zero();
  std::vector<MonitorRobot> robots;  ///< the same robots, in the same order, in every frame
};

struct MonitorLog {
  agent::FieldGeometry field;
  double ball_radius_m = 0.042;
  double ball_mass_kg = 0.026;
  double half_time_s = 300.0;
  double free_kick_distance_m = 1.3;
  std::string team_left = "Left";
  std::string team_right = "Right";
  std::vector<MonitorFrame> frames;
};

/// The whole log: a full scene first, then one update per further frame, one message a line.
std::string WriteMonitorLog(const MonitorLog& log);

/// One scene node as a log shows it, flattened in scene order (depth-first).
struct MonitorNode {
  std::string kind;    ///< TRF, SMN, StaticMesh, Light; "" in an update
  int depth = 0;       ///< nesting depth (0: top level)
  int parent = -1;     ///< index of the enclosing node, -1 at the top
  bool has_transform = false;
  std::array<double, 16> transform{};  ///< SLT, column-major
  std::string mesh;                    ///< (load NAME ARGS...) as "NAME ARGS..."
  std::vector<std::string> materials;  ///< sMat / resetMaterials
};

struct MonitorMessage {
  bool full = false;  ///< RSG (header) or RDS (update)
  /// Game-state predicates: name -> arguments as written.
  std::map<std::string, std::vector<std::string>> state;
  std::vector<MonitorNode> nodes;
};

/// Reads a log (ours or a real server's): one message per non-empty line. Throws MessageError
/// naming the line when a message is malformed.
std::vector<MonitorMessage> ReadMonitorLog(std::string_view text);

/// The scene state after each message: the header's nodes with every later update's transforms
/// applied (updates must list the header's nodes in order). Throws MessageError on a mismatch.
std::vector<std::vector<MonitorNode>> ResolveMonitorScenes(const std::vector<MonitorMessage>& messages);

/// A node's transform as an isometry (the SLT's rotation and translation).
Eigen::Isometry3d NodeTransform(const MonitorNode& node);

/// The mesh a Nao body carries on a real server (rcssserver3d 0.7.1's monitor, robot type 0:
/// tests/simspark/data/monitor.txt): what (load ...) names, its scale, whether it hangs under the
/// extra transform Rx(-90 deg) Rz(180 deg) (setLocalRotation -90 0 180: naobody, naohead), and its
/// materials, "matTeam" and "matNum" standing for the robot's matLeft/matRight and matNumN.
struct NaoBodyMesh {
  std::string load;  ///< e.g. "models/naobody0.obj", "StdCapsule 0.015 0.08"
  std::array<double, 3> scale{1, 1, 1};
  bool turned = false;
  bool single_material = false;  ///< an SMN (sMat M) rather than a StaticMesh (resetMaterials ...)
  std::vector<std::string> materials;
};
NaoBodyMesh NaoMeshOf(agent::Body body);

/// The meshed bodies of one robot for the live monitor stream (monitor_writer.h's parts): every
/// body but the torso (the stream writer draws that) that carries a model mesh, at its
/// field-frame pose (the turned meshes under their display rotation), with the meshes, scales
/// and team and number materials a log of this file's writer shows. The mass-only spheres and
/// the neck's capsule are left out: they are hidden inside the meshes.
std::vector<MonitorBody> NaoMonitorParts(const std::array<Eigen::Isometry3d, agent::kNumBodies>& bodies,
                                         agent::Side side, int unum);

/// The order a real server lists a Nao's bodies in: torso, neck, head, right arm, left arm,
/// right leg, left leg.
const std::array<agent::Body, agent::kNumBodies>& ServerBodyOrder();

}  // namespace simspark
