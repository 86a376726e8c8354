#pragma once
// Reward weighting of the modified goToTarget task (paper Section 6, Equations 3-7 and the
// DynamicAvgRewards variant; DESIGN 6.3). Pure functions: given one generation's
// per-candidate directional rewards and fitnesses, the weights of the next generation.
//
// How the paper's symbols are read (i is overloaded in the paper; both uses are kept apart):
// - i in Equations 3-7 is the CMA-ES iteration (generation), counted from 1. wgt_{i,d} is the
//   weight of direction d in {fw, bw, sw} used to compute generation i's fitnesses.
// - rew_{i,d} is a candidate's directional reward in generation i: the positive term of
//   Equation 1, d_target * t_total / t_taken (metres; t_total = 7 s), of the long walk forward
//   (fw), backward (bw) or sideways to the left (sw). It is negative if the robot ended farther
//   from the target. The walk's fall penalty is not in rew; it is a negative reward.
// - Equation 3: wgt_{1,d} = 1/3 for each d.
// - Equation 4: fit_{i,positive} = sum_d rew_{i,d} * wgt_{i,d}.
// - Negative rewards (paper after Equation 7, DESIGN 6.3): every -F_fall (5 per segment of the
//   whole course in which the robot fell, the three walks included) and every stop target's
//   -d_moved, summed and multiplied by 7 / 124.1. The candidate's fitness (what CMA-ES is told)
//   is fit_{i,positive} + (7 / 124.1) * negative.
// - The "member of the population with the highest fitness" is the top candidate of
//   generation i by that fitness (ties: lower candidate index; NaN ranks last).
// - Equation 5: rew_{i,d} <- max(rew_{i,d}, 0.1), applied to the rewards the rule uses (the
//   best member's for DynamicRewards, the log-rank average for DynamicAvgRewards) and only
//   for computing weights: the fitness keeps the raw rewards. A NaN reward floors to 0.1.
//   rew_{i,max} = max over d of the floored rew_{i,d}.
// - Equation 6: wgt'_{i+1,d} = rew_{i,max} / rew_{i,d} (>= 1; the slowest direction gets the
//   largest weight).
// - Equation 7: wgt_{i+1,d} = wgt'_{i+1,d} / sum_d wgt'_{i+1,d}, so the weights sum to 1.
// - Dynamic average: members ranked by descending fitness, rank r = 1 the best; for
//   r = 1..floor(popsize / 2): weight_r = log(popsize / 2 + 1/2) - log(r) with the real
//   quotient popsize / 2 (so log((popsize + 1) / 2) - log(r), CMA-ES's own recombination
//   weights), normalised to sum 1; rew_avg,d = sum_r weight_r * rew_{r,d} with the raw
//   (unfloored) rewards; then Equations 5-7 on rew_avg.
// - StaticRewards keeps wgt = 1/3 always, and records for Figure 5 the weights the
//   DynamicRewards (best-member) rule would have chosen.

#include <string_view>
#include <vector>

#include <fmt/format.h>

namespace params {

/// Negative rewards are scaled by the weighted positive walking time over the active time of
/// the full course: 7 s / 124.1 s (paper Section 6; DESIGN 6.3).
inline constexpr double kNegativeRewardScale = 7.0 / 124.1;
/// Equation 5's floor on directional rewards before computing weights (m).
inline constexpr double kMinDirectionalReward = 0.1;

/// How the three directional weights evolve across generations.
enum class RewardWeighting {
  kStatic,          ///< 1/3 each, always (StaticRewards, FaceForward)
  kDynamic,         ///< Equations 5-7 on the best member (DynamicRewards)
  kDynamicAverage,  ///< Equations 5-7 on the log-rank average of the top half (DynamicAvgRewards)
};

/// "static", "dynamic" or "dynamic-average".
std::string_view RewardWeightingName(RewardWeighting weighting);
/// Inverse of RewardWeightingName; throws core::UsageError with a suggestion otherwise.
RewardWeighting ParseRewardWeighting(std::string_view name);

/// One candidate's positive rewards of the three long walks (the positive term of Eq. 1, m).
struct DirectionalRewards {
  double forward_m = 0;   ///< rew_fw
  double backward_m = 0;  ///< rew_bw
  double sideways_m = 0;  ///< rew_sw (walk to the left)
  bool operator==(const DirectionalRewards&) const = default;
};

/// One candidate's evaluation on the modified goToTarget task.
struct CandidateRewards {
  DirectionalRewards directional;
  /// Sum of the unscaled negative rewards of the whole course (-F_fall per fallen segment,
  /// -d_moved per stop target); <= 0.
  double negative = 0;
  bool operator==(const CandidateRewards&) const = default;
};

/// Weights of the three directional rewards; they sum to 1.
struct RewardWeights {
  double forward = 1.0 / 3.0;
  double backward = 1.0 / 3.0;
  double sideways = 1.0 / 3.0;
  bool operator==(const RewardWeights&) const = default;
};

/// Equation 3: 1/3 each.
RewardWeights InitialRewardWeights();

/// Equation 4: sum_d rew_d * wgt_d.
double PositiveFitness(const DirectionalRewards& rewards, const RewardWeights& weights);

/// The fitness CMA-ES is told: Equation 4 + kNegativeRewardScale * negative.
double WeightedFitness(const CandidateRewards& rewards, const RewardWeights& weights);

/// WeightedFitness for each candidate of a generation, in order.
std::vector<double> WeightedFitnesses(const std::vector<CandidateRewards>& rewards,
                                      const RewardWeights& weights);

/// Equations 5-7: weights inversely proportional to the floored rewards, normalised.
RewardWeights WeightsFromRewards(const DirectionalRewards& rewards);

// RankByFitness (candidate indices by descending fitness, NaN last) is in params/cmaes.h.

/// The DynamicAvgRewards weights weight_r, r = 1..floor(population_size / 2), summing to 1.
std::vector<double> LogRankWeights(int population_size);

/// The directional rewards of the candidate with the highest fitness.
DirectionalRewards BestMemberRewards(const std::vector<double>& fitnesses,
                                     const std::vector<DirectionalRewards>& rewards);

/// The log-rank weighted average of the directional rewards of the top half by fitness.
DirectionalRewards LogRankAverageRewards(const std::vector<double>& fitnesses,
                                         const std::vector<DirectionalRewards>& rewards);

/// What a generation's results decide about the next generation's weights.
struct RewardWeightUpdate {
  /// The weights generation i + 1 uses.
  RewardWeights next;
  /// The weights to record for Figure 5: `next` for the dynamic kinds; for kStatic the weights
  /// the best-member (DynamicRewards) rule would have chosen.
  RewardWeights recorded;
  /// Equations 5-7 on the best member, and on the log-rank average of the top half.
  RewardWeights best_member_rule;
  RewardWeights average_rule;
  /// The rewards those rules used (before Equation 5's floor).
  DirectionalRewards best_member_rewards;
  DirectionalRewards average_rewards;
};

/// The next generation's weights from generation i's fitnesses (as told to CMA-ES) and
/// directional rewards, one per candidate in the same order. Throws core::RuntimeError on
/// mismatched sizes or an empty generation.
RewardWeightUpdate NextRewardWeights(RewardWeighting weighting,
                                     const std::vector<double>& fitnesses,
                                     const std::vector<DirectionalRewards>& rewards);

/// Convenience for a whole generation: fitnesses with `weights`, then NextRewardWeights.
struct GenerationRewards {
  std::vector<double> fitnesses;  ///< WeightedFitness of each candidate, told to CMA-ES
  RewardWeightUpdate update;
};
GenerationRewards ScoreGeneration(RewardWeighting weighting, const RewardWeights& weights,
                                  const std::vector<CandidateRewards>& rewards);

}  // namespace params

/// "fw 0.333333, bw 0.333333, sw 0.333333"
template <>
struct fmt::formatter<params::RewardWeights> {
  constexpr auto parse(fmt::format_parse_context& context) { return context.begin(); }
  template <typename Context>
  auto format(const params::RewardWeights& w, Context& context) const {
    return fmt::format_to(context.out(), "fw {:.6g}, bw {:.6g}, sw {:.6g}", w.forward, w.backward,
                          w.sideways);
  }
};

/// "fw 1.2 m, bw 0.8 m, sw 0.5 m"
template <>
struct fmt::formatter<params::DirectionalRewards> {
  constexpr auto parse(fmt::format_parse_context& context) { return context.begin(); }
  template <typename Context>
  auto format(const params::DirectionalRewards& r, Context& context) const {
    return fmt::format_to(context.out(), "fw {:.6g} m, bw {:.6g} m, sw {:.6g} m", r.forward_m,
                          r.backward_m, r.sideways_m);
  }
};
