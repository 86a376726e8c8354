#include "league/game_record.h"

#include <cctype>
#include <map>
#include <vector>

#include <fmt/format.h>

#include "core/error.h"
#include "params/lookup.h"

namespace league {
namespace {

using nlohmann::json;
using Json = nlohmann::ordered_json;

const char* SideName(agent::Side side) { return side == agent::Side::kLeft ? "left" : "right"; }

RecordSide SideOf(const params::AgentDefinition& def) {
  RecordSide side{def.name, def.agent_hash, Json::object()};
  for (const auto& s : def.sets)
    side.set_hashes[std::string(agent::behavior::SetRoleName(s.role))] = s.set.content_hash;
  return side;
}

Json CountsJson(const std::map<std::string, int>& counts) {
  Json out = Json::object();
  for (const auto& [k, v] : counts) out[k] = v;
  return out;
}

Json GoalsJson(const std::vector<referee::GoalRecord>& goals) {
  Json out = Json::array();
  for (const auto& g : goals) {
    Json scorer = nullptr;
    bool own_goal = false;
    if (g.last_toucher) {
      scorer = g.last_toucher->unum;
      own_goal = g.last_toucher->side != g.side;
    }
    out.push_back(Json{{"time_s", g.game_time_s}, {"side", SideName(g.side)},
                       {"scorer_unum", scorer}, {"own_goal", own_goal}});
  }
  return out;
}

Json TelemetryJson(const referee::GameResult& r) {
  const referee::GameTelemetry& t = r.telemetry;
  const auto& L = t.teams[0];
  const auto& R = t.teams[1];
  const double possession = L.possession_s + R.possession_s;
  const double loop = t.loop_s > 0 ? t.loop_s : 1.0;
  return Json{
      {"game_time_s", r.game_time_s},
      {"falls", {{"left", L.falls}, {"right", R.falls}}},
      {"falls_near_robot", {{"left", L.falls_near_robot}, {"right", R.falls_near_robot}}},
      {"falls_near_ball", {{"left", L.falls_near_ball}, {"right", R.falls_near_ball}}},
      {"time_fallen_s", {{"left", L.time_fallen_s}, {"right", R.time_fallen_s}}},
      {"possession_share",
       {{"left", possession > 0 ? L.possession_s / possession : 0.0},
        {"right", possession > 0 ? R.possession_s / possession : 0.0}}},
      {"restarts", CountsJson(t.rules.restarts)},
      {"goals", GoalsJson(t.goals)},
      {"referee_actions",
       {{"offences", CountsJson(t.rules.offences)},
        {"moves", CountsJson(t.rules.moves)},
        {"drop_balls", t.rules.drop_balls},
        {"ball_placements", t.rules.ball_placements}}},
      {"time_share",
       {{"physics", t.physics_s / loop}, {"agents", t.agents_s / loop}, {"rules", t.rules_s / loop}}},
      {"world_hash", fmt::format("{:016x}", r.world_hash)},
      {"result_hash", fmt::format("{:016x}", r.result_hash)},
  };
}

Json SideJson(const RecordSide& side) {
  return Json{{"agent", side.agent}, {"agent_hash", side.agent_hash}, {"set_hashes", side.set_hashes}};
}

Json Goals(const std::optional<int>& goals) { return goals ? Json(*goals) : Json(nullptr); }

[[noreturn]] void Bad(const std::string& what) {
  throw core::Error(core::ErrorKind::kInfrastructure, "invalid game record: " + what);
}

const json& Member(const json& object, const char* key, const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end()) Bad(fmt::format("`{}{}` is missing", where, key));
  return *it;
}

std::string String(const json& object, const char* key, const std::string& where = "") {
  const json& v = Member(object, key, where);
  if (!v.is_string()) Bad(fmt::format("`{}{}` = {} is not a string", where, key, v.dump()));
  return v.get<std::string>();
}

double Number(const json& object, const char* key, const std::string& where = "") {
  const json& v = Member(object, key, where);
  if (!v.is_number()) Bad(fmt::format("`{}{}` = {} is not a number", where, key, v.dump()));
  return v.get<double>();
}

std::optional<int> ReadGoals(const json& score, const char* key) {
  const auto it = score.find(key);
  if (it == score.end() || it->is_null()) return std::nullopt;
  if (!it->is_number_integer() || it->get<std::int64_t>() < 0 || it->get<std::int64_t>() > 1000)
    Bad(fmt::format("`score.{}` = {} is not a goal count", key, it->dump()));
  return static_cast<int>(it->get<std::int64_t>());
}

RecordSide Side(const json& root, const char* key) {
  const json& side = Member(root, key, "");
  if (!side.is_object()) Bad(fmt::format("`{}` is not an object", key));
  const std::string where = std::string(key) + ".";
  RecordSide out;
  out.agent = String(side, "agent", where);
  out.agent_hash = String(side, "agent_hash", where);
  if (const auto it = side.find("set_hashes"); it != side.end()) {
    if (!it->is_object()) Bad(fmt::format("`{}set_hashes` is not an object", where));
    out.set_hashes = *it;
  }
  return out;
}

}  // namespace

GameRecord MakeGameRecord(const referee::GameResult& result, const params::AgentDefinition& left,
                          const params::AgentDefinition& right, const GameAsked& asked) {
  GameRecord r;
  r.format = kGameRecordFormat;
  r.status = result.aborted ? "aborted" : "ok";
  if (result.aborted) r.error = result.error;
  r.left = SideOf(left);
  r.right = SideOf(right);
  r.seed = asked.seed;
  r.half_seconds = asked.half_seconds;
  r.profile = asked.profile;
  r.build = asked.build;
  r.score_left = result.score_left;
  r.score_right = result.score_right;
  r.wall_s = result.wall_s;
  r.simulated_s = result.simulated_s;
  r.real_time_factor = result.wall_s > 0 ? result.simulated_s / result.wall_s : 0.0;
  r.telemetry = TelemetryJson(result);
  return r;
}

std::string FormatGameRecord(const GameRecord& record) {
  Json out;
  out["format"] = record.format;
  out["status"] = record.status;
  out["error"] = record.error ? Json(*record.error) : Json(nullptr);
  out["left"] = SideJson(record.left);
  out["right"] = SideJson(record.right);
  out["seed"] = record.seed;
  out["half_seconds"] = record.half_seconds;
  out["profile"] = record.profile;
  out["build"] = record.build;
  out["score"] = {{"left", Goals(record.score_left)}, {"right", Goals(record.score_right)}};
  out["wall_s"] = record.wall_s;
  out["simulated_s"] = record.simulated_s;
  out["real_time_factor"] = record.real_time_factor;
  out["telemetry"] = record.telemetry;
  return out.dump();
}

GameRecord ParseGameRecord(std::string_view text) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    std::string head(text.substr(0, 80));
    Bad(fmt::format("not JSON ({}); the output began: \"{}\"", e.what(), head));
  }
  if (!root.is_object()) Bad("not a JSON object");
  GameRecord r;
  r.format = String(root, "format");
  if (r.format != kGameRecordFormat) {
    Bad(fmt::format("format \"{}\" is not one this league reads; accepted: \"{}\"", r.format,
                    kGameRecordFormat));
  }
  r.status = String(root, "status");
  if (r.status != "ok" && r.status != "aborted")
    Bad(fmt::format("`status` = \"{}\"; accepted: \"ok\", \"aborted\"", r.status));
  if (const auto it = root.find("error"); it != root.end() && !it->is_null()) {
    if (!it->is_string()) Bad("`error` is neither null nor a string");
    r.error = it->get<std::string>();
  }
  r.left = Side(root, "left");
  r.right = Side(root, "right");
  const json& seed = Member(root, "seed", "");
  if (!seed.is_number_unsigned() && !(seed.is_number_integer() && seed.get<std::int64_t>() >= 0))
    Bad(fmt::format("`seed` = {} is not a non-negative integer", seed.dump()));
  r.seed = seed.get<std::uint64_t>();
  r.half_seconds = Number(root, "half_seconds");
  r.profile = String(root, "profile");
  r.build = String(root, "build");
  const json& score = Member(root, "score", "");
  if (!score.is_object() && !(score.is_null() && r.status == "aborted"))
    Bad("`score` is not an object");
  if (score.is_object()) {
    r.score_left = ReadGoals(score, "left");
    r.score_right = ReadGoals(score, "right");
  }
  if (r.status == "ok" && (!r.score_left || !r.score_right))
    Bad("a finished game (`status` = \"ok\") has no `score.left` and `score.right`");
  r.wall_s = Number(root, "wall_s");
  r.simulated_s = Number(root, "simulated_s");
  r.real_time_factor = Number(root, "real_time_factor");
  if (const auto it = root.find("telemetry"); it != root.end()) {
    if (!it->is_object() && !it->is_null()) Bad("`telemetry` is not an object");
    if (it->is_object()) r.telemetry = *it;
  }
  return r;
}

namespace {

// The worker reports an agent's own name: the league's name for it may differ in case (agent
// names are looked up case-insensitively) or be a path to its file.
bool SameAgent(const std::string& reported, const std::string& asked) {
  if (params::LooksLikePath(asked)) return true;
  if (reported.size() != asked.size()) return false;
  for (std::size_t i = 0; i < asked.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(reported[i])) !=
        std::tolower(static_cast<unsigned char>(asked[i])))
      return false;
  }
  return true;
}

}  // namespace

std::string RecordMismatch(const GameRecord& record, const std::string& left,
                           const std::string& right, std::uint64_t seed, double half_seconds,
                           const std::string& profile) {
  if (!SameAgent(record.left.agent, left))
    return fmt::format("left agent is \"{}\", asked for \"{}\"", record.left.agent, left);
  if (!SameAgent(record.right.agent, right))
    return fmt::format("right agent is \"{}\", asked for \"{}\"", record.right.agent, right);
  if (record.seed != seed) return fmt::format("seed is {}, asked for {}", record.seed, seed);
  if (record.half_seconds != half_seconds)
    return fmt::format("half_seconds is {}, asked for {}", record.half_seconds, half_seconds);
  if (record.profile != profile)
    return fmt::format("profile is \"{}\", asked for \"{}\"", record.profile, profile);
  return {};
}

}  // namespace league
