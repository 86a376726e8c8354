// holowalk report cross|record|games: tables from a league store (DESIGN 6.5, 9).

#include <iostream>
#include <memory>
#include <string>

#include "app/commands.h"
#include "league/store.h"
#include "reports/league_report.h"
#include "reports/table.h"

namespace app {
namespace {

struct ReportOptions {
  std::string kind;
  std::string db = "holowalk.db";
  std::string format = "text";
};

void RunReport(const ReportOptions& o) {
  const reports::ReportKind kind = reports::ParseReportKind(o.kind);
  const reports::Format format = reports::ParseFormat(o.format);
  league::LeagueStore store = league::LeagueStore::Open(o.db, /*read_only=*/true);
  std::cout << reports::RenderLeagueReport(kind, format, store.Info(), store.Games());
}

void AddReport(CLI::App& root) {
  auto options = std::make_shared<ReportOptions>();
  auto* cmd = root.add_subcommand("report", "Tables from a store: cross, record, games");
  cmd->add_option("KIND", options->kind,
                  "cross (Table 3: mean goal difference, row minus column), record (wins, "
                  "losses, ties, goals, points), games (raw)")
      ->required();
  cmd->add_option("--db", options->db, "Store to read")->capture_default_str();
  cmd->add_option("--format", options->format, "text|markdown|csv|latex|html|json")->capture_default_str();
  cmd->callback([options] { RunReport(*options); });
}

CommandRegistrar registrar(50, AddReport);

}  // namespace
}  // namespace app
