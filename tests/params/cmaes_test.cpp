#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <vector>

#include "core/error.h"
#include "params/cmaes.h"

namespace {

using Vector = std::vector<double>;
using Objective = std::function<double(const Vector&)>;

double Sphere(const Vector& x) {
  double f = 0;
  for (double v : x) f += v * v;
  return f;
}

// Axis-parallel ellipsoid with condition number 1e6: sum_i 10^(6 (i - 1) / (n - 1)) x_i^2.
double Ellipsoid(const Vector& x) {
  const double n = static_cast<double>(x.size());
  double f = 0;
  for (size_t i = 0; i < x.size(); ++i)
    f += std::pow(10.0, 6.0 * static_cast<double>(i) / (n - 1.0)) * x[i] * x[i];
  return f;
}

double Rosenbrock(const Vector& x) {
  double f = 0;
  for (size_t i = 0; i + 1 < x.size(); ++i) {
    const double a = x[i] * x[i] - x[i + 1], b = x[i] - 1.0;
    f += 100.0 * a * a + b * b;
  }
  return f;
}

struct RunResult {
  bool reached = false;      ///< best f <= target within the budget
  int64_t evaluations = 0;   ///< evaluations used until then (or the budget)
  double best_f = 0;
  Vector best_x;
};

// Minimises f (CMA-ES maximises, so it is told -f) until f <= target or the budget is spent.
RunResult Minimise(const Objective& f, const params::CmaesConfig& config, int64_t budget,
                   double target) {
  params::Cmaes cma(config);
  RunResult result;
  result.best_f = std::numeric_limits<double>::infinity();
  while (cma.evaluations() < budget) {
    const auto candidates = cma.Ask();
    std::vector<double> fitnesses;
    for (const auto& x : candidates) {
      const double value = f(x);
      if (value < result.best_f) {
        result.best_f = value;
        result.best_x = x;
      }
      fitnesses.push_back(-value);
    }
    cma.Tell(fitnesses);
    if (result.best_f <= target) {
      result.reached = true;
      break;
    }
  }
  result.evaluations = cma.evaluations();
  return result;
}

params::CmaesConfig StartAt(double value, int n, double sigma, uint64_t seed) {
  params::CmaesConfig config;
  config.initial_mean.assign(static_cast<size_t>(n), value);
  config.initial_sigma = sigma;
  config.seed = seed;
  return config;
}

bool BitIdentical(const std::vector<Vector>& a, const std::vector<Vector>& b) {
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); ++k) {
    if (a[k].size() != b[k].size()) return false;
    if (std::memcmp(a[k].data(), b[k].data(), a[k].size() * sizeof(double)) != 0) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("default strategy parameters follow Hansen's tutorial for n = 10", "[params][cmaes]") {
  const auto s = params::DefaultCmaesStrategy(10, 0);
  // lambda = 4 + floor(3 ln 10) = 4 + floor(6.908) = 10; mu = 5.
  CHECK(s.lambda == 10);
  CHECK(s.mu == 5);
  // w'_i = ln 5.5 - ln i = 1.704748, 1.011601, 0.606136, 0.318454, 0.095310; sum 3.736249;
  // sum of squares 4.407400; mu_eff = 3.736249^2 / 4.407400 = 3.167299.
  CHECK(s.mu_eff == Approx(3.167299).epsilon(1e-5));
  CHECK(s.weights.front() == Approx(1.704748 / 3.736249).epsilon(1e-5));
  double sum = 0;
  for (size_t i = 0; i < s.weights.size(); ++i) {
    sum += s.weights[i];
    if (i > 0) CHECK(s.weights[i] < s.weights[i - 1]);
  }
  CHECK(sum == Approx(1.0).epsilon(1e-14));
  // c_sigma = (3.167299 + 2) / (10 + 3.167299 + 5) = 0.284429.
  CHECK(s.c_sigma == Approx(0.284429).epsilon(1e-5));
  // d_sigma = 1 + 2 max(0, sqrt(2.167299 / 11) - 1) + c_sigma = 1 + 0 + 0.284429.
  CHECK(s.d_sigma == Approx(1.284429).epsilon(1e-5));
  // c_c = (4 + 0.316730) / (10 + 4 + 0.633460) = 4.316730 / 14.633460 = 0.294990.
  CHECK(s.c_c == Approx(0.294990).epsilon(1e-5));
  // c_1 = 2 / (11.3^2 + 3.167299) = 2 / 130.857299 = 0.0152838.
  CHECK(s.c_1 == Approx(0.0152838).epsilon(1e-5));
  // c_mu = 2 (3.167299 - 2 + 0.315726) / (144 + 3.167299) = 2.966050 / 147.167299 = 0.0201543.
  CHECK(s.c_mu == Approx(0.0201543).epsilon(1e-5));
  // E||N(0, I)|| = sqrt(10) (1 - 1/40 + 1/2100) = 3.084727.
  CHECK(s.chi_n == Approx(3.084727).epsilon(1e-6));
}

TEST_CASE("reflection mirrors a coordinate into its interval", "[params][cmaes]") {
  using params::ReflectIntoBounds;
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(ReflectIntoBounds(0.25, 0, 1) == 0.25);          // inside: unchanged, exactly
  CHECK(ReflectIntoBounds(1.3, 0, 1) == Approx(0.7));    // 0.3 beyond 1 -> 1 - 0.3
  CHECK(ReflectIntoBounds(-0.2, 0, 1) == Approx(0.2));   // 0.2 below 0 -> 0 + 0.2
  CHECK(ReflectIntoBounds(2.3, 0, 1) == Approx(0.3));    // period 2: 2.3 -> 0.3
  CHECK(ReflectIntoBounds(-1.7, 0, 1) == Approx(0.3));   // -1.7 -> 1.7 -> 0.3
  CHECK(ReflectIntoBounds(-3.0, 0, inf) == 3.0);         // only a lower bound
  CHECK(ReflectIntoBounds(5.0, -inf, 2.0) == -1.0);      // only an upper bound
  CHECK(ReflectIntoBounds(7.0, -inf, inf) == 7.0);
  for (double x = -10; x <= 10; x += 0.137) {
    const double r = ReflectIntoBounds(x, -0.5, 1.5);
    CHECK(r >= -0.5);
    CHECK(r <= 1.5);
  }
}

TEST_CASE("CMA-ES converges on the 10-D sphere", "[params][cmaes]") {
  // Default CMA-ES (lambda = 10) needs about 1,600 evaluations from x = 1 to f = 1e-10 on the
  // 10-D sphere (this implementation, seeds 1-40: mean 1,640, max 1,810). A weaker step-size
  // control would overrun the 2,500 budget.
  for (uint64_t seed : {1u, 2u, 3u}) {
    const auto r = Minimise(Sphere, StartAt(1.0, 10, 0.5, seed), 2500, 1e-10);
    INFO("seed " << seed << " evaluations " << r.evaluations << " best " << r.best_f);
    CHECK(r.reached);
    for (double v : r.best_x) CHECK(std::abs(v) < 1e-4);
  }
}

TEST_CASE("CMA-ES converges on the 10-D ellipsoid of condition 1e6", "[params][cmaes]") {
  // The covariance must learn the 1e6 axis ratio (about 6,000 evaluations; seeds 1-40: mean
  // 6,075, max 6,650); without covariance learning it would take over 100 times longer.
  for (uint64_t seed : {1u, 2u, 3u}) {
    const auto r = Minimise(Ellipsoid, StartAt(1.0, 10, 0.5, seed), 8000, 1e-10);
    INFO("seed " << seed << " evaluations " << r.evaluations << " best " << r.best_f);
    CHECK(r.reached);
  }
}

TEST_CASE("CMA-ES converges on the 10-D Rosenbrock function", "[params][cmaes]") {
  // From the origin, default CMA-ES finds the global optimum x = 1 on most runs (seeds 1-40:
  // 38, mean 6,464 and max 7,850 evaluations; the other two stop at the local optimum near
  // x_0 = -1, a known property of Rosenbrock in 10-D).
  for (uint64_t seed : {1u, 2u, 3u}) {
    const auto r = Minimise(Rosenbrock, StartAt(0.0, 10, 0.5, seed), 10000, 1e-10);
    INFO("seed " << seed << " evaluations " << r.evaluations << " best " << r.best_f);
    CHECK(r.reached);
    for (double v : r.best_x) CHECK(v == Approx(1.0).margin(1e-4));
  }
}

TEST_CASE("bounded CMA-ES keeps candidates inside and finds an optimum on the boundary",
          "[params][cmaes]") {
  // f = sum (x_i - c_i)^2 with c = (2, -3, 0.3, ...): outside the box [-1, 1]^n for the first
  // two coordinates, so the constrained optimum is (1, -1, 0.3, ..., 0.3).
  const int n = 6;
  Vector centre(static_cast<size_t>(n), 0.3);
  centre[0] = 2.0;
  centre[1] = -3.0;
  const Objective shifted = [&](const Vector& x) {
    double f = 0;
    for (size_t i = 0; i < x.size(); ++i) f += (x[i] - centre[i]) * (x[i] - centre[i]);
    return f;
  };
  Vector optimum = centre;
  optimum[0] = 1.0;
  optimum[1] = -1.0;
  const double f_opt = shifted(optimum);

  auto config = StartAt(0.0, n, 0.6, 7);
  config.lower_bounds.assign(static_cast<size_t>(n), -1.0);
  config.upper_bounds.assign(static_cast<size_t>(n), 1.0);
  params::Cmaes cma(config);
  double best_f = std::numeric_limits<double>::infinity();
  Vector best_x;
  bool all_inside = true;
  while (cma.evaluations() < 6000) {
    const auto candidates = cma.Ask();
    std::vector<double> fitnesses;
    for (const auto& x : candidates) {
      for (double v : x) all_inside = all_inside && v >= -1.0 && v <= 1.0;
      const double value = shifted(x);
      if (value < best_f) {
        best_f = value;
        best_x = x;
      }
      fitnesses.push_back(-value);
    }
    cma.Tell(fitnesses);
  }
  CHECK(all_inside);
  INFO("best f - f_opt = " << best_f - f_opt);
  CHECK(best_f - f_opt < 1e-10);
  for (size_t i = 0; i < optimum.size(); ++i) CHECK(best_x[i] == Approx(optimum[i]).margin(1e-6));
  // The mirrored mean sits on the boundary too, and the best so far is tracked.
  const auto mean = cma.mean();
  CHECK(mean[0] == Approx(1.0).margin(1e-6));
  CHECK(mean[1] == Approx(-1.0).margin(1e-6));
  CHECK(-cma.best_fitness() == best_f);
  CHECK(cma.best_candidate() == best_x);  // the very candidate Ask returned, bit for bit
}

TEST_CASE("the same seed gives bit-identical candidates, another seed differs",
          "[params][cmaes][determinism]") {
  auto config = StartAt(0.0, 8, 0.5, 1234);
  config.lower_bounds.assign(8, -0.7);
  config.upper_bounds.assign(8, 0.9);
  params::Cmaes a(config), b(config);
  config.seed = 1235;
  params::Cmaes c(config);
  for (int g = 0; g < 25; ++g) {
    const auto ca = a.Ask(), cb = b.Ask(), cc = c.Ask();
    REQUIRE(BitIdentical(ca, cb));
    CHECK(BitIdentical(ca, a.Ask()));  // Ask is repeatable within a generation
    CHECK_FALSE(BitIdentical(ca, cc));
    std::vector<double> fa, fc;
    for (const auto& x : ca) fa.push_back(-Rosenbrock(x));
    for (const auto& x : cc) fc.push_back(-Rosenbrock(x));
    a.Tell(fa);
    b.Tell(fa);
    c.Tell(fc);
  }
  CHECK(a == b);
  CHECK(a.Serialize() == b.Serialize());
}

TEST_CASE("a checkpoint mid-run resumes to exactly the uninterrupted run",
          "[params][cmaes][determinism]") {
  auto config = StartAt(0.0, 10, 0.5, 99);
  config.initial_stds = {1, 2, 0.5, 1, 1, 1, 1, 1, 1, 3};
  config.lower_bounds.assign(10, -2.0);
  config.upper_bounds.assign(10, 2.0);
  config.population_size = 14;
  const auto step = [](params::Cmaes& cma) {
    const auto candidates = cma.Ask();
    std::vector<double> fitnesses;
    for (const auto& x : candidates) fitnesses.push_back(-Rosenbrock(x));
    cma.Tell(fitnesses);
    return candidates;
  };
  params::Cmaes uninterrupted(config);
  for (int g = 0; g < 13; ++g) step(uninterrupted);
  const std::string checkpoint = uninterrupted.Serialize();
  // The text round-trips exactly.
  params::Cmaes resumed = params::Cmaes::Deserialize(checkpoint);
  CHECK(resumed.Serialize() == checkpoint);
  CHECK(resumed == uninterrupted);
  CHECK(resumed.generation() == 13);
  CHECK(resumed.evaluations() == 13 * 14);
  for (int g = 0; g < 40; ++g) {
    const auto a = step(uninterrupted);
    const auto b = step(resumed);
    REQUIRE(BitIdentical(a, b));
  }
  CHECK(resumed == uninterrupted);
  CHECK(resumed.best_fitness() == uninterrupted.best_fitness());
  CHECK(resumed.best_candidate() == uninterrupted.best_candidate());
  CHECK(resumed.sigma() == uninterrupted.sigma());
}

TEST_CASE("damaged checkpoints and wrong tells are refused", "[params][cmaes]") {
  params::Cmaes cma(StartAt(0.0, 3, 0.5, 5));
  const std::string text = cma.Serialize();
  CHECK_THROWS_AS(params::Cmaes::Deserialize(text.substr(0, text.size() / 2)), core::Error);
  CHECK_THROWS_AS(params::Cmaes::Deserialize("holowalk-cmaes 2\n"), core::Error);
  std::string damaged = text;
  damaged.replace(damaged.find("sigma "), 6, "sigmx ");
  CHECK_THROWS_AS(params::Cmaes::Deserialize(damaged), core::Error);
  CHECK_THROWS_AS(cma.Tell({1.0, 2.0}), core::Error);

  params::CmaesConfig bad = StartAt(0.0, 3, 0.5, 5);
  bad.lower_bounds = {-1, -1, 0.5};
  bad.upper_bounds = {1, 1, 1};
  CHECK_THROWS_AS(params::Cmaes(bad), core::Error);  // mean 0 below the lower bound 0.5
  bad = StartAt(0.0, 3, -0.5, 5);
  CHECK_THROWS_AS(params::Cmaes(bad), core::Error);
}

TEST_CASE("higher fitness is better and NaN ranks last", "[params][cmaes]") {
  // Maximising -|x - 0.5|^2 with a NaN for any candidate beyond x_0 > 2: the mean moves to 0.5.
  auto config = StartAt(0.0, 2, 1.0, 11);
  params::Cmaes cma(config);
  for (int g = 0; g < 150; ++g) {
    const auto candidates = cma.Ask();
    std::vector<double> fitnesses;
    for (const auto& x : candidates) {
      const double f = -((x[0] - 0.5) * (x[0] - 0.5) + (x[1] - 0.5) * (x[1] - 0.5));
      fitnesses.push_back(x[0] > 2.0 ? std::numeric_limits<double>::quiet_NaN() : f);
    }
    cma.Tell(fitnesses);
  }
  CHECK(cma.mean()[0] == Approx(0.5).margin(1e-6));
  CHECK(cma.mean()[1] == Approx(0.5).margin(1e-6));
  CHECK(cma.best_fitness() <= 0.0);
  CHECK(cma.best_fitness() > -1e-10);
}

TEST_CASE("the first generation is distributed as N(m, sigma^2 diag(stds^2))", "[params][cmaes]") {
  params::CmaesConfig config;
  config.initial_mean = {1.0, -2.0, 0.5};
  config.initial_sigma = 0.1;
  config.initial_stds = {1.0, 2.0, 0.5};
  config.population_size = 4000;
  config.seed = 3;
  const auto candidates = params::Cmaes(config).Ask();
  REQUIRE(candidates.size() == 4000);
  for (size_t i = 0; i < 3; ++i) {
    double sum = 0, sum_sq = 0;
    for (const auto& x : candidates) sum += x[i];
    const double mean = sum / 4000.0;
    for (const auto& x : candidates) sum_sq += (x[i] - mean) * (x[i] - mean);
    const double expected_std = 0.1 * config.initial_stds[i];
    // Standard error of the mean: expected_std / sqrt(4000) = 0.016 expected_std; of the
    // standard deviation about 0.011 expected_std. Five standard errors either way.
    CHECK(mean == Approx(config.initial_mean[i]).margin(0.08 * expected_std));
    CHECK(std::sqrt(sum_sq / 3999.0) == Approx(expected_std).epsilon(0.06));
  }
}

TEST_CASE("the eigendecomposition is updated lazily in high dimension", "[params][cmaes]") {
  // n = 100, lambda = 17, mu_eff = 5.0962: c_1 = 2 / (101.3^2 + 5.0962) = 0.000195,
  // c_mu = 2 (5.0962 - 2 + 0.1962) / (102^2 + 5.0962) = 0.000633; the decomposition is renewed
  // when more than 1 / (0.000828 * 100 * 10) = 1.21 generations have passed: every second one.
  params::Cmaes cma(StartAt(1.0, 100, 0.3, 4));
  REQUIRE(cma.population_size() == 17);
  std::vector<int> eigen_generations;
  for (int g = 0; g < 6; ++g) {
    std::vector<double> fitnesses;
    for (const auto& x : cma.Ask()) fitnesses.push_back(-Sphere(x));
    cma.Tell(fitnesses);
    eigen_generations.push_back(cma.eigen_generation());
  }
  CHECK(eigen_generations == std::vector<int>{0, 2, 2, 4, 4, 6});
}

TEST_CASE("StopReason reports a converged search", "[params][cmaes]") {
  params::Cmaes cma(StartAt(1.0, 4, 0.5, 8));
  CHECK(cma.StopReason().empty());
  int generations = 0;
  while (cma.StopReason(1e-9).empty() && generations < 2000) {
    std::vector<double> fitnesses;
    for (const auto& x : cma.Ask()) fitnesses.push_back(-Sphere(x));
    cma.Tell(fitnesses);
    ++generations;
  }
  CHECK(generations < 2000);
  CHECK_THAT(cma.StopReason(1e-9), Catch::Contains("below"));
  CHECK(-cma.best_fitness() < 1e-14);
}
