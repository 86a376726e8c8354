#include "core/ratings.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "core/error.h"

namespace core {
namespace {

constexpr int kMaxIterations = 100;

struct LogLik {
  double value = 0.0;
  Eigen::VectorXd gradient;
  Eigen::MatrixXd hessian;
};

// Log-likelihood of the Davidson model at x = (r_0 .. r_{n-1}, ln nu), with its gradient and
// Hessian (the outcome features are e_i, e_j and (e_i + e_j) / 2 + e_nu).
LogLik Evaluate(std::size_t n, std::span<const HeadToHead> results, double prior,
                const Eigen::VectorXd& x) {
  LogLik out;
  out.gradient = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n + 1));
  out.hessian = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n + 1), static_cast<Eigen::Index>(n + 1));
  const auto t_index = static_cast<Eigen::Index>(n);
  for (const auto& h : results) {
    const auto i = static_cast<Eigen::Index>(h.i), j = static_cast<Eigen::Index>(h.j);
    const double third = prior / 3.0;
    const double wins_i = h.wins_i + third, ties = h.ties + third, wins_j = h.wins_j + third;
    const double total = wins_i + ties + wins_j;
    if (h.wins_i + h.ties + h.wins_j <= 0.0) continue;  // never met: no prior either
    const double li = x[i], lj = x[j], lt = x[t_index] + 0.5 * (x[i] + x[j]);
    const double m = std::max({li, lj, lt});
    const double log_d = m + std::log(std::exp(li - m) + std::exp(lj - m) + std::exp(lt - m));
    out.value += wins_i * (li - log_d) + wins_j * (lj - log_d) + ties * (lt - log_d);
    const double pi = std::exp(li - log_d), pj = std::exp(lj - log_d), pt = std::exp(lt - log_d);
    // Expected feature and second moment of the outcome.
    Eigen::VectorXd fi = Eigen::VectorXd::Zero(n + 1), fj = fi, ft = fi;
    fi[i] = 1.0;
    fj[j] = 1.0;
    ft[i] = 0.5;
    ft[j] = 0.5;
    ft[t_index] = 1.0;
    const Eigen::VectorXd mean = pi * fi + pj * fj + pt * ft;
    out.gradient += wins_i * fi + wins_j * fj + ties * ft - total * mean;
    out.hessian -= total * (pi * fi * fi.transpose() + pj * fj * fj.transpose() +
                            pt * ft * ft.transpose() - mean * mean.transpose());
  }
  return out;
}

std::vector<double> Centred(std::vector<double> v) {
  if (v.empty()) return v;
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  for (auto& x : v) x -= mean;
  return v;
}

}  // namespace

double EloPerLogUnit() { return 400.0 / std::log(10.0); }

std::string ConnectivityProblem(std::size_t players,
                                const std::vector<std::pair<std::size_t, std::size_t>>& edges) {
  if (players == 0) return {};
  std::vector<std::size_t> parent(players);
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (const auto& [a, b] : edges) parent[find(a)] = find(b);
  for (std::size_t k = 1; k < players; ++k) {
    if (find(k) != find(0)) return fmt::format("player {} has no results connecting it to player 0", k);
  }
  return {};
}

DavidsonFit FitDavidson(std::size_t n, std::span<const HeadToHead> results, double prior) {
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  for (const auto& h : results) {
    HOLOWALK_CHECK(h.i < n && h.j < n && h.i != h.j, "head-to-head ({}, {}) of {} players", h.i, h.j, n);
    if (h.wins_i + h.ties + h.wins_j > 0.0) edges.emplace_back(h.i, h.j);
  }
  if (const std::string problem = ConnectivityProblem(n, edges); !problem.empty())
    throw RuntimeError("ratings: {}; the games do not compare every agent with every other", problem);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n + 1));
  DavidsonFit fit;
  // The likelihood is flat along r + c: a penalty on (sum r)^2 fixes the centre.
  const auto penalised = [&](const Eigen::VectorXd& at) {
    LogLik l = Evaluate(n, results, prior, at);
    const double sum = at.head(static_cast<Eigen::Index>(n)).sum();
    l.value -= 0.5 * sum * sum;
    for (std::size_t a = 0; a < n; ++a) {
      l.gradient[static_cast<Eigen::Index>(a)] -= sum;
      for (std::size_t b = 0; b < n; ++b)
        l.hessian(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) -= 1.0;
    }
    return l;
  };
  LogLik l = penalised(x);
  for (fit.iterations = 1; fit.iterations <= kMaxIterations; ++fit.iterations) {
    const Eigen::VectorXd step = (-l.hessian).ldlt().solve(l.gradient);
    double t = 1.0;
    LogLik next = penalised(x + step);
    while (next.value < l.value - 1e-12 && t > 1e-6) {
      t *= 0.5;
      next = penalised(x + t * step);
    }
    x += t * step;
    const double change = t * step.cwiseAbs().maxCoeff();
    l = std::move(next);
    if (change < 1e-10) break;
  }
  fit.r = Centred(std::vector<double>(x.data(), x.data() + n));
  fit.nu = std::exp(x[static_cast<Eigen::Index>(n)]);
  return fit;
}

std::vector<double> FitGoalRatings(std::size_t n, std::span<const GoalObservation> obs) {
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  Eigen::VectorXd b = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  for (const auto& o : obs) {
    HOLOWALK_CHECK(o.i < n && o.j < n && o.i != o.j, "goal observation ({}, {}) of {} players", o.i, o.j, n);
    if (!(o.weight > 0.0)) continue;
    edges.emplace_back(o.i, o.j);
    const auto i = static_cast<Eigen::Index>(o.i), j = static_cast<Eigen::Index>(o.j);
    a(i, i) += o.weight;
    a(j, j) += o.weight;
    a(i, j) -= o.weight;
    a(j, i) -= o.weight;
    b[i] += o.weight * o.mean_difference;
    b[j] -= o.weight * o.mean_difference;
  }
  if (const std::string problem = ConnectivityProblem(n, edges); !problem.empty())
    throw RuntimeError("ratings: {}; the games do not compare every agent with every other", problem);
  // The Laplacian is singular along the constant vector; adding 1 1^T gives the solution with
  // sum g = 0 (b sums to 0).
  a.array() += 1.0;
  const Eigen::VectorXd g = a.ldlt().solve(b);
  return Centred(std::vector<double>(g.data(), g.data() + n));
}

double Percentile(std::vector<double> values, double p) {
  if (values.empty()) return NAN;
  std::sort(values.begin(), values.end());
  const double pos = std::clamp(p, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

}  // namespace core
