#pragma once
// Records a replay (referee/replay.h) of a running Simulation: call Observe after every cycle
// (a GameConfig::observer, or a protocol's per-cycle observer). Frames are taken every
// round(50 / hz) cycles; falls and get-ups (the world's referee::IsFallen) are checked every
// cycle, and so are the rules' events when a RulesAdapter runs the game.
//
//   referee::ReplayRecorder recorder(10.0, "game");
//   config.observer = [&](const Simulation& sim, const RulesAdapter& rules) {
//     recorder.Observe(sim, &rules);
//   };
//   ... RunGame(config, ...);
//   referee::Replay replay = recorder.Take();

#include <string>
#include <vector>

#include "referee/replay.h"
#include "referee/rules.h"
#include "referee/simulation.h"

namespace referee {

class RulesAdapter;

class ReplayRecorder {
 public:
  /// `hz` in [kReplayMinHz, kReplayMaxHz] (a usage error naming --replay-hz otherwise).
  ReplayRecorder(double hz, std::string kind);

  /// After a cycle of `sim`. `rules` may be null (protocols without a referee).
  void Observe(const Simulation& sim, const RulesAdapter* rules);
  /// Starts another run (a trial, a task run) in the same replay: its frames follow the last one
  /// in time (each run's simulation starts at 0), after a "run" event carrying `label`.
  void StartRun(std::string label);
  /// A protocol's own event (course segments, trials) at the current time of `sim`.
  void AddEvent(const Simulation& sim, std::string kind, std::string detail);
  /// Forces a frame now (the last state of a run), unless one was taken this cycle.
  void TakeFrame(const Simulation& sim, const RulesAdapter* rules);

  /// Cycles between frames.
  int stride() const { return stride_; }
  Replay& replay() { return replay_; }
  /// The replay so far (moved out).
  Replay Take() { return std::move(replay_); }
  /// Time spent in Observe so far (frames included), summed over its calls on a monotonic
  /// clock: intervals of microseconds, so close to the processor time they took.
  double cost_s() const { return cost_s_; }

 private:
  void Begin(const Simulation& sim);

  Replay replay_;
  int stride_ = 5;
  bool begun_ = false;
  int64_t last_frame_cycle_ = -1;
  double time_offset_s_ = 0.0;  ///< added to each run's simulated and game time
  std::string pending_run_;     ///< the label of a run that has not been observed yet
  bool has_pending_run_ = false;
  std::vector<bool> fallen_;
  double cost_s_ = 0.0;
};

/// Replay events for one cycle's rules events (goal, play_mode, ball_out, ...).
std::vector<ReplayEvent> ReplayEventsOf(const std::vector<RulesEvent>& events,
                                        double time_s);

}  // namespace referee
