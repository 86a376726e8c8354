// The holowalk executable: thin subcommands that wire the libraries together.
// Exit status (core::ExitStatus): 0 success; 1 runtime failure (a failed run, a worker that
// failed its retries, an internal error); 2 usage error (a bad flag, file, key or value: the
// message names it, the value and what is accepted); 3 physics failure (the simulation blew
// up: deterministic for its seed). Results on stdout, logs on stderr.

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/commands.h"
#include "core/error.h"
#include "core/text.h"

namespace {

std::vector<std::string> SubcommandNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const auto* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    names.push_back(sub->get_name());
  }
  return names;
}

std::vector<std::string> OptionNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const auto* option : app.get_options()) {
    for (const auto& long_name : option->get_lnames()) names.push_back("--" + long_name);
  }
  return names;
}

// The deepest subcommand the user selected, to suggest among its options and subcommands.
const CLI::App* ActiveCommand(const CLI::App& root) {
  const CLI::App* current = &root;
  while (true) {
    const auto selected = current->get_subcommands();
    if (selected.empty()) return current;
    current = selected.back();
  }
}

std::string Suggestion(const CLI::App& root, const std::vector<std::string>& extras) {
  if (extras.empty()) return {};
  const CLI::App* active = ActiveCommand(root);
  const std::string& word = extras.front();
  if (word.rfind("-", 0) == 0) return core::DidYouMean(word, OptionNames(*active));
  return core::DidYouMean(word, SubcommandNames(*active));
}

}  // namespace

// `holowalk gmae --help`: CLI11 answers the help flag before it sees the unknown subcommand;
// the first word that is not an option must name a subcommand, whatever follows it.
std::optional<std::string> UnknownFirstSubcommand(const CLI::App& root, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return std::nullopt;
  const std::string word = argv[1];
  const auto names = SubcommandNames(root);
  if (std::find(names.begin(), names.end(), word) != names.end()) return std::nullopt;
  return fmt::format("holowalk: unknown subcommand `{}`{}\nRun `holowalk --help` for the options.\n",
                     word, core::DidYouMean(word, names));
}

int main(int argc, char** argv) {
  CLI::App root{"holowalk: compare learned humanoid walks in 9 vs 9 simulated soccer", "holowalk"};
  root.set_version_flag("--version", std::string(app::VersionString()));
  root.require_subcommand(1);
  root.fallthrough(false);
  app::RegisterCommands(root);
  if (const auto unknown = UnknownFirstSubcommand(root, argc, argv)) {
    fmt::print(stderr, "{}", *unknown);
    return 2;
  }

  try {
    root.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    return root.exit(CLI::CallForHelp());
  } catch (const CLI::CallForAllHelp&) {
    return root.exit(CLI::CallForAllHelp());
  } catch (const CLI::CallForVersion&) {
    fmt::print("{}\n", app::VersionString());
    return 0;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return root.exit(e);
    const CLI::App* active = ActiveCommand(root);
    const std::vector<std::string> extras = active->remaining();
    const std::string where =
        active == &root ? std::string("holowalk") : "holowalk " + active->get_name();
    if (!extras.empty() && extras.front().rfind("-", 0) != 0) {
      fmt::print(stderr, "holowalk: unknown {} `{}`{}\n",
                 active->get_subcommands({}).empty() && active != &root ? "argument" : "subcommand",
                 extras.front(), Suggestion(root, extras));
    } else if (!extras.empty()) {
      fmt::print(stderr, "holowalk: unknown option `{}` for `{}`{}\n", extras.front(), where,
                 Suggestion(root, extras));
    } else {
      fmt::print(stderr, "holowalk: {}\n", e.what());
    }
    fmt::print(stderr, "Run `{} --help` for the options.\n", where);
    return 2;
  } catch (const core::Error& e) {
    fmt::print(stderr, "holowalk: {}\n", e.what());
    return core::ExitStatus(e.kind());
  } catch (const std::exception& e) {
    std::string command_line;
    for (int i = 0; i < argc; ++i) command_line += std::string(i ? " " : "") + argv[i];
    fmt::print(stderr, "holowalk: internal error, please report: {}\n  command: {}\n", e.what(),
               command_line);
    return 1;
  }
  return 0;
}
