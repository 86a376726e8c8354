#pragma once
// SimSpark's effector messages (agent -> server) to and from holowalk's agent::Action
// (simspark-2011.md 5.1; rcssserver3d 0.7.0's effectors):
//   (scene rsg/agent/nao/nao.rsg)  or  (scene rsg/agent/nao/nao_hetero.rsg TYPE)
//   (init (unum N) (teamname T))
//   (he1 V) ... (rae4 V)   joint velocities, rad/s (ODE's hinge velocity; the server clamps them)
//   (beam X Y ROT)         own-team frame, metres and degrees
//   (say MSG)
//   (syn)                  sync mode: this agent is done with the cycle
// Several effectors share one message.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "agent/percept.h"

namespace simspark {

/// The scene an agent asks for: SimSpark's Nao (`nao.rsg`), or a heterogeneous type.
struct Scene {
  std::string path = "rsg/agent/nao/nao.rsg";
  std::optional<int> robot_type;  ///< nao_hetero.rsg TYPE (servers since 0.6.7)
};

/// The rsg path of heterogeneous Naos (type 0 is the 2011 Nao).
inline constexpr std::string_view kHeteroScenePath = "rsg/agent/nao/nao_hetero.rsg";

std::string WriteScene(const Scene& scene);
/// (init (unum N) (teamname T)); unum 0 lets the server choose.
std::string WriteInit(int unum, std::string_view team);
/// Every joint's velocity (4 decimals, rad/s), then beam and say when present, then (syn) when
/// `sync`. A say that cannot be one atom (a space, a parenthesis) is written quoted, and the
/// server drops it as SimSpark's say effector does.
std::string WriteEffectors(const agent::Action& action, bool sync);

/// One effector message, read (the server side).
struct EffectorMessage {
  std::optional<Scene> scene;
  std::optional<int> init_unum;         ///< (init (unum N)); 0 = any
  std::optional<std::string> init_team; ///< (init (teamname T))
  /// The joints this message set; the others keep their last command.
  agent::JointArray<std::optional<double>> joint_velocity_rad_s{};
  std::optional<agent::Beam> beam;
  std::optional<std::string> say;
  bool syn = false;
  std::vector<std::string> skipped;  ///< effector names not understood (SimSpark ignores them)
};

/// Reads an effector message. Throws simspark::MessageError on malformed input (offset and
/// excerpt in the text).
EffectorMessage ReadEffectors(std::string_view message);

}  // namespace simspark
