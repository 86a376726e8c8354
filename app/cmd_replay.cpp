// holowalk replay --db STORE --game ID --out FILE: plays a stored league game again from its
// seed (games are deterministic) and writes its replay, after checking that it is the same game:
// the build, both agents' hashes and every set hash must match what the store recorded before it
// plays, and the world and result hashes after. Any difference is refused, naming it, and no
// replay is written. --any-build plays under another build and still checks every hash.

#include <cstdio>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/replay_support.h"
#include "core/error.h"
#include "league/store.h"
#include "params/agent_def.h"
#include "referee/game.h"

namespace app {
namespace {

using Json = nlohmann::ordered_json;

struct ReplayCommandOptions {
  std::string db;
  int64_t game = 0;
  bool any_build = false;
  ReplayOutput out;
};

Json ParseStored(const std::string& text, const std::string& what, int64_t game) {
  try {
    return Json::parse(text.empty() ? "{}" : text);
  } catch (const std::exception& e) {
    throw core::UsageError("game {}: its stored {} is not JSON ({})", game, what, e.what());
  }
}

// Differences between the stored agent and the one this tree loads.
void CompareAgent(const char* side, const params::AgentDefinition& def, const std::string& hash,
                  const Json& set_hashes, std::vector<std::string>& diffs) {
  if (def.agent_hash != hash)
    diffs.push_back(fmt::format("{} agent {}: hash {} now, {} stored", side, def.name,
                                def.agent_hash, hash));
  const Json now = AgentInfo(def)["set_hashes"];
  for (const auto& [role, stored] : set_hashes.items())
    if (!now.contains(role))
      diffs.push_back(fmt::format("{} agent {}: no `{}` set now (stored {})", side, def.name, role,
                                  stored.dump()));
    else if (now[role] != stored)
      diffs.push_back(fmt::format("{} agent {}: set `{}` hash {} now, {} stored", side, def.name,
                                  role, now[role].get<std::string>(), stored.dump()));
  for (const auto& [role, value] : now.items())
    if (!set_hashes.contains(role))
      diffs.push_back(fmt::format("{} agent {}: set `{}` ({}) was not in the stored game", side,
                                  def.name, role, value.get<std::string>()));
}

[[noreturn]] void Refuse(int64_t game, const std::vector<std::string>& diffs) {
  std::string text = fmt::format("game {} cannot be replayed faithfully:", game);
  for (const auto& d : diffs) text += "\n  " + d;
  throw core::UsageError("{}", text);
}

void RunReplay(const ReplayCommandOptions& o) {
  if (o.out.path.empty()) throw core::UsageError("--out is required");
  CheckReplayOutput(o.out);
  league::LeagueStore store = league::LeagueStore::Open(o.db, /*read_only=*/true);
  const league::LeagueInfo info = store.Info();
  std::optional<league::GameRow> row;
  for (auto& g : store.Games())
    if (g.game.game_id == o.game) row = std::move(g);
  if (!row) throw core::UsageError("--game {}: store {} schedules no such game", o.game, o.db);
  if (!row->result || row->result->status == league::kStatusFailed)
    throw core::UsageError("--game {}: store {} has no result for it (status {}); only played games "
                           "can be replayed", o.game, o.db,
                           row->result ? row->result->status : std::string("not played"));
  const league::GameResult& stored = *row->result;
  const Json telemetry = ParseStored(stored.telemetry, "telemetry", o.game);

  std::vector<std::string> diffs;
  if (stored.build != VersionString() && !o.any_build)
    diffs.push_back(fmt::format("build: `{}` now, `{}` stored (--any-build plays anyway and still "
                                "checks every hash)", VersionString(), stored.build));
  const params::AgentDefinition left = params::LoadAgentDefinition(row->game.left);
  const params::AgentDefinition right = params::LoadAgentDefinition(row->game.right);
  CompareAgent("left", left, stored.left_hash, ParseStored(stored.left_set_hashes, "left set hashes", o.game), diffs);
  CompareAgent("right", right, stored.right_hash, ParseStored(stored.right_set_hashes, "right set hashes", o.game), diffs);
  if (!diffs.empty()) Refuse(o.game, diffs);

  referee::GameConfig config;
  config.profile = referee::ProfileByName(info.config.profile);
  config.seed = row->game.seed;
  config.half_seconds = info.config.half_seconds;
  fmt::print(stderr, "replay: game {} ({} vs {}, seed {}, {}, 2 x {:g} s) playing again...\n",
             o.game, left.name, right.name, config.seed, info.config.profile, config.half_seconds);
  RecordedGame game = PlayGame(left, right, config, o.out.hz);
  const referee::GameResult& r = game.result;
  const std::string world_hash = fmt::format("{:016x}", r.world_hash);
  const std::string result_hash = fmt::format("{:016x}", r.result_hash);
  if (telemetry.value("world_hash", "") != world_hash)
    diffs.push_back(fmt::format("world hash: {} now, {} stored", world_hash,
                                telemetry.value("world_hash", "(none)")));
  if (telemetry.value("result_hash", "") != result_hash)
    diffs.push_back(fmt::format("result hash: {} now, {} stored", result_hash,
                                telemetry.value("result_hash", "(none)")));
  if (stored.score_left && (*stored.score_left != r.score_left || *stored.score_right != r.score_right))
    diffs.push_back(fmt::format("score: {}:{} now, {}:{} stored", r.score_left, r.score_right,
                                *stored.score_left, stored.score_right.value_or(-1)));
  if (!diffs.empty()) Refuse(o.game, diffs);
  game.replay.info["league"] = {{"store", o.db}, {"game_id", o.game}, {"league", info.config.name},
                                {"stored_build", stored.build}};
  WriteReplayOutput(o.out, game.replay);
  fmt::print(stderr, "replay: game {} {} {} - {} {}: world and result hashes match the store\n",
             o.game, left.name, r.score_left, r.score_right, right.name);
}

void AddReplay(CLI::App& root) {
  static ReplayCommandOptions options;
  auto* cmd = root.add_subcommand(
      "replay", "Play a stored league game again from its seed and write its replay");
  cmd->add_option("--db", options.db, "League store (holowalk league run --db)")->required();
  cmd->add_option("--game", options.game, "Game id (holowalk report games --db STORE)")->required();
  cmd->add_option("--out", options.out.path, "Replay file to write")->required();
  cmd->add_flag("--any-build", options.any_build,
                "Play under a build other than the stored game's (hashes are still checked)");
  AddReplayFlags(cmd, options.out, /*formats=*/true);
  cmd->callback([] { RunReplay(options); });
}

}  // namespace

static CommandRegistrar registrar(/*order=*/55, AddReplay);

}  // namespace app
