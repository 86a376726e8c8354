#include "league/game_record.h"

#include <cctype>

#include <fmt/format.h>

#include "core/error.h"

namespace league {
namespace {

using nlohmann::json;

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

std::optional<int> Goals(const json& score, const char* key) {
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
    r.score_left = Goals(score, "left");
    r.score_right = Goals(score, "right");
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
  if (asked.find('/') != std::string::npos || asked.ends_with(".toml")) return true;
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
