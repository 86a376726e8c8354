#include "reports/speed_report.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/text.h"
#include "reports/league_report.h"

namespace reports {
namespace {

using nlohmann::json;

double SpeedOf(const league::SpeedTrialRow& row) {
  return row.trial.plan.turn ? row.record->result.turn_rate_deg_s : row.record->result.speed_m_s;
}

bool Ok(const league::SpeedTrialRow& row) {
  return row.record && row.record->status == league::kSpeedStatusOk;
}

// The columns of Table 2, in the paper's order, then the two halves of sideways and turn.
const std::vector<std::string> kTable2Columns = {"forward", "backward", "sideways",
                                                 "left",    "right",    "turn"};

std::string Decimals(double value, int decimals) {
  return std::isfinite(value) ? fmt::format("{:.{}f}", value, decimals) : std::string("n/a");
}

// A standard error as the paper prints one: ".006" below 1.
std::string SeText(double value, int decimals) {
  std::string text = Decimals(value, decimals);
  if (text.rfind("0.", 0) == 0) text.erase(0, 1);
  return text;
}

std::string WalkLabel(const league::SpeedCampaign& c) { return c.config.walk; }

std::string CampaignNote(const CampaignSpeeds& s) {
  const auto& c = s.campaign.config;
  std::string text = fmt::format(
      "{} `{}` ({}, from `{}`): {} profile, {:g} s walking after {:g} s standing, seed {}, "
      "builds: {}",
      c.walk_kind, c.walk, c.walk_hash, c.walk_source, c.profile, c.seconds, c.stand_seconds,
      c.seed, s.builds.empty() ? std::string("none yet") : core::Join(s.builds, ", "));
  if (c.walk_kind == "agent") {
    std::vector<std::string> used;
    std::set<std::string> sets;
    for (const auto& d : s.directions) {
      used.push_back(fmt::format("{}: {}", d.direction, d.set_name));
      sets.insert(d.set_name);
    }
    if (sets.size() == 1 && c.switching == "single") {
      text += fmt::format("; it walks with its one set `{}`", *sets.begin());
    } else {
      text +=
          fmt::format("; its switching rule ({}) chose {}", c.switching, core::Join(used, ", "));
    }
    if (c.switching == "final")
      text += " (no ball on the field, so the positioning set does not engage)";
  }
  if (s.pending > 0) text += fmt::format("; {} trial(s) not played yet", s.pending);
  if (s.sideways && s.sideways->unpaired > 0) {
    text += fmt::format("; sideways leaves out {} left/right trial(s) without a partner",
                        s.sideways->unpaired);
  }
  return text + ".";
}

std::string AbortedNote(const std::vector<CampaignSpeeds>& campaigns) {
  std::vector<std::string> items;
  for (const auto& s : campaigns) {
    for (const auto& row : s.aborted) {
      items.push_back(fmt::format("{} {} trial {} (seed {}): {}", s.campaign.config.walk,
                                  row.trial.plan.direction, row.trial.plan.trial_index,
                                  row.trial.plan.seed, row.record->result.error));
    }
  }
  if (items.empty()) return {};
  return fmt::format(
      "Aborted trials (a physics failure ended them; final; not in the figures): {}: {}.",
      items.size(), core::Join(items, "; "));
}

std::vector<Table> DisplayTables(const std::vector<CampaignSpeeds>& campaigns) {
  bool any_turn = false;
  for (const auto& s : campaigns) any_turn |= s.Find("turn") != nullptr;
  Table t2;
  t2.title = "Directional walking speeds (Table 2)";
  t2.header = {"walk", "profile"};
  for (const auto& c : kTable2Columns) {
    if (c == "turn" && !any_turn) continue;
    t2.header.push_back(c == "turn" ? "turn (deg/s)" : c);
  }
  t2.left_columns = 2;
  for (const auto& s : campaigns) {
    std::vector<std::string> row{WalkLabel(s.campaign), s.campaign.config.profile};
    for (const auto& c : kTable2Columns) {
      if (c == "turn" && !any_turn) continue;
      const DirectionSpeed* d = c == "sideways" ? (s.sideways ? &*s.sideways : nullptr) : s.Find(c);
      row.push_back(d ? SpeedCell(*d) : "-");
    }
    t2.rows.push_back(std::move(row));
  }
  t2.notes.push_back(
      "Cell: mean speed in m/s (turn: deg/s) over the trials, (standard error), falls as trials "
      "in which the robot fell / trials. Speed = torso displacement along the direction after "
      "the walking time, from a complete stop, divided by that time; fallen trials keep their "
      "distance.");
  t2.notes.push_back(
      "Sideways = the mean of left and right: the mean of (left + right) / 2 over trial "
      "indices where both were played (they share the seed), with the standard error of those "
      "pair means; falls count left and right trials.");
  for (const auto& s : campaigns) t2.notes.push_back(CampaignNote(s));
  if (const std::string aborted = AbortedNote(campaigns); !aborted.empty())
    t2.notes.push_back(aborted);

  Table all;
  all.title = "All directions";
  all.header = {"walk", "profile", "direction", "deg",   "set",     "trials", "mean",
                "se",   "unit",    "drift m",   "falls", "aborted", "pending"};
  all.left_columns = 3;
  for (const auto& s : campaigns) {
    auto add = [&](const DirectionSpeed& d) {
      const int decimals = d.turn ? 1 : 3;
      all.rows.push_back({WalkLabel(s.campaign), s.campaign.config.profile, d.direction,
                          d.direction_deg ? fmt::format("{:g}", *d.direction_deg) : "", d.set_name,
                          fmt::format("{}", d.speed.n), Decimals(d.speed.mean, decimals),
                          SeText(d.speed.se, decimals), d.turn ? "deg/s" : "m/s",
                          Decimals(d.drift.mean, 3), fmt::format("{}/{}", d.falls, d.trials),
                          fmt::format("{}", d.aborted), fmt::format("{}", d.pending)});
    };
    for (const auto& d : s.directions) add(d);
    if (s.sideways) add(*s.sideways);
  }
  all.notes.push_back(
      "trials: the n of the mean (sideways: left/right pairs); drift: mean displacement across "
      "the direction, positive to its left.");
  return {t2, all};
}

std::string CsvNumber(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); }

Table CsvTable(const std::vector<CampaignSpeeds>& campaigns) {
  Table t;
  t.header = {
      "walk",          "walk_kind", "walk_hash", "profile", "seed",   "seconds", "direction",
      "direction_deg", "unit",      "set",       "n",       "mean",   "sd",      "se",
      "mean_drift_m",  "falls",     "trials",    "aborted", "pending"};
  for (const auto& s : campaigns) {
    const auto& c = s.campaign.config;
    auto add = [&](const DirectionSpeed& d) {
      t.rows.push_back({c.walk, c.walk_kind, c.walk_hash, c.profile, fmt::format("{}", c.seed),
                        fmt::format("{}", c.seconds), d.direction,
                        d.direction_deg ? fmt::format("{}", *d.direction_deg) : "",
                        d.turn ? "deg/s" : "m/s", d.set_name, fmt::format("{}", d.speed.n),
                        CsvNumber(d.speed.mean), CsvNumber(d.speed.sd), CsvNumber(d.speed.se),
                        CsvNumber(d.drift.mean), fmt::format("{}", d.falls),
                        fmt::format("{}", d.trials), fmt::format("{}", d.aborted),
                        fmt::format("{}", d.pending)});
    };
    for (const auto& d : s.directions) add(d);
    if (s.sideways) add(*s.sideways);
  }
  return t;
}

json DirectionJson(const DirectionSpeed& d) {
  json j = {{"direction", d.direction},
            {"direction_deg", d.direction_deg ? json(*d.direction_deg) : json(nullptr)},
            {"unit", d.turn ? "deg/s" : "m/s"},
            {"set", d.set_name},
            {"speed", SummaryJson(d.speed)},
            {"drift_m", SummaryJson(d.drift)},
            {"falls", d.falls},
            {"trials", d.trials},
            {"aborted", d.aborted},
            {"pending", d.pending}};
  if (!d.direction_deg) j["unpaired"] = d.unpaired;
  return j;
}

json ReportJson(const std::vector<CampaignSpeeds>& campaigns, const std::string& store_path) {
  json walks = json::array();
  for (const auto& s : campaigns) {
    const auto& c = s.campaign.config;
    json directions = json::array();
    for (const auto& d : s.directions) directions.push_back(DirectionJson(d));
    json aborted = json::array();
    for (const auto& row : s.aborted) {
      aborted.push_back({{"direction", row.trial.plan.direction},
                         {"trial_index", row.trial.plan.trial_index},
                         {"seed", row.trial.plan.seed},
                         {"error", row.record->result.error}});
    }
    walks.push_back({{"walk", c.walk},
                     {"walk_kind", c.walk_kind},
                     {"walk_hash", c.walk_hash},
                     {"walk_source", c.walk_source},
                     {"switching", c.switching.empty() ? json(nullptr) : json(c.switching)},
                     {"profile", c.profile},
                     {"seed", c.seed},
                     {"seconds", c.seconds},
                     {"stand_seconds", c.stand_seconds},
                     {"created_build", s.campaign.build},
                     {"created_utc", s.campaign.created_utc},
                     {"builds", s.builds},
                     {"directions", directions},
                     {"sideways", s.sideways ? DirectionJson(*s.sideways) : json(nullptr)},
                     {"aborted", aborted},
                     {"pending", s.pending}});
  }
  return {{"report", "speeds"}, {"store", store_path}, {"walks", walks}};
}

}  // namespace

const DirectionSpeed* CampaignSpeeds::Find(const std::string& name) const {
  for (const auto& d : directions)
    if (d.direction == name) return &d;
  return nullptr;
}

CampaignSpeeds ComputeCampaignSpeeds(const league::SpeedCampaign& campaign,
                                     const std::vector<league::SpeedTrialRow>& trials) {
  CampaignSpeeds out;
  out.campaign = campaign;
  std::vector<std::string> order;
  std::map<std::string, std::vector<const league::SpeedTrialRow*>> by_direction;
  std::set<std::string> builds;
  for (const auto& row : trials) {
    const std::string& name = row.trial.plan.direction;
    if (!by_direction.count(name)) order.push_back(name);
    by_direction[name].push_back(&row);
    if (row.record) builds.insert(row.record->build);
    if (!row.record) ++out.pending;
    if (row.record && row.record->status == league::kSpeedStatusAborted) out.aborted.push_back(row);
  }
  out.builds.assign(builds.begin(), builds.end());
  std::map<std::string, std::map<int, double>> speed_by_index;  // ok trials
  for (const auto& name : order) {
    const auto& rows = by_direction[name];
    DirectionSpeed d;
    d.direction = name;
    d.direction_deg = rows.front()->trial.plan.direction_deg;
    d.turn = rows.front()->trial.plan.turn;
    d.set_name = rows.front()->trial.plan.set_name;
    std::vector<double> speeds, drifts;
    for (const auto* row : rows) {
      if (!row->record) {
        ++d.pending;
      } else if (!Ok(*row)) {
        ++d.aborted;
      } else {
        speeds.push_back(SpeedOf(*row));
        drifts.push_back(row->record->result.drift_m);
        speed_by_index[name][row->trial.plan.trial_index] = SpeedOf(*row);
        d.falls += row->record->result.fell() ? 1 : 0;
        ++d.trials;
      }
    }
    d.speed = core::Summarize(speeds);
    d.drift = core::Summarize(drifts);
    out.directions.push_back(std::move(d));
  }

  const DirectionSpeed* left = out.Find("left");
  const DirectionSpeed* right = out.Find("right");
  if (left && right && !left->turn && !right->turn) {
    DirectionSpeed s;
    s.direction = "sideways";
    s.set_name = left->set_name == right->set_name ? left->set_name
                                                   : left->set_name + " / " + right->set_name;
    std::vector<double> l, r, dl, dr;
    std::map<int, double> drift_left, drift_right;
    for (const auto* row : by_direction["left"])
      if (Ok(*row)) drift_left[row->trial.plan.trial_index] = row->record->result.drift_m;
    for (const auto* row : by_direction["right"])
      if (Ok(*row)) drift_right[row->trial.plan.trial_index] = row->record->result.drift_m;
    const auto& sl = speed_by_index["left"];
    const auto& sr = speed_by_index["right"];
    for (const auto& [index, v] : sl) {
      const auto it = sr.find(index);
      if (it == sr.end()) {
        ++s.unpaired;
        continue;
      }
      l.push_back(v);
      r.push_back(it->second);
      dl.push_back(drift_left[index]);
      dr.push_back(drift_right[index]);
    }
    for (const auto& [index, v] : sr) s.unpaired += sl.count(index) ? 0 : 1;
    s.speed = core::Summarize(core::PairMeans(l, r));
    s.drift = core::Summarize(core::PairMeans(dl, dr));
    s.falls = left->falls + right->falls;
    s.trials = left->trials + right->trials;
    s.aborted = left->aborted + right->aborted;
    s.pending = left->pending + right->pending;
    out.sideways = std::move(s);
  }
  return out;
}

std::string SpeedCell(const DirectionSpeed& d) {
  const int decimals = d.turn ? 1 : 3;
  return fmt::format("{} ({}) {}/{}", Decimals(d.speed.mean, decimals),
                     SeText(d.speed.se, decimals), d.falls, d.trials);
}

std::string RenderSpeedReport(Format format, const std::vector<CampaignSpeeds>& campaigns,
                              const std::string& store_path) {
  if (format == Format::kJson) return ReportJson(campaigns, store_path).dump(2) + "\n";
  if (format == Format::kCsv) return RenderCsv(CsvTable(campaigns));
  return Render(format, DisplayTables(campaigns), fmt::format("holowalk speeds {}", store_path));
}

}  // namespace reports
