#pragma once
// Each subcommand lives in its own app/cmd_*.cpp and registers itself with a static
// `app::CommandRegistrar`, so adding a command touches no shared file:
//
//   namespace { void AddSpeed(CLI::App& root) { auto* cmd = root.add_subcommand("speed", ...); } }
//   static app::CommandRegistrar registrar(/*order=*/20, AddSpeed);
//
// Subcommands stay thin: they parse flags, call the libraries, print results on stdout and logs
// on stderr, and report failures by throwing core::Error (usage -> exit 2, runtime -> exit 1).

#include <CLI/CLI.hpp>

namespace app {

using AddCommand = void (*)(CLI::App& root);

struct CommandRegistrar {
  /// `order` sorts the commands in `holowalk --help`.
  CommandRegistrar(int order, AddCommand add);
};

/// Registers every subcommand on `root`.
void RegisterCommands(CLI::App& root);

/// Version string: "holowalk 0.1.0 (git abc123)".
const char* VersionString();

}  // namespace app
