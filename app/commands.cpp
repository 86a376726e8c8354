#include "app/commands.h"

#include <algorithm>
#include <filesystem>
#include <system_error>
#include <utility>
#include <vector>

#include "core/error.h"

namespace app {

namespace {
std::vector<std::pair<int, AddCommand>>& Registry() {
  static std::vector<std::pair<int, AddCommand>> registry;
  return registry;
}
}  // namespace

CommandRegistrar::CommandRegistrar(int order, AddCommand add) { Registry().emplace_back(order, add); }

void RegisterCommands(CLI::App& root) {
  auto commands = Registry();
  std::stable_sort(commands.begin(), commands.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [order, add] : commands) add(root);
}

std::string SelfExecutable() {
  std::error_code ec;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec)
    throw core::RuntimeError("cannot find this executable through /proc/self/exe: {}",
                             ec.message());
  return path.string();
}

}  // namespace app
