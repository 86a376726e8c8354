#pragma once
// The monitor stream as a SimSpark-compatible server writes it (the server side of
// monitor_scene.h; `holowalk serve`'s monitor port): one writer per connected monitor, because
// an update carries only what changed since that monitor's previous message.
//
//   simspark::MonitorStreamWriter writer(simspark::Field2011Parameters());
//   send(writer.Next(snapshot));   // every monitor step: a full description first (and whenever
//                                  // robots came or went, or after RequestFullState), then updates
//
// The scene written is the part of the real server's that monitors and trainers read: per robot
// its torso transform with the torso mesh (models/naobody<type>.obj, materials matLeft|matRight
// and matNum<N>, under the model's -90/0/180 display rotation, as nao_hetero.rsg builds it),
// then one transform and mesh per further body part given; the ball (models/soccerball.obj).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "agent/percept.h"

namespace simspark {

/// A body part drawn with a mesh at a field-frame transform.
struct MonitorBody {
  std::string mesh;  ///< e.g. "models/rthigh.obj"
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  std::vector<std::string> materials;
};

struct MonitorRobotSnapshot {
  agent::Side side = agent::Side::kLeft;
  int unum = 1;
  int robot_type = 0;
  Eigen::Isometry3d torso = Eigen::Isometry3d::Identity();  ///< torso centre, field frame
  std::vector<MonitorBody> parts;                            ///< further bodies (optional)
};

struct MonitorSnapshot {
  double time_s = 0;
  std::string play_mode = "BeforeKickOff";  ///< a PlayModeNames() name
  int half = 1;
  int score_left = 0;
  int score_right = 0;
  std::string team_left;
  std::string team_right;
  std::vector<MonitorRobotSnapshot> robots;
  std::optional<Eigen::Vector3d> ball_m;
};

/// The header's numeric parameters, in the order GameStateItem sends them.
using MonitorParameters = std::vector<std::pair<std::string, double>>;
/// The 2011 field and rules (21 x 14 m; simspark-2011.md section 8).
MonitorParameters Field2011Parameters();

class MonitorStreamWriter {
 public:
  explicit MonitorStreamWriter(MonitorParameters parameters);

  /// The next message for this monitor.
  std::string Next(const MonitorSnapshot& snapshot);
  /// The next message is a full description (the trainer's (reqfullstate)).
  void RequestFullState() { full_requested_ = true; }

 private:
  std::string Predicates(const MonitorSnapshot& snapshot, bool full);
  std::string Scene(const MonitorSnapshot& snapshot, bool full);
  void Transform(std::string& out, size_t& next, const Eigen::Matrix4d& m, bool full);

  MonitorParameters parameters_;
  bool full_requested_ = true;
  std::string layout_;                 ///< robots and parts last described in full
  std::vector<Eigen::Matrix4d> sent_;  ///< each transform as this monitor last received it
  std::optional<std::string> last_play_mode_;
  std::optional<int> last_half_, last_score_left_, last_score_right_;
  bool sent_team_left_ = false, sent_team_right_ = false;
};

}  // namespace simspark
