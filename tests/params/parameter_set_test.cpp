#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/error.h"
#include "params/lookup.h"
#include "params/parameter_set.h"
#include "tests/agent/walk_test_params.h"

namespace {

std::string SetText(const std::string& name) {
  std::ifstream in(params::ShippedDir(params::ParamsKind::kSet) / (name + ".toml"));
  REQUIRE(in);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Replaces the whole line that starts with `key =` (or removes it when `line` is empty).
std::string WithLine(std::string text, const std::string& key, const std::string& line) {
  const std::regex re("(^|\n)" + key + " = [^\n]*");
  REQUIRE(std::regex_search(text, re));
  return std::regex_replace(text, re, line.empty() ? std::string("$1") : "$1" + line);
}

std::string ErrorOf(const std::string& text) {
  try {
    params::ParseParameterSet(text, "sets/test.toml");
  } catch (const core::Error& e) {
    CHECK(e.kind() == core::ErrorKind::kUsage);
    return e.what();
  }
  FAIL("no error");
  return {};
}

int LineOf(const std::string& text, const std::string& key) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.rfind(key + " =", 0) == 0) return n;
  }
  return -1;
}

}  // namespace

TEST_CASE("the shipped sets load by name with the released values", "[params]") {
  const auto initial = params::LoadParameterSet("initial");
  CHECK(initial.meta.name == "initial");
  CHECK(initial.walk.phase_length_s == 0.38);
  CHECK(initial.walk.max_step_turn_rad == 1.22);
  CHECK(initial.walk.fraction_in_air == 0.6);
  CHECK(initial.walk.fraction_moving == 0.6);
  CHECK(initial.walk.com_delay_s == 0.02);
  CHECK(initial.walk.ik_thigh_mm == 100.0);
  CHECK(initial.walk.ik_tibia_mm == 102.75);
  CHECK(initial.walk.ik_hip_separation_mm == 100.0);
  CHECK(initial.walk.step_change_x == 0.03);
  CHECK(initial.walk.step_change_turn == 0.03);
  const auto t0 = params::LoadParameterSet("utaustinvilla-pos-t0");
  CHECK(t0.walk.phase_length_s == 0.06252433781071613);
  CHECK(t0.walk.fraction_on_ground == -0.02207231908990039);
  CHECK(t0.walk.fraction_in_air == 1.1229075969791498);  // independent of f_g
  CHECK(t0.walk.step_change_y == 0.049536000043868426);
  CHECK(t0.walk.com_delay_s == 0.02);
  CHECK(t0.walk.ik_tibia_mm == 102.75);
  CHECK(initial.content_hash != t0.content_hash);
  // The agent tests' copies are the files' values.
  CHECK(initial.walk == walk_test::Initial());
  CHECK(t0.walk == walk_test::PosT0());
  for (const auto& name : params::ListTomlStems(params::ShippedDir(params::ParamsKind::kSet))) {
    const auto set = params::LoadParameterSet(name);
    CHECK(set.meta.name == name);
    CHECK_FALSE(set.meta.source.empty());
    CHECK_FALSE(set.meta.provenance.empty());
  }
}

TEST_CASE("a set round-trips through its canonical text", "[params]") {
  const auto original = params::LoadParameterSet("utaustinvilla-pos-t0");
  const std::string text = params::SaveParameterSet(original);
  const auto back = params::ParseParameterSet(text, "saved.toml");
  CHECK(back.walk == original.walk);
  CHECK(back.meta == original.meta);
  CHECK(back.content_hash == original.content_hash);
  CHECK(back.file_hash != original.file_hash);  // the comments and layout differ
  CHECK(params::SaveParameterSet(back) == text);
  // A changed value changes the content hash.
  auto changed = original;
  changed.walk.com_delay_s = 0.08;
  CHECK(params::ParseParameterSet(params::SaveParameterSet(changed), "x").content_hash != original.content_hash);
}

TEST_CASE("parameter-file errors name the file, line, key, value and accepted range", "[params]") {
  const std::string good = SetText("initial");
  SECTION("unknown key with did-you-mean") {
    const std::string text = WithLine(good, "step_height_mm", "stpe_height_mm = 20.0");
    const std::string e = ErrorOf(text);
    CHECK_THAT(e, Catch::Contains("unknown key `walk.stpe_height_mm`"));
    CHECK_THAT(e, Catch::Contains("did you mean `walk.step_height_mm`"));
    CHECK_THAT(e, Catch::Contains("sets/test.toml:" + std::to_string(LineOf(text, "stpe_height_mm"))));
    // ...and the key it replaced is reported missing in the same message.
    CHECK_THAT(e, Catch::Contains("missing key `walk.step_height_mm`"));
  }
  SECTION("missing key") {
    const std::string e = ErrorOf(WithLine(good, "com_delay_s", ""));
    CHECK_THAT(e, Catch::Contains("sets/test.toml"));
    CHECK_THAT(e, Catch::Contains("missing key `walk.com_delay_s`"));
  }
  SECTION("missing meta key") {
    CHECK_THAT(ErrorOf(WithLine(good, "provenance", "")), Catch::Contains("missing key `meta.provenance`"));
  }
  SECTION("out of range") {
    const std::string text = WithLine(good, "phase_length_s", "phase_length_s = 5.0");
    const std::string e = ErrorOf(text);
    CHECK_THAT(e, Catch::Contains("sets/test.toml:" + std::to_string(LineOf(text, "phase_length_s"))));
    CHECK_THAT(e, Catch::Contains("`walk.phase_length_s` = 5"));
    CHECK_THAT(e, Catch::Contains("[0.005, 2]"));
  }
  SECTION("wrong type") {
    CHECK_THAT(ErrorOf(WithLine(good, "step_height_mm", "step_height_mm = \"high\"")), Catch::Contains("a number is accepted"));
  }
  SECTION("relation between keys") {
    CHECK_THAT(ErrorOf(WithLine(good, "com_error_max_mm", "com_error_max_mm = 7.5")),
               Catch::Contains("must exceed `com_error_normal_mm`"));
  }
  SECTION("several problems at once") {
    std::string text = WithLine(good, "x_factor", "x_factor = 50.0");
    text = WithLine(text, "ik_tibia_mm", "");
    const std::string e = ErrorOf(text);
    CHECK_THAT(e, Catch::Contains("x_factor"));
    CHECK_THAT(e, Catch::Contains("ik_tibia_mm"));
  }
  SECTION("not TOML") { CHECK_FALSE(ErrorOf("[walk\nmax = ").empty()); }
}

TEST_CASE("sets are found by name in a given directory, by path, or not at all", "[params]") {
  const auto dir = std::filesystem::temp_directory_path() / "holowalk-parameter-set-test";
  std::filesystem::create_directories(dir);
  std::string text = SetText("initial");
  text = WithLine(text, "name", "name = \"mine\"");
  {
    std::ofstream(dir / "mine.toml") << text;
  }
  CHECK(params::LoadParameterSet("mine", {dir}).meta.name == "mine");
  CHECK(params::LoadParameterSet((dir / "mine.toml").string()).meta.name == "mine");
  CHECK_THROWS_WITH(params::LoadParameterSet("intial"), Catch::Contains("did you mean `initial`"));
  CHECK_THROWS_WITH(params::LoadParameterSet((dir / "absent.toml").string()), Catch::Contains("absent.toml"));
  std::filesystem::remove_all(dir);
}
