#pragma once
// What the recording commands share (game --replay, replay --db, speed --replay, evaluate
// --replay): the output flags, the provenance written into a replay, and the writers of the two
// formats (holowalk's own, docs/replay-format.md, and the SimSpark monitor log RoboViz plays).

#include <functional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "params/agent_def.h"
#include "referee/game.h"
#include "referee/replay.h"
#include "simspark/monitor_log.h"

namespace app {

struct ReplayOutput {
  std::string path;            ///< empty: no replay
  double hz = 10.0;            ///< --replay-hz
  std::string format = "holowalk";  ///< --format holowalk|roboviz
};

/// Adds --replay-hz and, with `formats`, --format to `cmd` (the path flag is the caller's).
void AddReplayFlags(CLI::App* cmd, ReplayOutput& out, bool formats);
/// Checks the flags before any run starts (usage errors name the flag and the value).
void CheckReplayOutput(const ReplayOutput& out);
/// Writes `replay` to out.path in out.format; prints one line (frames, bytes) on stderr.
/// Returns the processor time it took.
double WriteReplayOutput(const ReplayOutput& out, const referee::Replay& replay);

/// Processor time of this process so far (s).
double ProcessCpuSeconds();

/// The SimSpark monitor log of a replay (bodies by forward kinematics, the half from its events).
simspark::MonitorLog MonitorLogFromReplay(const referee::Replay& replay);

/// An observer that records one single-robot run of `total_cycles` cycles and writes it to
/// out.path when the last cycle has run (a run that ends early on a physics failure is not
/// written). `agent` names the walk; `info` and `title` go into the replay.
std::function<void(const referee::Simulation&)> RecordRunTo(ReplayOutput out, std::string kind,
                                                            int64_t total_cycles, std::string agent,
                                                            nlohmann::ordered_json info,
                                                            std::string title);

/// An agent as a replay's info records it: name, hashes, and each role's set name and hash.
nlohmann::ordered_json AgentInfo(const params::AgentDefinition& def);

/// A game's replay: the recorder installed as `config`'s observer, then the result recorded.
struct RecordedGame {
  referee::GameResult result;
  referee::Replay replay;
  double recording_cpu_s = 0.0;  ///< recorder time inside the game loop (ReplayRecorder::cost_s)
  double game_cpu_s = 0.0;       ///< processor time of the whole game, recording included
};

/// Plays the game the way `holowalk game` does (team names AGENT-L / AGENT-R), recording a replay
/// at `hz` when hz > 0.
RecordedGame PlayGame(const params::AgentDefinition& left, const params::AgentDefinition& right,
                      referee::GameConfig config, double hz);

}  // namespace app
