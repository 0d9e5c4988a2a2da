// libFuzzer target: the evoball command line (src/cli): the input is argv after "evoball", one
// argument per line (at most 64), parsed by the app main.cc builds (cli::SetUpApp) with every
// command's final callback, which would run the command, kept aside unrun. What CLI11 and the
// flags' checks (seeds, paths, numbers, choices) do with any argv may only end in a parse error
// (exit 2 in main) or success; the help and error texts are formatted for the result.

#include <CLI/CLI.hpp>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/command.h"
#include "fuzz/fuzz_support.h"

namespace {

// CLI::App keeps its final callback protected; a pointer to the member, taken in a derived
// class, reaches it on any App.
struct CallbackAccess : CLI::App {
  static constexpr std::function<void()> CLI::App::*kFinal = &CallbackAccess::final_callback_;
};

// Moves the final callback of app and every command under it into kept: parsing only. A
// command's options live in an object its callback owns, so the callbacks are kept (never run)
// until parsing and the help texts are done.
void Disarm(CLI::App* app, std::vector<std::function<void()>>* kept) {
  kept->push_back(std::move(app->*CallbackAccess::kFinal));
  app->final_callback(std::function<void()>());
  for (CLI::App* sub : app->get_subcommands({})) Disarm(sub, kept);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = evoball::fuzz;
  const std::string text = fuzz::Text(data, size);
  std::vector<std::string> args = {"evoball"};
  std::size_t begin = 0;
  while (begin <= text.size() && args.size() <= 64) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    args.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  CLI::App app{evoball::cli::kAppDescription};
  int exit_status = 0;
  evoball::cli::SetUpApp(app, &exit_status);
  std::vector<std::function<void()>> kept;
  Disarm(&app, &kept);
  std::ostringstream out, err;
  bool parsed = false;
  fuzz::Accepts([&] {
    try {
      app.parse(static_cast<int>(argv.size()), argv.data());
      parsed = true;
    } catch (const CLI::ParseError& e) {
      (void)app.exit(e, out, err);
    }
  });
  if (parsed) {
    (void)app.help();
    for (const CLI::App* sub : app.get_subcommands()) (void)sub->help();
  }
  fuzz::Expect(exit_status == 0, "a command ran although its callback was removed");
  return 0;
}
