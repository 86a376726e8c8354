#include "league/config.h"

#include "league/limits.h"
#include "referee/limits.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "core/error.h"
#include "core/problems.h"
#include "core/text.h"

namespace league {
namespace {

const std::vector<std::string> kFormats = {kFormatRoundRobin, kFormatGauntlet};
const std::vector<std::string> kProfiles = {"fast", "faithful"};

// Origin of a key for messages: "leagues/x.toml:4" or "--seed".
std::string Origin(const core::Document& doc, const std::string& key) {
  const core::DocumentEntry* entry = doc.Find(key);
  return entry ? entry->origin : doc.source();
}

std::string Quoted(const std::vector<std::string>& items) {
  std::vector<std::string> quoted;
  for (const auto& item : items) quoted.push_back(fmt::format("\"{}\"", item));
  return core::Join(quoted, ", ");
}

// A string key that must be one of `accepted`.
std::string Choice(const core::Document& doc, const std::string& key,
                   const std::vector<std::string>& accepted, std::vector<std::string>& problems) {
  const std::string value = doc.GetString(key);
  if (std::find(accepted.begin(), accepted.end(), value) == accepted.end()) {
    problems.push_back(fmt::format("{}: `{}` = \"{}\" is not accepted; accepted: {}{}",
                                   Origin(doc, key), key, value, Quoted(accepted),
                                   core::DidYouMean(value, accepted)));
  }
  return value;
}

// An integer key within [lo, hi].
std::int64_t Integer(const core::Document& doc, const std::string& key, std::int64_t lo,
                     std::int64_t hi, std::string_view what, std::vector<std::string>& problems) {
  const std::int64_t value = doc.GetInt(key);
  if (value < lo || value > hi) {
    problems.push_back(fmt::format("{}: `{}` = {} is outside [{}, {}]; {}", Origin(doc, key), key,
                                   value, lo, hi, what));
  }
  return value;
}

double Ranged(const core::Document& doc, const std::string& key, const core::Range& range,
              std::vector<std::string>& problems) {
  const double value = doc.GetDouble(key);
  if (auto p = core::RangeProblem(fmt::format("`{}`", key), value, range))
    problems.push_back(fmt::format("{}: {}", Origin(doc, key), *p));
  return value;
}

bool ValidAgentName(const std::string& name) {
  if (name.empty()) return false;
  return std::none_of(name.begin(), name.end(), [](char c) {
    return static_cast<unsigned char>(c) <= ' ' || c == '"' || c == '\\' || c == 0x7f;
  });
}

}  // namespace

std::vector<std::string> LeagueConfigKeys() {
  std::vector<std::string> keys = {
      "name",    "agents", "format",    "challenger", "games_per_pairing", "half_seconds",
      "profile", "seed",   "self_play", "jobs",       "game_deadline_s",   "retries",
      "worker"};
  for (auto& key : SprtKeys()) keys.push_back(std::move(key));
  return keys;
}

std::vector<std::string> CheckLeagueConfig(const LeagueConfig& c) {
  std::vector<std::string> problems;
  if (c.name.empty()) problems.push_back("`name` is empty; give the league a name");
  if (c.agents.size() < 2 && !(c.self_play && c.agents.size() == 1)) {
    problems.push_back(fmt::format(
        "`agents` lists {} agent(s); a league needs at least 2 (or 1 with self_play = true)",
        c.agents.size()));
  }
  std::set<std::string> seen;
  for (const auto& agent : c.agents) {
    if (!ValidAgentName(agent)) {
      problems.push_back(fmt::format(
          "`agents` entry \"{}\" is not accepted; names are non-empty, without spaces or quotes",
          agent));
    } else if (!seen.insert(agent).second) {
      problems.push_back(fmt::format("`agents` lists \"{}\" twice; each agent once", agent));
    }
  }
  if (std::find(kFormats.begin(), kFormats.end(), c.format) == kFormats.end()) {
    problems.push_back(fmt::format("`format` = \"{}\" is not accepted; accepted: {}", c.format,
                                   Quoted(kFormats)));
  }
  if (c.format == kFormatGauntlet &&
      std::find(c.agents.begin(), c.agents.end(), c.challenger) == c.agents.end()) {
    problems.push_back(fmt::format(
        "`challenger` = \"{}\" is not one of `agents` ({}); a gauntlet plays it against the others{}",
        c.challenger, Quoted(c.agents), core::DidYouMean(c.challenger, c.agents)));
  }
  if (c.format != kFormatGauntlet && !c.challenger.empty()) {
    problems.push_back(fmt::format(
        "`challenger` = \"{}\" is set but `format` = \"{}\"; only a gauntlet has a challenger",
        c.challenger, c.format));
  }
  if (c.games_per_pairing < 2 || c.games_per_pairing % 2 != 0) {
    problems.push_back(fmt::format(
        "`games_per_pairing` = {} is not accepted; an even number >= 2 (games come in pairs that "
        "swap sides and share a seed)",
        c.games_per_pairing));
  }
  const auto in_range = [&](const char* key, double value, const core::Range& range) {
    if (auto p = core::RangeProblem(fmt::format("`{}`", key), value, range)) problems.push_back(*p);
  };
  in_range("half_seconds", c.half_seconds, referee::kHalfSecondsRange);
  if (std::find(kProfiles.begin(), kProfiles.end(), c.profile) == kProfiles.end()) {
    problems.push_back(fmt::format("`profile` = \"{}\" is not accepted; accepted: {}", c.profile,
                                   Quoted(kProfiles)));
  }
  in_range("jobs", c.jobs, kJobsRange);
  in_range("game_deadline_s", c.game_deadline_s, kGameDeadlineSecondsRange);
  in_range("retries", c.retries, kRetriesRange);
  return problems;
}

LeagueConfig LoadLeagueConfig(const core::Document& doc) {
  LeagueConfig c;
  std::vector<std::string> problems;
  // Collects a key's problem instead of stopping at the first one.
  const auto attempt = core::ProblemCollector(problems);
  attempt([&] { c.name = doc.GetString("name"); });
  attempt([&] { c.agents = doc.GetStringList("agents"); });
  attempt([&] { c.format = Choice(doc, "format", kFormats, problems); });
  attempt([&] {
    if (doc.Has("challenger")) c.challenger = doc.GetString("challenger");
  });
  attempt([&] {
    c.games_per_pairing = static_cast<int>(
        Integer(doc, "games_per_pairing", 2, 1000000, "an even number of games per pairing", problems));
    if (c.games_per_pairing >= 2 && c.games_per_pairing % 2 != 0) {
      problems.push_back(fmt::format(
          "{}: `games_per_pairing` = {} is odd; an even number is accepted (games come in pairs "
          "that swap sides and share a seed)",
          Origin(doc, "games_per_pairing"), c.games_per_pairing));
    }
  });
  attempt([&] {
    c.half_seconds = Ranged(doc, "half_seconds", referee::kHalfSecondsRange, problems);
  });
  attempt([&] { c.profile = Choice(doc, "profile", kProfiles, problems); });
  attempt([&] {
    c.seed = static_cast<std::uint64_t>(
        Integer(doc, "seed", 0, INT64_MAX, "a non-negative integer", problems));
  });
  attempt([&] {
    if (doc.Has("self_play")) c.self_play = doc.GetBool("self_play");
  });
  attempt([&] {
    if (doc.Has("jobs"))
      c.jobs = static_cast<int>(Integer(doc, "jobs", 0, 4096, "0 (one per core) or a count", problems));
  });
  attempt([&] {
    if (doc.Has("game_deadline_s"))
      c.game_deadline_s = Ranged(doc, "game_deadline_s", kGameDeadlineSecondsRange, problems);
  });
  attempt([&] {
    if (doc.Has("retries"))
      c.retries = static_cast<int>(Integer(doc, "retries", 0, 100, "0 or more extra attempts", problems));
  });
  attempt([&] {
    if (doc.Has("worker")) c.worker = doc.GetString("worker");
  });
  attempt([&] { c.sprt = LoadSprtSettings(doc); });
  for (const auto& key : doc.Keys()) {
    if (doc.Find(key)->consumed) continue;
    problems.push_back(fmt::format("{}: unknown key `{}`{}; accepted keys: {}", Origin(doc, key),
                                   key, core::DidYouMean(key, LeagueConfigKeys()),
                                   core::Join(LeagueConfigKeys(), ", ")));
  }
  if (problems.empty()) {
    // Cross-key checks (each key alone was fine): name the first key a message mentions.
    for (const auto& p : CheckLeagueConfig(c)) {
      std::string key = "name";
      if (const auto a = p.find('`'); a != std::string::npos) {
        if (const auto b = p.find('`', a + 1); b != std::string::npos) key = p.substr(a + 1, b - a - 1);
      }
      problems.push_back(fmt::format("{}: {}", Origin(doc, key), p));
    }
  }
  if (!problems.empty()) core::detail::ThrowProblems(doc.source(), problems);
  return c;
}

LeagueConfig LoadLeagueConfigFile(const std::string& path) {
  return LoadLeagueConfig(core::Document::LoadToml(path));
}

std::string SaveLeagueConfig(const LeagueConfig& c) {
  std::string out;
  out += fmt::format("name = \"{}\"\n", c.name);
  out += fmt::format("agents = [{}]\n", Quoted(c.agents));
  out += fmt::format("format = \"{}\"\n", c.format);
  if (!c.challenger.empty()) out += fmt::format("challenger = \"{}\"\n", c.challenger);
  out += fmt::format("games_per_pairing = {}\n", c.games_per_pairing);
  out += fmt::format("half_seconds = {}\n", core::FormatValue(core::FieldValue(c.half_seconds)));
  out += fmt::format("profile = \"{}\"\n", c.profile);
  out += fmt::format("seed = {}\n", c.seed);
  out += fmt::format("self_play = {}\n", c.self_play ? "true" : "false");
  out += fmt::format("jobs = {}\n", c.jobs);
  out += fmt::format("game_deadline_s = {}\n",
                     core::FormatValue(core::FieldValue(c.game_deadline_s)));
  out += fmt::format("retries = {}\n", c.retries);
  out += fmt::format("worker = \"{}\"\n", c.worker);
  out += SaveSprtSettings(c.sprt);
  return out;
}

}  // namespace league
