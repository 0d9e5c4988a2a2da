#pragma once
/// @file Sub-command registry: each cmd_*.cc registers itself with EVOBALL_REGISTER_COMMAND, so
/// adding a command never edits main.cc. A command sets *exit_status from its final callback;
/// InputError thrown there reaches main, which prints it and exits with status 2.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace evoball::cli {

/// Adds a sub-command (or a sub-sub-command) to the app; its callback writes *exit_status.
using CommandSetup = std::function<void(CLI::App& app, int* exit_status)>;

/// A registered command: its setup and its place in --help (lower first).
struct CommandEntry {
  int order;           ///< position in --help
  CommandSetup setup;  ///< adds the sub-command and its callback
};

/// All registered commands.
std::vector<CommandEntry>& CommandRegistry();

/// The description at the top of `evoball --help`.
inline constexpr const char* kAppDescription =
    "evoball: evolutionary robotics for a Khepera playing robot football";

/// Adds --version and every registered command (in their order) to app; a command's callback
/// writes *exit_status. main.cc parses the result; so does the argv fuzz target.
void SetUpApp(CLI::App& app, int* exit_status);

/// Registers a command at static-initialisation time.
struct CommandRegistrar {
  /// Appends the entry to the registry.
  CommandRegistrar(int order, CommandSetup setup) {
    CommandRegistry().push_back({order, std::move(setup)});
  }
};

/// The sub-command `name` of parent, created (requiring one sub-command of its own) when absent:
/// lets several files add `evoball bench gp`, `evoball bench lut`, ... independently.
inline CLI::App* GetOrAddGroup(CLI::App& parent, const std::string& name, const std::string& help) {
  for (CLI::App* sub : parent.get_subcommands({}))
    if (sub->get_name() == name) return sub;
  CLI::App* sub = parent.add_subcommand(name, help);
  sub->require_subcommand(1);
  return sub;
}

/// A CLI11 check of an unsigned 64-bit flag value (a seed): decimal digits only, at most
/// 18446744073709551615. CLI11 alone wraps "-1" to 18446744073709551615 and saturates larger
/// numbers silently.
inline CLI::Validator Unsigned64() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        static const std::string kMax = "18446744073709551615";
        const bool digits =
            !value.empty() && value.find_first_not_of("0123456789") == std::string::npos;
        if (!digits) return "expected a non-negative integer, got '" + value + "'";
        const std::size_t lead = std::min(value.find_first_not_of('0'), value.size() - 1);
        const std::string v = value.substr(lead);
        if (v.size() > kMax.size() || (v.size() == kMax.size() && v > kMax))
          return "'" + value + "' is larger than " + kMax + " (seeds are unsigned 64-bit)";
        return "";
      },
      "UINT");
}

/// A CLI11 check of a number flag that must be > 0 (CLI11's PositiveNumber says "not in range
/// 0.000000 to" and the 309 digits of the largest double). Help shows the type as INT:POSITIVE.
inline CLI::Validator Positive() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(value.c_str(), &end);
        if (value.empty() || end != value.c_str() + value.size() || !std::isfinite(v) || v <= 0)
          return "expected a number > 0, got '" + value + "'";
        return "";
      },
      "POSITIVE");
}

/// As Positive, for >= 0 (help: NONNEGATIVE).
inline CLI::Validator NonNegative() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(value.c_str(), &end);
        if (value.empty() || end != value.c_str() + value.size() || !std::isfinite(v) || v < 0)
          return "expected a number >= 0, got '" + value + "'";
        return "";
      },
      "NONNEGATIVE");
}

/// A CLI11 check of an output path flag (`--out`): an empty value is refused (it would write to a
/// default place, or to the current folder).
inline CLI::Validator NonEmptyPath() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        return value.empty() ? "is empty: name a file or folder, or leave the flag out" : "";
      },
      "PATH");
}

}  // namespace evoball::cli

#define EVOBALL_CONCAT_INNER(a, b) a##b
#define EVOBALL_CONCAT(a, b) EVOBALL_CONCAT_INNER(a, b)
/// Registers a command; setup is a lambda (CLI::App& app, int* exit_status) -> void.
#define EVOBALL_REGISTER_COMMAND(order, setup) \
  static const ::evoball::cli::CommandRegistrar EVOBALL_CONCAT(evoball_cmd_, __LINE__)(order, setup)
