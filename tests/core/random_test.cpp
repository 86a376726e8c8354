#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "core/hash.h"
#include "core/random.h"
#include "core/text.h"

TEST_CASE("the same seed repeats the same stream, derived streams differ", "[core][random]") {
  core::Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const auto x = a.NextU64();
    CHECK(x == b.NextU64());
    CHECK(x != c.NextU64());
  }
  CHECK(core::DeriveSeed(7, "vision") != core::DeriveSeed(7, "beam"));
  CHECK(core::DeriveSeed(7, "vision") == core::DeriveSeed(7, "vision"));
  std::set<uint64_t> seeds;
  for (uint64_t i = 0; i < 1000; ++i) seeds.insert(core::DeriveSeed(1, i));
  CHECK(seeds.size() == 1000);
}

TEST_CASE("uniform and normal draws have the right moments", "[core][random]") {
  core::Rng rng(1);
  const int n = 200000;
  double sum = 0, sum_sq = 0, nsum = 0, nsum_sq = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.Uniform(-1, 3);
    REQUIRE(u >= -1);
    REQUIRE(u < 3);
    sum += u;
    sum_sq += u * u;
    const double z = rng.Normal(2.0, 0.5);
    nsum += z;
    nsum_sq += z * z;
  }
  const double mean = sum / n, var = sum_sq / n - mean * mean;
  CHECK(mean == Approx(1.0).margin(0.01));
  CHECK(var == Approx(16.0 / 12.0).epsilon(0.01));
  const double nmean = nsum / n, nvar = nsum_sq / n - nmean * nmean;
  CHECK(nmean == Approx(2.0).margin(0.005));
  CHECK(std::sqrt(nvar) == Approx(0.5).epsilon(0.01));
}

TEST_CASE("FNV-1a matches its published test vectors", "[core][hash]") {
  CHECK(core::Fnv1a64("") == 0xcbf29ce484222325ULL);
  CHECK(core::Fnv1a64("a") == 0xaf63dc4c8601ec8cULL);
  CHECK(core::Fnv1a64("foobar") == 0x85944171f73967e8ULL);
  CHECK(core::ContentHash("a") == "af63dc4c8601ec8c");
  core::Hasher h1, h2;
  h1.Add(1.0).Add(uint64_t{2});
  h2.Add(1.0).Add(uint64_t{2});
  CHECK(h1.digest() == h2.digest());
  core::Hasher h3;
  h3.Add(std::nextafter(1.0, 2.0)).Add(uint64_t{2});
  CHECK(h3.digest() != h1.digest());
}

TEST_CASE("did-you-mean finds plausible typos only", "[core][text]") {
  const std::vector<std::string> words = {"game", "speed", "league", "report"};
  CHECK(core::EditDistance("kitten", "sitting") == 3);
  CHECK(core::EditDistance("gmae", "game") == 1);
  CHECK(core::ClosestMatch("gmae", words) == std::optional<std::string>("game"));
  CHECK(core::ClosestMatch("leauge", words) == std::optional<std::string>("league"));
  CHECK_FALSE(core::ClosestMatch("xyzzy", words).has_value());
}
