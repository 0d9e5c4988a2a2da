// The evoball command line: the registry every cmd_*.cc adds itself to, and the app main.cc
// parses (also built by the argv fuzz target, fuzz/cli_fuzz.cc).

#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <vector>

#include "cli/build_info.h"
#include "cli/command.h"

namespace evoball::cli {

std::vector<CommandEntry>& CommandRegistry() {
  static std::vector<CommandEntry> registry;
  return registry;
}

void SetUpApp(CLI::App& app, int* exit_status) {
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", [] {
    return fmt::format("evoball {} (commit {})", BuildVersion(), BuildCommit());
  });
  auto& registry = CommandRegistry();
  std::stable_sort(registry.begin(), registry.end(),
                   [](const CommandEntry& a, const CommandEntry& b) { return a.order < b.order; });
  for (const auto& entry : registry) entry.setup(app, exit_status);
}

}  // namespace evoball::cli
