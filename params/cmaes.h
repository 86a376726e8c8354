#pragma once
// CMA-ES with an ask/tell interface: the standard (mu/mu_w, lambda) strategy of Hansen's
// tutorial ("The CMA Evolution Strategy: A Tutorial", arXiv:1604.00772, Appendix A and its
// Table 1) with its default strategy parameters and positive recombination weights only (no active
// CMA): cumulative step-size adaptation, rank-one and rank-mu covariance updates, the
// h_sigma stall rule, and a lazily updated eigendecomposition of C.
//
// FITNESS IS MAXIMISED: Tell() takes one fitness per candidate, higher is better (the learning
// tasks' rewards). To minimise f, tell -f. A NaN fitness ranks below every number.
//
// Bounds: repair by reflection, used as a genotype-to-phenotype map. The search distribution
// lives in an unbounded genotype space; each sampled genotype x is mirrored into [lo, hi]
// coordinate by coordinate (the triangle wave with period 2 (hi - lo), so x = lo - d maps to
// lo + d and x = hi + d to hi - d, repeatedly), and the mirrored point is the candidate that
// is returned and evaluated. The CMA update uses the unmirrored genotype samples, so the
// distribution stays exactly Gaussian and every update is the unmodified algorithm. Because
// CMA-ES only uses the ranking, an optimum on a bound is a kink of f(mirror(x)) and the mean
// converges onto it. Every returned candidate is inside [lo, hi] (inclusive) by construction.
//
// Randomness: generation g's standard normal draws come from a fresh core::Rng seeded with
// core::DeriveSeed(DeriveSeed(seed, "cmaes"), g), drawn candidate by candidate, coordinate by
// coordinate. The generator state is therefore (seed, generation) and needs no saving, and
// Ask() is a const function of the state: it returns the same candidates each time it is
// called until Tell().
//
// Serialize() writes the whole state (configuration, mean, sigma, C, B, D, both paths,
// generation counters, evaluations, best so far) as text with every double as a hex float;
// Deserialize() reads it back bit-exactly, so a run checkpointed after any Tell() and resumed
// produces exactly the candidates an uninterrupted run would (same build).

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

namespace params {

/// What a CMA-ES run starts from (its configuration; constant for the run).
struct CmaesConfig {
  /// Starting mean (phenotype); inside the bounds when bounds are given.
  std::vector<double> initial_mean;
  /// Initial step size sigma_0 (in the units of the coordinates, times initial_stds).
  double initial_sigma = 0.3;
  /// Per-coordinate initial standard deviations relative to sigma_0: C_0 = diag(stds^2).
  /// Empty means all 1 (C_0 = I).
  std::vector<double> initial_stds;
  /// Lower and upper bounds per coordinate; both empty means unbounded. Infinite entries leave
  /// that side of that coordinate unbounded.
  std::vector<double> lower_bounds;
  std::vector<double> upper_bounds;
  /// lambda; 0 means the default 4 + floor(3 ln n). At least 2.
  int population_size = 0;
  /// The run seed (or a stream derived from it): the only source of randomness.
  uint64_t seed = 0;
};

/// The strategy parameters derived from n and lambda (Hansen's tutorial, Table 1).
struct CmaesStrategy {
  int dimension = 0;        ///< n
  int lambda = 0;           ///< population size
  int mu = 0;               ///< number of parents, floor(lambda / 2)
  std::vector<double> weights;  ///< w_1..w_mu, positive, decreasing, sum 1
  double mu_eff = 0;        ///< (sum w)^2 / sum w^2
  double c_sigma = 0;       ///< step-size path learning rate
  double d_sigma = 0;       ///< step-size damping
  double c_c = 0;           ///< covariance path learning rate
  double c_1 = 0;           ///< rank-one learning rate
  double c_mu = 0;          ///< rank-mu learning rate
  double chi_n = 0;         ///< E||N(0, I)||
};

/// The strategy parameters for dimension n and population size lambda (0 = default).
CmaesStrategy DefaultCmaesStrategy(int dimension, int lambda);

/// Mirrors x into [lo, hi] (repair by reflection, period 2 (hi - lo)); identity when the
/// interval is unbounded on the side x lies beyond.
double ReflectIntoBounds(double x, double lo, double hi);

/// Candidate indices by descending fitness (maximisation); NaN last; ties by ascending index.
/// The ranking Tell() selects by, and the one that picks a generation's best.
std::vector<int> RankByFitness(const std::vector<double>& fitnesses);

class Cmaes {
 public:
  /// Checks the configuration (throws core::Error naming the bad value).
  explicit Cmaes(const CmaesConfig& config);

  /// The current generation's lambda candidates (phenotypes, each inside the bounds), in the
  /// order Tell() expects their fitnesses. Same result on every call until Tell().
  std::vector<std::vector<double>> Ask() const;
  /// Updates the distribution from one fitness per candidate of Ask(), higher is better,
  /// and moves to the next generation.
  void Tell(const std::vector<double>& fitnesses);

  /// The whole state as text (doubles as hex floats).
  std::string Serialize() const;
  /// Reads Serialize()'s text back exactly; throws core::Error on malformed text.
  static Cmaes Deserialize(std::string_view text);

  /// Number of completed Tell() calls (0 before the first).
  int generation() const { return generation_; }
  /// Number of fitnesses told so far.
  int64_t evaluations() const { return evaluations_; }
  int dimension() const { return strategy_.dimension; }
  int population_size() const { return strategy_.lambda; }
  const CmaesStrategy& strategy() const { return strategy_; }
  const CmaesConfig& config() const { return config_; }
  double sigma() const { return sigma_; }
  /// The distribution mean mirrored into the bounds (the current point estimate).
  std::vector<double> mean() const;
  /// The distribution mean in genotype space (unmirrored).
  const Eigen::VectorXd& genotype_mean() const { return mean_; }
  const Eigen::MatrixXd& covariance() const { return c_; }
  /// max / min eigenvalue of C (from the last eigendecomposition).
  double condition_number() const;
  /// Generation of the last eigendecomposition of C (lazy: may lag generation()).
  int eigen_generation() const { return eigen_generation_; }
  /// Why the search cannot usefully go on, or "" while it can: a non-finite state, every
  /// coordinate's standard deviation sigma sqrt(C_ii) below tol_x, or C's condition number
  /// above 1e14 (Hansen's ConditionCov). The caller decides whether to stop.
  std::string StopReason(double tol_x = 1e-12) const;
  /// Best candidate told so far (phenotype), its fitness and the generation it came from;
  /// empty / -infinity / -1 before the first Tell().
  const std::vector<double>& best_candidate() const { return best_x_; }
  double best_fitness() const { return best_fitness_; }
  int best_generation() const { return best_generation_; }

  /// Bit-exact equality of the whole state.
  bool operator==(const Cmaes& other) const;

 private:
  Cmaes() = default;
  void Validate() const;
  /// Standard normal draws of the current generation, one column per candidate.
  Eigen::MatrixXd DrawStandardNormals() const;
  /// Genotype samples x_k = m + sigma B D z_k, one column per candidate.
  Eigen::MatrixXd SampleGenotypes() const;
  std::vector<double> Phenotype(const Eigen::VectorXd& x) const;
  void UpdateEigensystem();

  CmaesConfig config_;
  CmaesStrategy strategy_;
  Eigen::VectorXd mean_;      ///< m, genotype space
  double sigma_ = 0;          ///< step size
  Eigen::MatrixXd c_;         ///< covariance matrix C
  Eigen::MatrixXd b_;         ///< eigenvectors of C (columns), as of eigen_generation_
  Eigen::VectorXd d_;         ///< square roots of the eigenvalues of C, as of eigen_generation_
  Eigen::VectorXd p_sigma_;   ///< conjugate evolution path
  Eigen::VectorXd p_c_;       ///< evolution path of C
  int generation_ = 0;
  int eigen_generation_ = 0;  ///< generation of the last eigendecomposition
  int64_t evaluations_ = 0;
  std::vector<double> best_x_;
  double best_fitness_ = 0;
  int best_generation_ = -1;
};

}  // namespace params
