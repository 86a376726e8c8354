// scripts/fidelity-games (docs/fidelity.md): the same side-swapped games in holowalk's worlds
// (behind `holowalk serve` with `holowalk connect` clients, and `holowalk game`), and the table
// of goals and falls it prints from their records. Short halves; no real server here.

#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/app/run_command.h"
#include "tests/support/temp_dir.h"

namespace {

CommandResult RunScript(const std::string& env, const std::string& args,
                        const std::filesystem::path& dir) {
  const std::string command = std::string("cd ") + HOLOWALK_SOURCE_DIR + " && " + env +
                              " HOLOWALK=" + HOLOWALK_BINARY + " scripts/fidelity-games " + args +
                              " >" + (dir / "out").string() + " 2>" + (dir / "err").string() +
                              " </dev/null";
  const int raw = std::system(command.c_str());
  CommandResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  r.out = ReadWhole(dir / "out");
  r.err = ReadWhole(dir / "err");
  return r;
}

nlohmann::json Json(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST_CASE("fidelity-games plays side-swapped games behind serve and in the world, and tables them",
          "[app][scripts]") {
  test_support::TempDir dir("fidelity_games");
  const auto out = dir.path() / "games";
  const std::string port = std::to_string(20000 + ::getpid() % 20000);
  const auto r = RunScript("WORLDS='serve-fast game-fast' HALF_SECONDS=1 PORT=" + port,
                           "run - " + out.string() + " Final Initial 2", dir.path());
  INFO(r.err);
  REQUIRE(r.status == 0);
  // Game 1: Final left, seed 1; game 2: sides swapped, the same seed.
  const auto game2 = Json(out / "game-fast/game2/game.json");
  CHECK(game2["left"]["agent"] == "Initial");
  CHECK(game2["right"]["agent"] == "Final");
  CHECK(game2["seed"] == 1);
  const auto serve1 = Json(out / "serve-fast/game1/serve.json");
  CHECK(serve1["agents"] == 18);
  CHECK(serve1["play_mode"] == "GameOver");
  CHECK(Json(out / "serve-fast/game1/left.json")["agent"]["name"] == "Final");
  CHECK(Json(out / "serve-fast/game2/left.json")["agent"]["name"] == "Initial");
  // The table has every game with the score its record holds.
  const std::string score = std::to_string(game2["score"]["left"].get<int>()) + ":" +
                            std::to_string(game2["score"]["right"].get<int>());
  CHECK_THAT(r.out, Catch::Contains("| game-fast | 2 | Initial | Final | 1 | " + score + " |"));
  CHECK_THAT(r.out, Catch::Contains("| serve-fast | 1 | Final | Initial | 1 |"));
  CHECK_THAT(r.out, Catch::Contains("Final's goal difference per game"));
  CHECK_THAT(r.out, Catch::Contains("| game-fast | 2 |") && Catch::Contains("| serve-fast | 2 |"));

  // Records there are not played again: a second run only prints the table.
  const auto again = RunScript("WORLDS='serve-fast game-fast' HALF_SECONDS=1 PORT=" + port,
                               "run - " + out.string() + " Final Initial 2", dir.path());
  CHECK(again.status == 0);
  CHECK(again.err.find("game 1") == std::string::npos);
  CHECK(again.out == r.out);
}

TEST_CASE("fidelity-games refuses bad arguments naming them", "[app][scripts]") {
  test_support::TempDir dir("fidelity_games_bad");
  const auto odd = RunScript("", "run - " + dir.File("x") + " Final Initial 3", dir.path());
  CHECK(odd.status == 2);
  CHECK_THAT(odd.err, Catch::Contains("GAMES '3' must be an even number"));
  const auto world = RunScript("WORLDS=moon", "run - " + dir.File("x"), dir.path());
  CHECK(world.status == 2);
  CHECK_THAT(world.err, Catch::Contains("unknown world 'moon'"));
  const auto half = RunScript("HALF_SECONDS=long", "run - " + dir.File("x"), dir.path());
  CHECK(half.status == 2);
  CHECK_THAT(half.err, Catch::Contains("HALF_SECONDS 'long'"));
  const auto none = RunScript("", "table " + dir.File("empty"), dir.path());
  CHECK(none.status != 0);
}
