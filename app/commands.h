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

#include <string>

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

/// The absolute path of the running holowalk executable (through /proc/self/exe), for commands
/// that start copies of it as worker processes. Resolve it once, when the job starts, so a binary
/// rebuilt mid-run is noticed by the task hash checks rather than silently mixed in. Throws
/// core::RuntimeError where /proc/self/exe cannot be read.
std::string SelfExecutable();

}  // namespace app
