#pragma once
// The learning report (DESIGN 6.3-6.4, 9): per-generation numbers of one or more learning stores
// (written by `holowalk learn --db`, schema in params/learn.h) as tables or JSON, and the
// paper's figures drawn as SVG by gnuplot (Debian package gnuplot-nox; scripts/setup installs
// it), which is driven through a script file with Boost.Process:
//   Figure 4: best-so-far and generation-best fitness against generation, one colour per run
//             (solid: best so far, dashed: the generation's best), labelled by task.
//   Figure 5: the directional reward weights (forward, backward, sideways) against generation,
//             one panel per run of the modified goToTarget task: the weights the run's rule
//             chose from each generation's results (learn_generation.recorded_*: for dynamic
//             and dynamic-average runs the weights the next generation used; for static runs
//             the weights the dynamic rule would have chosen, shown for comparison as in the
//             paper, not used).
// Generations are numbered from 1 here (the store counts from 0), as `holowalk learn` prints
// them.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "params/reward_weights.h"
#include "reports/table.h"

namespace reports {

struct LearningGeneration {
  int generation = 0;  ///< from 1
  double best_fitness = 0;
  double mean_fitness = 0;
  double best_so_far_fitness = 0;
  int best_so_far_generation = 0;  ///< from 1
  double sigma = 0;
  std::int64_t evaluations = 0;
  int failed = 0;
  int invalid = 0;
  int physics = 0;
  params::RewardWeights used;                     ///< the weights this generation's fitness used
  std::optional<params::RewardWeights> recorded;  ///< chosen from its results (Figure 5)
  double wall_s = 0;
};

struct LearningRun {
  std::string path;   ///< the store
  std::string label;  ///< the task, made unique among the runs of one report
  std::string task;
  std::string reward;     ///< the task's reward rule
  std::string weighting;  ///< static, dynamic, dynamic-average
  std::string policy;
  std::string course;  ///< empty when the task has none
  int population = 0;
  int generations_planned = 0;
  int trials = 0;
  std::uint64_t seed = 0;
  std::string profile;
  std::string build;
  std::vector<LearningGeneration> generations;

  bool HasWeights() const;  ///< every generation records weights (modified goToTarget)
};

/// Reads a learning store read-only. Usage errors name the file and say what is expected: a
/// missing file, a file without a learning run (saying what it holds instead), a run without a
/// committed generation.
LearningRun LoadLearningRun(const std::string& path);

/// Labels every run by its task; runs that share a task are told apart by their weighting, then
/// by their store's file name.
void LabelRuns(std::vector<LearningRun>& runs);

/// The per-generation numbers in a table format (text, markdown, csv, latex, html) or json.
std::string RenderLearningNumbers(Format format, const std::vector<LearningRun>& runs);

enum class LearningFigure { kFitness, kWeights };  ///< Figure 4, Figure 5

/// The gnuplot script that draws `figure` into `svg_path` (data inline). Figure 5 takes the runs
/// with weights; a usage error if none has them.
std::string GnuplotScript(LearningFigure figure, const std::vector<LearningRun>& runs,
                          const std::string& svg_path);

/// Draws `figure` into `svg_path`: writes the script to a temporary file, runs gnuplot on it
/// (the executable named by $HOLOWALK_GNUPLOT, else `gnuplot` on PATH) and renames the finished
/// SVG into place, so a failure leaves no partial file. Errors name gnuplot, its exit status and
/// its messages.
void DrawLearningFigure(LearningFigure figure, const std::vector<LearningRun>& runs,
                        const std::string& svg_path);

/// Runs without weights, for the note that Figure 5 leaves them out.
std::vector<std::string> RunsWithoutWeights(const std::vector<LearningRun>& runs);

}  // namespace reports
