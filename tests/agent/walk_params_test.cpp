#include <catch2/catch.hpp>

#include <set>

#include "agent/walk/walk_params.h"
#include "tests/agent/walk_test_params.h"

TEST_CASE("the walk field list covers every parameter once, with units in the names", "[walk][params]") {
  const auto fields = agent::walk::WalkFields();
  CHECK(fields.size() * sizeof(double) == sizeof(agent::walk::WalkParams));
  std::set<std::string> keys;
  for (const auto& f : fields) {
    CHECK(keys.insert(std::string(f.key)).second);
    CHECK_FALSE(f.doc.empty());
    CHECK(f.sanity_lo < f.sanity_hi);
    if (f.unit == "mm") CHECK(f.key.ends_with("_mm"));
    if (f.unit == "s") CHECK(f.key.ends_with("_s"));
    if (f.unit == "rad") CHECK(f.key.ends_with("_rad"));
  }
  // f_a, f_m, the three deltas, the delay and the IK lengths are keys of their own (DESIGN 8).
  for (const char* k : {"fraction_in_air", "fraction_moving", "step_change_x", "step_change_y",
                        "step_change_turn", "com_delay_s", "ik_thigh_mm", "ik_tibia_mm",
                        "ik_hip_separation_mm"}) {
    CHECK(keys.count(k) == 1);
  }
  for (auto k : agent::walk::kPaperOptimisedKeys) CHECK(keys.count(std::string(k)) == 1);
}

TEST_CASE("both released sets pass validation and bad values are caught", "[walk][params]") {
  CHECK(agent::walk::ValidateWalk(walk_test::Initial()).empty());
  CHECK(agent::walk::ValidateWalk(walk_test::PosT0()).empty());
  auto p = walk_test::Initial();
  p.phase_length_s = 0;
  p.com_error_max_mm = 5.0;
  p.torso_height_mm = 250;
  const auto problems = agent::walk::ValidateWalk(p);
  CHECK(problems.size() == 3);
}

TEST_CASE("the optimiser's vector reads and writes the named fields", "[walk][params]") {
  const auto p = walk_test::Initial();
  std::vector<std::string> keys(std::begin(agent::walk::kPaperOptimisedKeys), std::end(agent::walk::kPaperOptimisedKeys));
  const auto v = core::ToVector(p, agent::walk::WalkFields(), keys);
  REQUIRE(v.size() == 14);
  CHECK(v[0] == 50.0);
  CHECK(v[8] == 0.38);
  auto w = v;
  w[8] = 0.2;
  const auto q = core::FromVector(p, agent::walk::WalkFields(), keys, w);
  CHECK(q.phase_length_s == 0.2);
  CHECK(q.fraction_in_air == p.fraction_in_air);
  CHECK(agent::walk::PendulumK(p) == Approx(7.486).margin(1e-3));
}
