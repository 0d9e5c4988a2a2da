// evoball: the command-line entry point. Bad input (InputError, CLI parse errors) exits with 2.

#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "cli/command.h"
#include "config/gp_config.h"
#include "core/error.h"

namespace evoball::cli {
namespace {

int Main(int argc, char** argv) {
  CLI::App app{kAppDescription};
  int exit_status = 0;
  SetUpApp(app, &exit_status);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  if (app.get_subcommands().empty()) {
    std::fputs(app.help().c_str(), stdout);
    return 0;
  }
  return exit_status;
}

}  // namespace
}  // namespace evoball::cli

int main(int argc, char** argv) {
  // llvmpipe (OSMesa and EGL) rasterises on the calling thread: the fastest for the tiny frames
  // of every command that renders (render, replay, report, dataset, sensor, live-sensor evolve,
  // eval and transfer, bench). Set here, before any command runs, unless the user set it.
  setenv("LP_NUM_THREADS", "0", 0);
  // a shortened run says so (the docs test sets it; docs/cli.md "Environment")
  if (const char* cap = std::getenv(evoball::config::kMaxGenerationsEnv); cap && *cap)
    std::fprintf(stderr, "evoball: %s=%s: every GP run stops after at most %s generations\n",
                 evoball::config::kMaxGenerationsEnv, cap, cap);
  try {
    return evoball::cli::Main(argc, argv);
  } catch (const evoball::InputError& e) {
    std::fprintf(stderr, "evoball: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "evoball: internal error: %s\n", e.what());
    return 1;
  }
}
