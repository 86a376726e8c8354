#include "params/reward_weights.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/text.h"
#include "params/cmaes.h"

namespace params {

std::string_view RewardWeightingName(RewardWeighting weighting) {
  switch (weighting) {
    case RewardWeighting::kStatic: return "static";
    case RewardWeighting::kDynamic: return "dynamic";
    case RewardWeighting::kDynamicAverage: return "dynamic-average";
  }
  HOLOWALK_CHECK(false, "unknown RewardWeighting {}", static_cast<int>(weighting));
  return {};
}

RewardWeighting ParseRewardWeighting(std::string_view name) {
  for (const auto w :
       {RewardWeighting::kStatic, RewardWeighting::kDynamic, RewardWeighting::kDynamicAverage})
    if (RewardWeightingName(w) == name) return w;
  const std::vector<std::string> names = {"static", "dynamic", "dynamic-average"};
  throw core::UsageError("unknown reward weighting `{}`{}; accepted: {}", name,
                         core::DidYouMean(name, names), core::Join(names, ", "));
}

RewardWeights InitialRewardWeights() { return RewardWeights{1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0}; }

double PositiveFitness(const DirectionalRewards& rewards, const RewardWeights& weights) {
  return rewards.forward_m * weights.forward + rewards.backward_m * weights.backward +
         rewards.sideways_m * weights.sideways;
}

double WeightedFitness(const CandidateRewards& rewards, const RewardWeights& weights) {
  return PositiveFitness(rewards.directional, weights) + kNegativeRewardScale * rewards.negative;
}

std::vector<double> WeightedFitnesses(const std::vector<CandidateRewards>& rewards,
                                      const RewardWeights& weights) {
  std::vector<double> out;
  out.reserve(rewards.size());
  for (const auto& r : rewards) out.push_back(WeightedFitness(r, weights));
  return out;
}

RewardWeights WeightsFromRewards(const DirectionalRewards& rewards) {
  // Equation 5: floor each reward at 0.1 (NaN, e.g. from a failed evaluation, floors too).
  const auto floored = [](double r) { return std::isnan(r) ? kMinDirectionalReward
                                                           : std::max(r, kMinDirectionalReward); };
  const double fw = floored(rewards.forward_m);
  const double bw = floored(rewards.backward_m);
  const double sw = floored(rewards.sideways_m);
  const double max = std::max({fw, bw, sw});
  // Equation 6: the factor bringing each reward up to the largest.
  const double w_fw = max / fw, w_bw = max / bw, w_sw = max / sw;
  // Equation 7: normalise to sum 1.
  const double total = w_fw + w_bw + w_sw;
  return RewardWeights{w_fw / total, w_bw / total, w_sw / total};
}

std::vector<double> LogRankWeights(int population_size) {
  if (population_size < 2)
    throw core::RuntimeError("dynamic-average weights need a population of at least 2, not {}",
                             population_size);
  const int members = population_size / 2;
  const double half = population_size / 2.0;
  std::vector<double> weights;
  double sum = 0;
  for (int r = 1; r <= members; ++r) {
    weights.push_back(std::log(half + 0.5) - std::log(static_cast<double>(r)));
    sum += weights.back();
  }
  for (double& w : weights) w /= sum;
  return weights;
}

namespace {
void CheckGeneration(const std::vector<double>& fitnesses,
                     const std::vector<DirectionalRewards>& rewards) {
  if (fitnesses.empty() || fitnesses.size() != rewards.size())
    throw core::RuntimeError("reward weights: {} fitnesses for {} candidates' rewards",
                             fitnesses.size(), rewards.size());
}
}  // namespace

DirectionalRewards BestMemberRewards(const std::vector<double>& fitnesses,
                                     const std::vector<DirectionalRewards>& rewards) {
  CheckGeneration(fitnesses, rewards);
  return rewards[static_cast<size_t>(RankByFitness(fitnesses).front())];
}

DirectionalRewards LogRankAverageRewards(const std::vector<double>& fitnesses,
                                         const std::vector<DirectionalRewards>& rewards) {
  CheckGeneration(fitnesses, rewards);
  const std::vector<int> order = RankByFitness(fitnesses);
  const std::vector<double> weights = LogRankWeights(static_cast<int>(fitnesses.size()));
  DirectionalRewards average;
  for (size_t r = 0; r < weights.size(); ++r) {
    const auto& member = rewards[static_cast<size_t>(order[r])];
    average.forward_m += weights[r] * member.forward_m;
    average.backward_m += weights[r] * member.backward_m;
    average.sideways_m += weights[r] * member.sideways_m;
  }
  return average;
}

RewardWeightUpdate NextRewardWeights(RewardWeighting weighting,
                                     const std::vector<double>& fitnesses,
                                     const std::vector<DirectionalRewards>& rewards) {
  CheckGeneration(fitnesses, rewards);
  RewardWeightUpdate u;
  u.best_member_rewards = BestMemberRewards(fitnesses, rewards);
  u.best_member_rule = WeightsFromRewards(u.best_member_rewards);
  // A population of one has no top half to average: the average rule is then the best member's.
  u.average_rewards =
      fitnesses.size() >= 2 ? LogRankAverageRewards(fitnesses, rewards) : u.best_member_rewards;
  u.average_rule = WeightsFromRewards(u.average_rewards);
  switch (weighting) {
    case RewardWeighting::kStatic:
      u.next = InitialRewardWeights();
      u.recorded = u.best_member_rule;
      break;
    case RewardWeighting::kDynamic:
      u.next = u.recorded = u.best_member_rule;
      break;
    case RewardWeighting::kDynamicAverage:
      u.next = u.recorded = u.average_rule;
      break;
  }
  return u;
}

GenerationRewards ScoreGeneration(RewardWeighting weighting, const RewardWeights& weights,
                                  const std::vector<CandidateRewards>& rewards) {
  GenerationRewards g;
  g.fitnesses = WeightedFitnesses(rewards, weights);
  std::vector<DirectionalRewards> directional;
  directional.reserve(rewards.size());
  for (const auto& r : rewards) directional.push_back(r.directional);
  g.update = NextRewardWeights(weighting, g.fitnesses, directional);
  return g;
}

}  // namespace params
