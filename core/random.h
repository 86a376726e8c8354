#pragma once
// Seeds and random streams. A run's seed determines every draw; each consumer (vision noise,
// placements, start-pose jitter, ...) gets its own stream derived from it by name, so adding a
// consumer never shifts another one's draws. The generator and distributions are written here
// (not <random>'s distributions) so the same seed gives the same numbers with any compiler.

#include <array>
#include <cstdint>
#include <string_view>

namespace core {

/// SplitMix64 finaliser: a bijective 64-bit mix.
constexpr uint64_t Mix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// The seed of the named sub-stream of `parent` ("vision/left/3", "pair/12", ...).
uint64_t DeriveSeed(uint64_t parent, std::string_view stream_name);
/// The seed of the index-th sub-stream of `parent`.
uint64_t DeriveSeed(uint64_t parent, uint64_t index);

/// xoshiro256** generator with portable uniform and normal draws.
class Rng {
 public:
  explicit Rng(uint64_t seed);

  uint64_t NextU64();
  /// Uniform in [0, 1).
  double Uniform01();
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }
  /// Uniform integer in [0, n).
  uint64_t Below(uint64_t n);
  /// Normal with the given mean and standard deviation (Marsaglia polar method).
  double Normal(double mean, double sigma);

 private:
  std::array<uint64_t, 4> s_{};
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace core
