#include "app/commands.h"

#include <algorithm>
#include <utility>
#include <vector>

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

}  // namespace app
