#include <catch2/catch.hpp>

#include "core/fields.h"
#include "tests/support/usage_error.h"

namespace {

struct Gait {
  double step_mm = 0;
  double period_s = 0;
  int steps = 0;
  bool feedback = false;
  std::string name;
};

constexpr core::Field<Gait> kGaitFields[] = {
    {"step_mm", &Gait::step_mm, "mm", 0, 200, "largest forward step"},
    {"period_s", &Gait::period_s, "s", 0.01, 2, "phase length"},
    {"steps", &Gait::steps, "", 0, 100, "step count"},
    {"feedback", &Gait::feedback, "", 0, 1, "feedback on"},
    {"name", &Gait::name, "", 0, 0, "label"},
};

using test_support::UsageErrorOf;

}  // namespace

TEST_CASE("a struct loads from TOML, saves and loads back to the same values", "[core][fields]") {
  const auto doc = core::Document::ParseToml(
      "[gait]\nstep_mm = 50.5\nperiod_s = 0.38\nsteps = 7\nfeedback = true\nname = \"a\\\"b\"\n",
      "gait.toml");
  const Gait g = core::LoadStruct<Gait>(doc, kGaitFields, "gait");
  CHECK(g.step_mm == 50.5);
  CHECK(g.period_s == 0.38);
  CHECK(g.steps == 7);
  CHECK(g.feedback);
  CHECK(g.name == "a\"b");
  doc.RejectUnconsumed({});

  const std::string saved = "[gait]\n" + core::SaveStruct<Gait>(g, kGaitFields);
  const auto again = core::Document::ParseToml(saved, "saved.toml");
  const Gait h = core::LoadStruct<Gait>(again, kGaitFields, "gait");
  CHECK(h.step_mm == g.step_mm);
  CHECK(h.period_s == g.period_s);
  CHECK(h.steps == g.steps);
  CHECK(h.feedback == g.feedback);
  CHECK(h.name == g.name);
}

TEST_CASE("doubles round-trip exactly through save and load", "[core][fields]") {
  Gait g;
  g.step_mm = 0.1 + 0.2;  // not representable in short decimal
  g.period_s = 1.0 / 3.0;
  const auto doc = core::Document::ParseToml(core::SaveStruct<Gait>(g, kGaitFields), "x.toml");
  const Gait h = core::LoadStruct<Gait>(doc, kGaitFields);
  CHECK(h.step_mm == g.step_mm);
  CHECK(h.period_s == g.period_s);
}

TEST_CASE("parameter-file errors name the file, line, key, value and what is accepted",
          "[core][fields]") {
  SECTION("missing key") {
    const auto doc = core::Document::ParseToml("step_mm = 1\nperiod_s = 0.1\nsteps = 1\nname = \"\"\n", "g.toml");
    const auto m = UsageErrorOf([&] { core::LoadStruct<Gait>(doc, kGaitFields); });
    CHECK_THAT(m, Catch::Contains("g.toml") && Catch::Contains("missing key `feedback`"));
  }
  SECTION("unknown key with a suggestion") {
    const auto doc = core::Document::ParseToml(
        "step_mm = 1\nperiod_s = 0.1\nsteps = 1\nfeedback = false\nname = \"\"\nstpe_mm = 3\n", "g.toml");
    core::LoadStruct<Gait>(doc, kGaitFields);
    const auto m = UsageErrorOf([&] { doc.RejectUnconsumed(core::FieldKeys<Gait>(kGaitFields)); });
    CHECK_THAT(m, Catch::Contains("g.toml:6") && Catch::Contains("unknown key `stpe_mm`") &&
                      Catch::Contains("did you mean `step_mm`?"));
  }
  SECTION("wrong type") {
    const auto doc = core::Document::ParseToml(
        "step_mm = \"big\"\nperiod_s = 0.1\nsteps = 1.5\nfeedback = false\nname = \"\"\n", "g.toml");
    const auto m = UsageErrorOf([&] { core::LoadStruct<Gait>(doc, kGaitFields); });
    CHECK_THAT(m, Catch::Contains("g.toml:1") && Catch::Contains("`step_mm` = \"big\"") &&
                      Catch::Contains("a number is accepted"));
    CHECK_THAT(m, Catch::Contains("g.toml:3") && Catch::Contains("an integer is accepted"));
    CHECK_THAT(m, Catch::Contains("2 problems"));
  }
  SECTION("out of the sanity range") {
    const auto doc = core::Document::ParseToml(
        "step_mm = 500\nperiod_s = 0.1\nsteps = 1\nfeedback = false\nname = \"\"\n", "g.toml");
    const auto m = UsageErrorOf([&] { core::LoadStruct<Gait>(doc, kGaitFields); });
    CHECK_THAT(m, Catch::Contains("`step_mm` = 500") && Catch::Contains("[0, 200] mm"));
  }
  SECTION("invalid TOML") {
    const auto m = UsageErrorOf([] { core::Document::ParseToml("step_mm = = 1\n", "bad.toml"); });
    CHECK_THAT(m, Catch::Contains("bad.toml:1") && Catch::Contains("not valid TOML"));
  }
  SECTION("missing file") {
    const auto m = UsageErrorOf([] { core::Document::LoadToml("/nonexistent/walk.toml"); });
    CHECK_THAT(m, Catch::Contains("/nonexistent/walk.toml") && Catch::Contains("no such file"));
  }
}

TEST_CASE("a flag overrides the same setting in a file", "[core][fields]") {
  auto doc = core::Document::ParseToml(
      "step_mm = 1\nperiod_s = 0.1\nsteps = 1\nfeedback = false\nname = \"\"\n", "g.toml");
  doc.Set("steps", int64_t{42}, "--steps");
  CHECK(core::LoadStruct<Gait>(doc, kGaitFields).steps == 42);
}

TEST_CASE("the optimiser's vector reads and writes the named fields", "[core][fields]") {
  Gait g;
  g.step_mm = 10;
  g.period_s = 0.5;
  const std::vector<std::string> keys = {"period_s", "step_mm"};
  CHECK(core::ToVector<Gait>(g, kGaitFields, keys) == std::vector<double>{0.5, 10});
  const Gait h = core::FromVector<Gait>(g, kGaitFields, keys, {0.25, 20});
  CHECK(h.period_s == 0.25);
  CHECK(h.step_mm == 20);
  CHECK_THROWS_WITH(core::ToVector<Gait>(g, kGaitFields, {"stpe_mm"}),
                    Catch::Contains("did you mean `step_mm`"));
  CHECK_THROWS_WITH(core::ToVector<Gait>(g, kGaitFields, {"steps"}),
                    Catch::Contains("not a real-valued field"));
}

TEST_CASE("validation lists every out-of-range value", "[core][fields]") {
  Gait g;
  g.step_mm = -1;
  g.period_s = 5;
  CHECK(core::Validate<Gait>(g, kGaitFields).size() == 2);
  g.step_mm = 1;
  g.period_s = 0.5;
  CHECK(core::Validate<Gait>(g, kGaitFields).empty());
}
