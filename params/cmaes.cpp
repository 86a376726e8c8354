#include "params/cmaes.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

#include <fmt/format.h>

#include "core/error.h"
#include "core/random.h"

namespace params {

namespace {

constexpr std::string_view kFormatTag = "holowalk-cmaes";
constexpr int kFormatVersion = 1;
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- hex-float text, locale independent and bit-exact ----

std::string HexDouble(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::hex);
  HOLOWALK_CHECK(result.ec == std::errc(), "to_chars failed");
  return std::string(buffer, result.ptr);
}

double ParseHexDouble(std::string_view token, std::string_view key) {
  double value = 0;
  const auto result =
      std::from_chars(token.data(), token.data() + token.size(), value, std::chars_format::hex);
  if (result.ec != std::errc() || result.ptr != token.data() + token.size())
    throw core::UsageError(
        "CMA-ES state: `{}` has `{}`, not a hex float (as written by Cmaes::Serialize)", key,
        token);
  return value;
}

int64_t ParseInteger(std::string_view token, std::string_view key) {
  int64_t value = 0;
  const auto result = std::from_chars(token.data(), token.data() + token.size(), value);
  if (result.ec != std::errc() || result.ptr != token.data() + token.size())
    throw core::UsageError("CMA-ES state: `{}` has `{}`, not an integer", key, token);
  return value;
}

uint64_t ParseUnsigned(std::string_view token, std::string_view key) {
  uint64_t value = 0;
  const auto result = std::from_chars(token.data(), token.data() + token.size(), value);
  if (result.ec != std::errc() || result.ptr != token.data() + token.size())
    throw core::UsageError("CMA-ES state: `{}` has `{}`, not an unsigned integer", key, token);
  return value;
}

// One `key token token ...` line per item, read back strictly in the written order.
class StateWriter {
 public:
  void Line(std::string_view key, const std::string& value) {
    out_ << key << ' ' << value << '\n';
  }
  void Doubles(std::string_view key, const double* values, size_t count) {
    out_ << key;
    for (size_t i = 0; i < count; ++i) out_ << ' ' << HexDouble(values[i]);
    out_ << '\n';
  }
  void Doubles(std::string_view key, const std::vector<double>& values) {
    Doubles(key, values.data(), values.size());
  }
  std::string Text() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

class StateReader {
 public:
  explicit StateReader(std::string_view text) : text_(text) {}

  /// The tokens of the next line, which must start with `key`.
  std::vector<std::string_view> Expect(std::string_view key) {
    ++line_number_;
    if (position_ >= text_.size())
      throw core::UsageError("CMA-ES state: ends before `{}` (line {}); the text is truncated",
                             key, line_number_);
    size_t end = text_.find('\n', position_);
    if (end == std::string_view::npos) end = text_.size();
    const std::string_view line = text_.substr(position_, end - position_);
    position_ = end + 1;
    std::vector<std::string_view> tokens;
    size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && line[i] == ' ') ++i;
      const size_t start = i;
      while (i < line.size() && line[i] != ' ') ++i;
      if (i > start) tokens.push_back(line.substr(start, i - start));
    }
    if (tokens.empty() || tokens.front() != key)
      throw core::UsageError("CMA-ES state line {}: expected `{}`, found `{}`", line_number_, key,
                             line);
    tokens.erase(tokens.begin());
    return tokens;
  }
  std::string_view One(std::string_view key) {
    const auto tokens = Expect(key);
    if (tokens.size() != 1)
      throw core::UsageError("CMA-ES state line {}: `{}` needs one value, has {}", line_number_,
                             key, tokens.size());
    return tokens.front();
  }
  std::vector<double> Doubles(std::string_view key, size_t count) {
    const auto tokens = Expect(key);
    if (tokens.size() != count)
      throw core::UsageError("CMA-ES state line {}: `{}` needs {} values, has {}", line_number_,
                             key, count, tokens.size());
    std::vector<double> values;
    values.reserve(count);
    for (const auto token : tokens) values.push_back(ParseHexDouble(token, key));
    return values;
  }
  /// Either no values or exactly `count`.
  std::vector<double> OptionalDoubles(std::string_view key, size_t count) {
    const auto tokens = Expect(key);
    if (!tokens.empty() && tokens.size() != count)
      throw core::UsageError("CMA-ES state line {}: `{}` needs 0 or {} values, has {}",
                             line_number_, key, count, tokens.size());
    std::vector<double> values;
    for (const auto token : tokens) values.push_back(ParseHexDouble(token, key));
    return values;
  }

 private:
  std::string_view text_;
  size_t position_ = 0;
  int line_number_ = 0;
};

Eigen::VectorXd ToEigen(const std::vector<double>& values) {
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

}  // namespace

CmaesStrategy DefaultCmaesStrategy(int dimension, int lambda) {
  HOLOWALK_CHECK(dimension >= 1, "dimension {}", dimension);
  CmaesStrategy s;
  const double n = dimension;
  s.dimension = dimension;
  // Population size and parents (tutorial Table 1).
  s.lambda = lambda > 0 ? lambda : 4 + static_cast<int>(std::floor(3.0 * std::log(n)));
  HOLOWALK_CHECK(s.lambda >= 2, "lambda {}", s.lambda);
  s.mu = s.lambda / 2;
  // w'_i = ln((lambda + 1) / 2) - ln i for i = 1..mu, normalised to sum 1 (positive weights
  // only: the classic rank-mu update without the active part).
  double sum = 0;
  for (int i = 1; i <= s.mu; ++i) {
    s.weights.push_back(std::log((s.lambda + 1) / 2.0) - std::log(static_cast<double>(i)));
    sum += s.weights.back();
  }
  double sum_sq = 0;
  for (double& w : s.weights) {
    w /= sum;
    sum_sq += w * w;
  }
  s.mu_eff = 1.0 / sum_sq;
  // Step-size control (tutorial Table 1).
  s.c_sigma = (s.mu_eff + 2.0) / (n + s.mu_eff + 5.0);
  s.d_sigma = 1.0 + 2.0 * std::max(0.0, std::sqrt((s.mu_eff - 1.0) / (n + 1.0)) - 1.0) + s.c_sigma;
  // Covariance adaptation (tutorial Table 1), alpha_cov = 2.
  constexpr double kAlphaCov = 2.0;
  s.c_c = (4.0 + s.mu_eff / n) / (n + 4.0 + 2.0 * s.mu_eff / n);
  s.c_1 = kAlphaCov / ((n + 1.3) * (n + 1.3) + s.mu_eff);
  s.c_mu = std::min(1.0 - s.c_1, kAlphaCov * (s.mu_eff - 2.0 + 1.0 / s.mu_eff) /
                                     ((n + 2.0) * (n + 2.0) + kAlphaCov * s.mu_eff / 2.0));
  s.chi_n = std::sqrt(n) * (1.0 - 1.0 / (4.0 * n) + 1.0 / (21.0 * n * n));
  return s;
}

double ReflectIntoBounds(double x, double lo, double hi) {
  if (x >= lo && x <= hi) return x;
  if (!std::isfinite(x)) return x;
  if (!std::isfinite(lo) && !std::isfinite(hi)) return x;
  if (!std::isfinite(hi)) return x < lo ? lo + (lo - x) : x;
  if (!std::isfinite(lo)) return x > hi ? hi - (x - hi) : x;
  // Triangle wave of period 2 (hi - lo): fold the distance from lo into [0, width].
  const double width = hi - lo;
  double t = std::fmod(x - lo, 2.0 * width);
  if (t < 0) t += 2.0 * width;
  if (t > width) t = 2.0 * width - t;
  return std::clamp(lo + t, lo, hi);
}

std::vector<int> RankByFitness(const std::vector<double>& fitnesses) {
  std::vector<int> order(fitnesses.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const double fa = fitnesses[static_cast<size_t>(a)], fb = fitnesses[static_cast<size_t>(b)];
    if (std::isnan(fb)) return !std::isnan(fa);
    if (std::isnan(fa)) return false;
    return fa > fb;
  });
  return order;
}

Cmaes::Cmaes(const CmaesConfig& config) : config_(config) {
  Validate();
  const int n = static_cast<int>(config_.initial_mean.size());
  strategy_ = DefaultCmaesStrategy(n, config_.population_size);
  mean_ = ToEigen(config_.initial_mean);
  sigma_ = config_.initial_sigma;
  d_ = config_.initial_stds.empty() ? Eigen::VectorXd::Ones(n) : ToEigen(config_.initial_stds);
  b_ = Eigen::MatrixXd::Identity(n, n);
  c_ = d_.cwiseAbs2().asDiagonal();
  p_sigma_ = Eigen::VectorXd::Zero(n);
  p_c_ = Eigen::VectorXd::Zero(n);
  best_fitness_ = -kInf;
}

void Cmaes::Validate() const {
  const auto& c = config_;
  const size_t n = c.initial_mean.size();
  if (n == 0) throw core::UsageError("CMA-ES: initial_mean is empty; give one value per parameter");
  if (!(std::isfinite(c.initial_sigma) && c.initial_sigma > 0))
    throw core::UsageError("CMA-ES: initial_sigma {} must be a positive finite number",
                           c.initial_sigma);
  if (c.population_size != 0 && c.population_size < 2)
    throw core::UsageError("CMA-ES: population_size {} must be at least 2 (or 0 for the default)",
                           c.population_size);
  if (!c.initial_stds.empty()) {
    if (c.initial_stds.size() != n)
      throw core::UsageError("CMA-ES: {} initial_stds for {} parameters", c.initial_stds.size(), n);
    for (size_t i = 0; i < n; ++i)
      if (!(std::isfinite(c.initial_stds[i]) && c.initial_stds[i] > 0))
        throw core::UsageError("CMA-ES: initial_stds[{}] = {} must be positive and finite", i,
                               c.initial_stds[i]);
  }
  const bool bounded = !c.lower_bounds.empty() || !c.upper_bounds.empty();
  if (bounded && (c.lower_bounds.size() != n || c.upper_bounds.size() != n))
    throw core::UsageError(
        "CMA-ES: {} lower and {} upper bounds for {} parameters; give both with one value per "
        "parameter, or neither",
        c.lower_bounds.size(), c.upper_bounds.size(), n);
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(c.initial_mean[i]))
      throw core::UsageError("CMA-ES: initial_mean[{}] = {} is not finite", i, c.initial_mean[i]);
    if (!bounded) continue;
    const double lo = c.lower_bounds[i], hi = c.upper_bounds[i];
    if (std::isnan(lo) || std::isnan(hi) || !(lo < hi))
      throw core::UsageError("CMA-ES: bounds [{}, {}] of parameter {} must have lower < upper", lo,
                             hi, i);
    if (c.initial_mean[i] < lo || c.initial_mean[i] > hi)
      throw core::UsageError("CMA-ES: initial_mean[{}] = {} lies outside its bounds [{}, {}]", i,
                             c.initial_mean[i], lo, hi);
  }
}

Eigen::MatrixXd Cmaes::DrawStandardNormals() const {
  const int n = strategy_.dimension, lambda = strategy_.lambda;
  core::Rng rng(core::DeriveSeed(core::DeriveSeed(config_.seed, "cmaes"),
                                 static_cast<uint64_t>(generation_)));
  Eigen::MatrixXd z(n, lambda);
  for (int k = 0; k < lambda; ++k)
    for (int i = 0; i < n; ++i) z(i, k) = rng.Normal(0.0, 1.0);
  return z;
}

Eigen::MatrixXd Cmaes::SampleGenotypes() const {
  // y_k = B D z_k ~ N(0, C); x_k = m + sigma y_k.
  const Eigen::MatrixXd y = b_ * d_.asDiagonal() * DrawStandardNormals();
  return (sigma_ * y).colwise() + mean_;
}

std::vector<double> Cmaes::Phenotype(const Eigen::VectorXd& x) const {
  std::vector<double> out(static_cast<size_t>(x.size()));
  const bool bounded = !config_.lower_bounds.empty();
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const auto ui = static_cast<size_t>(i);
    out[ui] = bounded ? ReflectIntoBounds(x(i), config_.lower_bounds[ui], config_.upper_bounds[ui])
                      : x(i);
  }
  return out;
}

std::vector<std::vector<double>> Cmaes::Ask() const {
  const Eigen::MatrixXd x = SampleGenotypes();
  std::vector<std::vector<double>> candidates;
  candidates.reserve(static_cast<size_t>(x.cols()));
  for (Eigen::Index k = 0; k < x.cols(); ++k) candidates.push_back(Phenotype(x.col(k)));
  return candidates;
}

void Cmaes::Tell(const std::vector<double>& fitnesses) {
  const auto& s = strategy_;
  const int n = s.dimension;
  if (static_cast<int>(fitnesses.size()) != s.lambda)
    throw core::RuntimeError("CMA-ES generation {}: told {} fitnesses for {} candidates",
                             generation_, fitnesses.size(), s.lambda);

  // Rank: descending fitness (maximisation), NaN last, ties by candidate index.
  const std::vector<int> order = RankByFitness(fitnesses);

  // Best so far (phenotype of the top-ranked candidate).
  const Eigen::MatrixXd z = DrawStandardNormals();
  const Eigen::MatrixXd y = b_ * d_.asDiagonal() * z;
  const double top_fitness = fitnesses[static_cast<size_t>(order[0])];
  if (top_fitness > best_fitness_) {
    best_fitness_ = top_fitness;
    best_generation_ = generation_;
    best_x_ = Phenotype(mean_ + sigma_ * y.col(order[0]));
  }

  // Recombination: <y>_w = sum_i w_i y_{i:lambda}; m <- m + c_m sigma <y>_w with c_m = 1.
  Eigen::VectorXd y_w = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < s.mu; ++i) y_w += s.weights[static_cast<size_t>(i)] * y.col(order[static_cast<size_t>(i)]);
  mean_ += sigma_ * y_w;

  // Step-size path: p_sigma <- (1 - c_sigma) p_sigma + sqrt(c_sigma (2 - c_sigma) mu_eff)
  // C^(-1/2) <y>_w, with C^(-1/2) = B D^-1 B^T from the last eigendecomposition.
  const Eigen::VectorXd c_inv_sqrt_y = b_ * (b_.transpose() * y_w).cwiseQuotient(d_);
  p_sigma_ = (1.0 - s.c_sigma) * p_sigma_ +
             std::sqrt(s.c_sigma * (2.0 - s.c_sigma) * s.mu_eff) * c_inv_sqrt_y;
  const double p_sigma_norm = p_sigma_.norm();

  // h_sigma stall rule: stop the rank-one path when p_sigma is long (sigma is increasing
  // fast), ||p_sigma|| / sqrt(1 - (1 - c_sigma)^(2 (g + 1))) < (1.4 + 2 / (n + 1)) E||N||.
  const double path_correction =
      std::sqrt(1.0 - std::pow(1.0 - s.c_sigma, 2.0 * (generation_ + 1)));
  const bool h_sigma =
      p_sigma_norm / path_correction < (1.4 + 2.0 / (n + 1.0)) * s.chi_n;

  // Covariance path: p_c <- (1 - c_c) p_c + h_sigma sqrt(c_c (2 - c_c) mu_eff) <y>_w.
  p_c_ = (1.0 - s.c_c) * p_c_;
  if (h_sigma) p_c_ += std::sqrt(s.c_c * (2.0 - s.c_c) * s.mu_eff) * y_w;

  // C <- (1 + c_1 delta(h_sigma) - c_1 - c_mu) C + c_1 p_c p_c^T + c_mu sum_i w_i y_i y_i^T
  // with delta(h_sigma) = (1 - h_sigma) c_c (2 - c_c) and sum w_i = 1.
  const double delta_h = h_sigma ? 0.0 : s.c_c * (2.0 - s.c_c);
  Eigen::MatrixXd rank_mu = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < s.mu; ++i) {
    const auto col = y.col(order[static_cast<size_t>(i)]);
    rank_mu.noalias() += s.weights[static_cast<size_t>(i)] * col * col.transpose();
  }
  c_ = (1.0 + s.c_1 * delta_h - s.c_1 - s.c_mu) * c_ + s.c_1 * p_c_ * p_c_.transpose() +
       s.c_mu * rank_mu;

  // sigma <- sigma exp((c_sigma / d_sigma) (||p_sigma|| / E||N|| - 1)); the exponent is
  // capped at 1 (as in Hansen's purecma) so one generation cannot blow sigma up.
  sigma_ *= std::exp(std::min(1.0, (s.c_sigma / s.d_sigma) * (p_sigma_norm / s.chi_n - 1.0)));

  ++generation_;
  evaluations_ += s.lambda;

  // Lazy eigendecomposition: only when more than 1 / ((c_1 + c_mu) n 10) generations have
  // passed since the last one (tutorial Appendix B; O(n^2) per generation amortised).
  if (generation_ - eigen_generation_ > 1.0 / ((s.c_1 + s.c_mu) * n * 10.0)) UpdateEigensystem();
}

void Cmaes::UpdateEigensystem() {
  // Enforce symmetry (copy the upper triangle), then C = B diag(D^2) B^T.
  const Eigen::MatrixXd symmetric = c_.selfadjointView<Eigen::Upper>();
  c_ = symmetric;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(c_);
  if (solver.info() != Eigen::Success)
    throw core::RuntimeError("CMA-ES generation {}: eigendecomposition of C failed", generation_);
  Eigen::VectorXd eigenvalues = solver.eigenvalues();
  // Numerical safety: a non-positive eigenvalue (round-off) is lifted to a tiny positive one.
  const double floor = std::max(eigenvalues.maxCoeff(), 0.0) * 1e-20 + 1e-300;
  eigenvalues = eigenvalues.cwiseMax(floor);
  d_ = eigenvalues.cwiseSqrt();
  b_ = solver.eigenvectors();
  eigen_generation_ = generation_;
}

std::vector<double> Cmaes::mean() const { return Phenotype(mean_); }

double Cmaes::condition_number() const {
  const double ratio = d_.maxCoeff() / d_.minCoeff();
  return ratio * ratio;
}

std::string Cmaes::StopReason(double tol_x) const {
  if (!std::isfinite(sigma_) || !mean_.allFinite() || !c_.allFinite())
    return fmt::format("generation {}: the CMA-ES state is not finite (sigma {})", generation_,
                       sigma_);
  const double max_std = sigma_ * std::sqrt(c_.diagonal().maxCoeff());
  if (max_std < tol_x)
    return fmt::format("generation {}: every standard deviation is below {} (largest {})",
                       generation_, tol_x, max_std);
  if (condition_number() > 1e14)
    return fmt::format("generation {}: condition number of C {} exceeds 1e14", generation_,
                       condition_number());
  return "";
}

bool Cmaes::operator==(const Cmaes& other) const { return Serialize() == other.Serialize(); }

std::string Cmaes::Serialize() const {
  StateWriter w;
  const int n = strategy_.dimension;
  const auto nn = static_cast<size_t>(n) * static_cast<size_t>(n);
  w.Line(kFormatTag, std::to_string(kFormatVersion));
  w.Line("dimension", std::to_string(n));
  w.Line("population_size", std::to_string(strategy_.lambda));
  w.Line("configured_population_size", std::to_string(config_.population_size));
  w.Line("seed", std::to_string(config_.seed));
  w.Line("initial_sigma", HexDouble(config_.initial_sigma));
  w.Doubles("initial_mean", config_.initial_mean);
  w.Doubles("initial_stds", config_.initial_stds);
  w.Doubles("lower_bounds", config_.lower_bounds);
  w.Doubles("upper_bounds", config_.upper_bounds);
  w.Line("generation", std::to_string(generation_));
  w.Line("eigen_generation", std::to_string(eigen_generation_));
  w.Line("evaluations", std::to_string(evaluations_));
  w.Line("sigma", HexDouble(sigma_));
  w.Doubles("mean", mean_.data(), static_cast<size_t>(n));
  w.Doubles("p_sigma", p_sigma_.data(), static_cast<size_t>(n));
  w.Doubles("p_c", p_c_.data(), static_cast<size_t>(n));
  // Matrices in Eigen's column-major storage order.
  w.Doubles("c", c_.data(), nn);
  w.Doubles("b", b_.data(), nn);
  w.Doubles("d", d_.data(), static_cast<size_t>(n));
  w.Line("best_fitness", HexDouble(best_fitness_));
  w.Line("best_generation", std::to_string(best_generation_));
  w.Doubles("best_candidate", best_x_);
  w.Line("end", "cmaes");
  return w.Text();
}

Cmaes Cmaes::Deserialize(std::string_view text) {
  StateReader r(text);
  const auto version = ParseInteger(r.One(kFormatTag), kFormatTag);
  if (version != kFormatVersion)
    throw core::UsageError("CMA-ES state: format version {}, this build reads version {}", version,
                           kFormatVersion);
  Cmaes cma;
  const auto n64 = ParseInteger(r.One("dimension"), "dimension");
  const auto lambda64 = ParseInteger(r.One("population_size"), "population_size");
  if (n64 < 1 || n64 > 100000 || lambda64 < 2 || lambda64 > 10000000)
    throw core::UsageError("CMA-ES state: dimension {} / population_size {} out of range", n64,
                           lambda64);
  const int n = static_cast<int>(n64);
  const auto un = static_cast<size_t>(n);
  auto& c = cma.config_;
  c.population_size = static_cast<int>(
      ParseInteger(r.One("configured_population_size"), "configured_population_size"));
  c.seed = ParseUnsigned(r.One("seed"), "seed");
  c.initial_sigma = ParseHexDouble(r.One("initial_sigma"), "initial_sigma");
  c.initial_mean = r.Doubles("initial_mean", un);
  c.initial_stds = r.OptionalDoubles("initial_stds", un);
  c.lower_bounds = r.OptionalDoubles("lower_bounds", un);
  c.upper_bounds = r.OptionalDoubles("upper_bounds", un);
  cma.Validate();
  cma.strategy_ = DefaultCmaesStrategy(n, c.population_size);
  if (cma.strategy_.lambda != lambda64)
    throw core::UsageError("CMA-ES state: population_size {} disagrees with the configured {}",
                           lambda64, c.population_size);
  cma.generation_ = static_cast<int>(ParseInteger(r.One("generation"), "generation"));
  cma.eigen_generation_ =
      static_cast<int>(ParseInteger(r.One("eigen_generation"), "eigen_generation"));
  cma.evaluations_ = ParseInteger(r.One("evaluations"), "evaluations");
  cma.sigma_ = ParseHexDouble(r.One("sigma"), "sigma");
  cma.mean_ = ToEigen(r.Doubles("mean", un));
  cma.p_sigma_ = ToEigen(r.Doubles("p_sigma", un));
  cma.p_c_ = ToEigen(r.Doubles("p_c", un));
  const auto matrix = [&](std::string_view key) {
    const auto values = r.Doubles(key, un * un);
    return Eigen::MatrixXd(Eigen::Map<const Eigen::MatrixXd>(values.data(), n, n));
  };
  cma.c_ = matrix("c");
  cma.b_ = matrix("b");
  cma.d_ = ToEigen(r.Doubles("d", un));
  cma.best_fitness_ = ParseHexDouble(r.One("best_fitness"), "best_fitness");
  cma.best_generation_ =
      static_cast<int>(ParseInteger(r.One("best_generation"), "best_generation"));
  cma.best_x_ = r.OptionalDoubles("best_candidate", un);
  if (r.One("end") != "cmaes")
    throw core::UsageError("CMA-ES state: the `end` line is damaged");
  if (!(cma.sigma_ > 0) || cma.generation_ < 0 || cma.eigen_generation_ > cma.generation_)
    throw core::UsageError("CMA-ES state: sigma {} / generation {} / eigen_generation {} invalid",
                           cma.sigma_, cma.generation_, cma.eigen_generation_);
  return cma;
}

}  // namespace params
