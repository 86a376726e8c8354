#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "core/error.h"
#include "params/cmaes.h"
#include "params/reward_weights.h"

using params::CandidateRewards;
using params::DirectionalRewards;
using params::RewardWeighting;
using params::RewardWeights;

namespace {

void CheckWeights(const RewardWeights& w, double forward, double backward, double sideways) {
  CHECK(w.forward == Approx(forward).epsilon(1e-12));
  CHECK(w.backward == Approx(backward).epsilon(1e-12));
  CHECK(w.sideways == Approx(sideways).epsilon(1e-12));
  CHECK(w.forward + w.backward + w.sideways == Approx(1.0).epsilon(1e-14));
}

// A generation of four candidates scored with weights (0.2, 0.3, 0.5); scale = 7 / 124.1
// = 0.0564061:
//   c0: rew (1.0, 0.5, 0.2), negative  0: 0.2 + 0.15 + 0.1           = 0.45
//   c1: rew (2.5, 1.0, 0.4), negative -5: 0.5 + 0.3 + 0.2 - 0.282031 = 0.717969
//       (the best positive part, 1.0, but a fall puts it third)
//   c2: rew (0.8, 0.9, 1.0), negative  0: 0.16 + 0.27 + 0.5         = 0.93
//   c3: rew (1.5, 1.2, 0.3), negative -1: 0.3 + 0.36 + 0.15 - 0.056406 = 0.753594
// Ranking by fitness: c2, c3, c1, c0.
std::vector<CandidateRewards> Generation() {
  return {{{1.0, 0.5, 0.2}, 0.0}, {{2.5, 1.0, 0.4}, -5.0}, {{0.8, 0.9, 1.0}, 0.0},
          {{1.5, 1.2, 0.3}, -1.0}};
}
const RewardWeights kGenerationWeights{0.2, 0.3, 0.5};

}  // namespace

TEST_CASE("Equation 3 starts at a third each", "[params][reward_weights]") {
  CheckWeights(params::InitialRewardWeights(), 1.0 / 3, 1.0 / 3, 1.0 / 3);
  CHECK(params::InitialRewardWeights() == RewardWeights{});
}

TEST_CASE("the weighted fitness is Equation 4 plus the negative rewards times 7/124.1",
          "[params][reward_weights]") {
  // rew (3, 1.5, 0.6), weights 1/3: positive = 5.1 / 3 = 1.7. Negative: one fall (-5) and
  // 1.2 m moved on a stop target = -6.2; scaled: -6.2 * 7 / 124.1 = -43.4 / 124.1 = -0.349718.
  // Fitness = 1.7 - 0.349718 = 1.350282.
  const CandidateRewards r{{3.0, 1.5, 0.6}, -6.2};
  CHECK(params::PositiveFitness(r.directional, params::InitialRewardWeights()) ==
        Approx(1.7).epsilon(1e-14));
  CHECK(params::WeightedFitness(r, params::InitialRewardWeights()) ==
        Approx(1.3502820306).epsilon(1e-9));
  CHECK(params::kNegativeRewardScale == Approx(0.0564061241).epsilon(1e-9));
}

TEST_CASE("Equations 5-7 weight each direction by max reward over its reward",
          "[params][reward_weights]") {
  SECTION("rewards above the floor") {
    // rew (2, 1, 0.5): max 2; Eq. 6: 2/2, 2/1, 2/0.5 = 1, 2, 4; Eq. 7: total 7 -> 1/7, 2/7, 4/7.
    CheckWeights(params::WeightsFromRewards({2.0, 1.0, 0.5}), 1.0 / 7, 2.0 / 7, 4.0 / 7);
  }
  SECTION("Equation 5 floors rewards at 0.1") {
    // rew (1.5, -0.3, 0.05) -> (1.5, 0.1, 0.1); max 1.5; Eq. 6: 1, 15, 15; total 31.
    CheckWeights(params::WeightsFromRewards({1.5, -0.3, 0.05}), 1.0 / 31, 15.0 / 31, 15.0 / 31);
  }
  SECTION("all at or below the floor gives equal weights") {
    CheckWeights(params::WeightsFromRewards({-2.0, 0.0, 0.1}), 1.0 / 3, 1.0 / 3, 1.0 / 3);
  }
  SECTION("equal rewards give equal weights") {
    CheckWeights(params::WeightsFromRewards({0.7, 0.7, 0.7}), 1.0 / 3, 1.0 / 3, 1.0 / 3);
  }
}

TEST_CASE("the paper's log-rank weights of the top half", "[params][reward_weights]") {
  // popsize 4: r = 1, 2; ln 2.5 - ln 1 = 0.916291, ln 2.5 - ln 2 = 0.223144; sum 1.139434;
  // normalised 0.804163, 0.195837.
  const auto w4 = params::LogRankWeights(4);
  REQUIRE(w4.size() == 2);
  CHECK(w4[0] == Approx(0.8041628599).epsilon(1e-9));
  CHECK(w4[1] == Approx(0.1958371401).epsilon(1e-9));
  // popsize 5 (odd): floor(5/2) = 2 members, ln(2.5 + 0.5) - ln r = 1.098612, 0.405465;
  // normalised 0.730423, 0.269577.
  const auto w5 = params::LogRankWeights(5);
  REQUIRE(w5.size() == 2);
  CHECK(w5[0] == Approx(0.7304227103).epsilon(1e-9));
  // They are CMA-ES's own recombination weights (the paper: "what CMA-ES does"), e.g. at the
  // paper's population of 150.
  const auto w150 = params::LogRankWeights(150);
  const auto cma = params::DefaultCmaesStrategy(14, 150);
  REQUIRE(w150.size() == 75);
  REQUIRE(cma.weights.size() == 75);
  for (size_t r = 0; r < w150.size(); ++r) CHECK(w150[r] == Approx(cma.weights[r]).epsilon(1e-14));
  CHECK_THROWS_AS(params::LogRankWeights(1), core::Error);
}

TEST_CASE("a generation's fitnesses and next weights, all three rules",
          "[params][reward_weights]") {
  const auto generation = Generation();
  const auto fitnesses = params::WeightedFitnesses(generation, kGenerationWeights);
  REQUIRE(fitnesses.size() == 4);
  CHECK(fitnesses[0] == Approx(0.45).epsilon(1e-12));
  CHECK(fitnesses[1] == Approx(0.7179693795).epsilon(1e-9));
  CHECK(fitnesses[2] == Approx(0.93).epsilon(1e-12));
  CHECK(fitnesses[3] == Approx(0.7535938759).epsilon(1e-9));
  CHECK(params::RankByFitness(fitnesses) == std::vector<int>{2, 3, 1, 0});

  // Dynamic: the best member is c2, rew (0.8, 0.9, 1.0); max 1.0; Eq. 6: 1.25, 1.1111, 1
  // = 45/36, 40/36, 36/36; total 121/36; Eq. 7: 45/121, 40/121, 36/121
  // = 0.371901, 0.330579, 0.297521.
  const auto dynamic = params::ScoreGeneration(RewardWeighting::kDynamic, kGenerationWeights,
                                               generation);
  CHECK(dynamic.fitnesses == fitnesses);
  CHECK(dynamic.update.best_member_rewards == DirectionalRewards{0.8, 0.9, 1.0});
  CheckWeights(dynamic.update.next, 45.0 / 121, 40.0 / 121, 36.0 / 121);
  CHECK(dynamic.update.recorded == dynamic.update.next);

  // Dynamic average: top half = c2, c3 with weights 0.804163, 0.195837:
  //   fw = 0.804163 * 0.8 + 0.195837 * 1.5 = 0.643330 + 0.293756 = 0.937086
  //   bw = 0.804163 * 0.9 + 0.195837 * 1.2 = 0.723747 + 0.235005 = 0.958751
  //   sw = 0.804163 * 1.0 + 0.195837 * 0.3 = 0.804163 + 0.058751 = 0.862914
  // max = bw; Eq. 6: 0.958751 / (0.937086, 0.958751, 0.862914) = 1.023119, 1, 1.111063;
  // total 3.134182; Eq. 7: 0.326439, 0.319063, 0.354498.
  const auto average = params::ScoreGeneration(RewardWeighting::kDynamicAverage,
                                               kGenerationWeights, generation);
  CHECK(average.update.average_rewards.forward_m == Approx(0.9370859980).epsilon(1e-9));
  CHECK(average.update.average_rewards.backward_m == Approx(0.9587511420).epsilon(1e-9));
  CHECK(average.update.average_rewards.sideways_m == Approx(0.8629140020).epsilon(1e-9));
  CHECK(average.update.next.forward == Approx(0.3264391556).epsilon(1e-9));
  CHECK(average.update.next.backward == Approx(0.3190625268).epsilon(1e-9));
  CHECK(average.update.next.sideways == Approx(0.3544983176).epsilon(1e-9));
  CHECK(average.update.recorded == average.update.next);

  // Static: the next weights stay 1/3; Figure 5 records the best-member rule's 45/121, ...
  const auto fixed =
      params::ScoreGeneration(RewardWeighting::kStatic, kGenerationWeights, generation);
  CheckWeights(fixed.update.next, 1.0 / 3, 1.0 / 3, 1.0 / 3);
  CHECK(fixed.update.recorded == dynamic.update.next);
  // Every rule reports both candidates so a report can show either.
  CHECK(fixed.update.average_rule == average.update.next);
}

TEST_CASE("ranking puts NaN last and breaks ties by index", "[params][reward_weights]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(params::RankByFitness({1.0, nan, 3.0, 1.0}) == std::vector<int>{2, 0, 3, 1});
  // A NaN best member cannot be chosen; its rewards are ignored.
  const auto best = params::BestMemberRewards({nan, 0.5}, {{9, 9, 9}, {1, 2, 3}});
  CHECK(best == DirectionalRewards{1, 2, 3});
}

TEST_CASE("reward weighting names and size checks", "[params][reward_weights]") {
  CHECK(fmt::format("{}", RewardWeights{0.5, 0.25, 0.25}) == "fw 0.5, bw 0.25, sw 0.25");
  CHECK(fmt::format("{}", DirectionalRewards{1.5, 0.8, 0.5}) == "fw 1.5 m, bw 0.8 m, sw 0.5 m");
  for (const auto w :
       {RewardWeighting::kStatic, RewardWeighting::kDynamic, RewardWeighting::kDynamicAverage})
    CHECK(params::ParseRewardWeighting(params::RewardWeightingName(w)) == w);
  CHECK_THROWS_AS(params::ParseRewardWeighting("dynamic-avg"), core::Error);
  CHECK_THROWS_AS(params::NextRewardWeights(RewardWeighting::kDynamic, {1.0, 2.0}, {{1, 1, 1}}),
                  core::Error);
  CHECK_THROWS_AS(params::NextRewardWeights(RewardWeighting::kDynamic, {}, {}), core::Error);
}
