#pragma once
// Each subcommand registers itself on the root CLI11 app. Subcommands stay thin: they parse
// flags, load files through the libraries and print results (stdout) and logs (stderr).

#include <CLI/CLI.hpp>

namespace app {

/// Registers every subcommand on `root`.
void RegisterCommands(CLI::App& root);

/// Version string: "holowalk 0.1.0 (git abc123)".
const char* VersionString();

}  // namespace app
