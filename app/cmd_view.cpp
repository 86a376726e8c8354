// holowalk view FILE [--out page.html]: the replay viewer page (reports/replay_page.h), one
// self-contained HTML file that needs no network. The replay is checked first: a bad file
// (truncated, another format or version, damaged) is a usage error naming what is wrong.

#include <cstdio>
#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "app/commands.h"
#include "core/error.h"
#include "referee/replay.h"
#include "reports/replay_page.h"

namespace app {
namespace {

struct ViewOptions {
  std::string file;
  std::string out;
};

void RunView(const ViewOptions& o) {
  const std::vector<uint8_t> bytes = referee::ReadReplayBytes(o.file);
  const referee::Replay replay = referee::DecodeReplay(bytes, o.file);
  std::string out = o.out;
  if (out.empty()) out = std::filesystem::path(o.file).replace_extension(".html").string();
  if (out == o.file) throw core::UsageError("--out {} would overwrite the replay", out);
  const std::string page =
      reports::ReplayViewerPage(bytes, std::filesystem::path(o.file).filename().string());
  const std::string tmp = out + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw core::UsageError("--out {}: cannot be written", out);
  const bool ok = std::fwrite(page.data(), 1, page.size(), f) == page.size();
  if (std::fclose(f) != 0 || !ok) throw core::RuntimeError("--out {}: writing failed", out);
  std::filesystem::rename(tmp, out);
  fmt::print(stderr, "view: {} ({} frames, {:.1f} s, {} robots, {} events; page {:.2f} MB)\n", out,
             replay.frames.size(),
             replay.frames.empty() ? 0.0 : replay.frames.back().time_s - replay.frames.front().time_s,
             replay.robots.size(), replay.events.size(), static_cast<double>(page.size()) / 1e6);
  fmt::print("{}\n", out);
}

void AddView(CLI::App& root) {
  static ViewOptions options;
  auto* cmd = root.add_subcommand(
      "view", "Write the viewer page of a replay: one HTML file that works with no network");
  cmd->add_option("file", options.file, "Replay file (holowalk game --replay FILE)")->required();
  cmd->add_option("--out", options.out, "Page to write (default: FILE with .html)");
  cmd->callback([] { RunView(options); });
}

}  // namespace

static CommandRegistrar registrar(/*order=*/56, AddView);

}  // namespace app
