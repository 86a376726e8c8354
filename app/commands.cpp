#include "app/commands.h"

namespace app {

const char* VersionString() { return "holowalk " HOLOWALK_VERSION " (git " HOLOWALK_GIT_REVISION ")"; }

void RegisterCommands(CLI::App& root) {
  (void)root;
}

}  // namespace app
