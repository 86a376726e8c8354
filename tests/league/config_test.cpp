
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "core/error.h"
#include "league/config.h"

namespace {

const char* kGood = R"(name = "t"
agents = ["A", "B", "C"]
format = "round-robin"
games_per_pairing = 4
half_seconds = 60
profile = "fast"
seed = 3
)";

std::string LoadError(const std::string& text) {
  try {
    league::LoadLeagueConfig(core::Document::ParseToml(text, "leagues/x.toml"));
  } catch (const core::Error& e) {
    CHECK(e.kind() == core::ErrorKind::kUsage);
    return e.what();
  }
  FAIL("no error for:\n" << text);
  return {};
}

// Text plus a line (`a + b` on strings trips GCC 12's -Wrestrict false positive).
std::string With(std::string text, const char* line) {
  text += line;
  return text;
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  REQUIRE(pos != std::string::npos);
  return text.replace(pos, from.size(), to);
}

}  // namespace

TEST_CASE("a good league file loads with defaults for the optional keys") {
  const auto c = league::LoadLeagueConfig(core::Document::ParseToml(kGood, "x.toml"));
  CHECK(c.name == "t");
  CHECK(c.agents == std::vector<std::string>{"A", "B", "C"});
  CHECK(c.games_per_pairing == 4);
  CHECK(c.half_seconds == 60.0);
  CHECK(c.seed == 3);
  CHECK(c.jobs == 0);
  CHECK(c.retries == 2);
  CHECK_FALSE(c.self_play);
}

TEST_CASE("the canonical form reads back unchanged") {
  auto c = league::LoadLeagueConfig(core::Document::ParseToml(kGood, "x.toml"));
  c.format = league::kFormatGauntlet;
  c.challenger = "B";
  c.self_play = true;
  c.game_deadline_s = 12.5;
  const std::string text = league::SaveLeagueConfig(c);
  const auto back = league::LoadLeagueConfig(core::Document::ParseToml(text, "saved"));
  CHECK(league::SaveLeagueConfig(back) == text);
  CHECK(back.challenger == "B");
  CHECK(back.game_deadline_s == 12.5);
}

TEST_CASE("an unknown key names the file, the line, the key and the closest key") {
  const std::string e = LoadError(With(kGood, "games_per_pairng = 4\n"));
  CHECK_THAT(e, Catch::Contains("leagues/x.toml:8"));
  CHECK_THAT(e, Catch::Contains("`games_per_pairng`"));
  CHECK_THAT(e, Catch::Contains("did you mean `games_per_pairing`"));
}

TEST_CASE("a bad format names the value and what is accepted") {
  const std::string e = LoadError(Replace(kGood, "\"round-robin\"", "\"round-robn\""));
  CHECK_THAT(e, Catch::Contains("leagues/x.toml:3"));
  CHECK_THAT(e, Catch::Contains("`format` = \"round-robn\""));
  CHECK_THAT(e, Catch::Contains("\"round-robin\", \"gauntlet\""));
  CHECK_THAT(e, Catch::Contains("did you mean `round-robin`"));
}

TEST_CASE("an odd number of games per pairing is refused") {
  const std::string e = LoadError(Replace(kGood, "games_per_pairing = 4", "games_per_pairing = 5"));
  CHECK_THAT(e, Catch::Contains("leagues/x.toml:4"));
  CHECK_THAT(e, Catch::Contains("`games_per_pairing` = 5"));
  CHECK_THAT(e, Catch::Contains("even"));
}

TEST_CASE("a bad profile, a missing key and a wrong type are all reported together") {
  std::string text = Replace(kGood, "\"fast\"", "\"quick\"");
  text = Replace(text, "seed = 3\n", "");
  text = Replace(text, "half_seconds = 60", "half_seconds = \"60\"");
  const std::string e = LoadError(text);
  CHECK_THAT(e, Catch::Contains("3 problems"));
  CHECK_THAT(e, Catch::Contains("`profile` = \"quick\""));
  CHECK_THAT(e, Catch::Contains("\"fast\", \"faithful\""));
  CHECK_THAT(e, Catch::Contains("missing key `seed`"));
  CHECK_THAT(e, Catch::Contains("`half_seconds` = \"60\" is a string; a number is accepted"));
}

TEST_CASE("a gauntlet needs a challenger among the agents") {
  std::string text = Replace(kGood, "\"round-robin\"", "\"gauntlet\"");
  CHECK_THAT(LoadError(With(text, "challenger = \"Z\"\n")), Catch::Contains("`challenger` = \"Z\" is not one of `agents`"));
  CHECK_THAT(LoadError(With(text, "challenger = \"Z\"\n")), Catch::Contains("leagues/x.toml:8"));
  CHECK_THAT(LoadError(With(kGood, "challenger = \"A\"\n")), Catch::Contains("only a gauntlet"));
}

TEST_CASE("agents must be distinct and at least two") {
  CHECK_THAT(LoadError(Replace(kGood, "[\"A\", \"B\", \"C\"]", "[\"A\", \"A\"]")),
             Catch::Contains("lists \"A\" twice"));
  CHECK_THAT(LoadError(Replace(kGood, "[\"A\", \"B\", \"C\"]", "[\"A\"]")),
             Catch::Contains("at least 2"));
  CHECK_THAT(LoadError(Replace(kGood, "[\"A\", \"B\", \"C\"]", "[\"A\", \"B C\"]")),
             Catch::Contains("without spaces"));
}

TEST_CASE("a flag override is named as the origin of its error") {
  core::Document doc = core::Document::ParseToml(kGood, "leagues/x.toml");
  doc.Set("games_per_pairing", core::FieldValue(int64_t{7}), "--games-per-pairing");
  try {
    league::LoadLeagueConfig(doc);
    FAIL("odd games per pairing accepted");
  } catch (const core::Error& e) {
    CHECK_THAT(e.what(), Catch::Contains("--games-per-pairing: `games_per_pairing` = 7"));
  }
}

TEST_CASE("every shipped league file loads") {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(HOLOWALK_SOURCE_DIR) + "/leagues")) {
    if (entry.path().extension() != ".toml") continue;
    INFO(entry.path());
    const auto c = league::LoadLeagueConfigFile(entry.path().string());
    CHECK(league::CheckLeagueConfig(c).empty());
    ++files;
  }
  CHECK(files >= 3);
}

TEST_CASE("an [sprt] table loads through its field list and reads back unchanged") {
  const std::string text = std::string(kGood) +
                           "\n[sprt]\nd0_goals = -0.1\nd1_goals = 0.4\nalpha = 0.05\nbeta = 0.1\n";
  const auto c = league::LoadLeagueConfig(core::Document::ParseToml(text, "x.toml"));
  CHECK(c.sprt.enabled);
  CHECK(c.sprt.d0_goals == -0.1);
  CHECK(c.sprt.d1_goals == 0.4);
  CHECK(c.sprt.beta == 0.1);
  const std::string saved = league::SaveLeagueConfig(c);
  CHECK_THAT(saved, Catch::Contains("[sprt]"));
  const auto back = league::LoadLeagueConfig(core::Document::ParseToml(saved, "saved"));
  CHECK(back.sprt == c.sprt);
  CHECK(league::SaveLeagueConfig(back) == saved);
  // Without the table the canonical form has none, so older stores keep their config hash.
  const auto plain = league::LoadLeagueConfig(core::Document::ParseToml(kGood, "x.toml"));
  CHECK_FALSE(plain.sprt.enabled);
  CHECK(league::SaveLeagueConfig(plain).find("sprt") == std::string::npos);
}
