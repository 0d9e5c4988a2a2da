#include "config/run_config.h"

#include <fmt/core.h>

#include <algorithm>

#include "core/error.h"

namespace evoball::config {
namespace {

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size()) {
    auto nl = text.find('\n', start);
    if (nl == std::string::npos) nl = text.size();
    out.push_back(text.substr(start, nl - start));
    start = nl + 1;
  }
  return out;
}

// "  population: 30" -> "population" (empty when the line is not "key: ...").
std::string KeyOfLine(const std::string& line) {
  const auto begin = line.find_first_not_of(" -");
  const auto colon = line.find(':');
  if (begin == std::string::npos || colon == std::string::npos || colon < begin) return "";
  return line.substr(begin, colon - begin);
}

// the dotted key of line index i, from the indentation of the lines above it.
std::string DottedKeyAt(const std::vector<std::string>& lines, std::size_t i) {
  if (i >= lines.size()) return "";
  std::string key = KeyOfLine(lines[i]);
  auto indent = lines[i].find_first_not_of(' ');
  for (std::size_t j = i; j-- > 0 && indent != 0 && indent != std::string::npos;) {
    const auto ind = lines[j].find_first_not_of(' ');
    if (ind == std::string::npos || ind >= indent) continue;
    const std::string parent = KeyOfLine(lines[j]);
    if (!parent.empty()) key = parent + "." + key;
    indent = ind;
  }
  return key;
}

}  // namespace

RunConfig ReadRunConfig(ConfigReader& root) {
  RunConfig c;
  ReadArchive a(&root);
  Serialize(&a, &c);
  return c;
}

ConfigReader LoadResolvedConfig(const std::string& path, const std::vector<std::string>& sets,
                                std::optional<std::uint64_t> seed) {
  ConfigReader root = ConfigReader::FromFile(path);
  for (const auto& s : sets) root.ApplyOverride(s);
  if (seed) root.ApplyOverride(fmt::format("seed={}", *seed), fmt::format("--seed {}", *seed));
  if (!root.Has("seed")) root.ApplyOverride("seed=1");
  return root;
}

std::string ResolveOver(const std::string& saved_text, const std::string& saved_name,
                        const std::vector<std::string>& sets, std::optional<std::uint64_t> seed) {
  ConfigReader copy = ConfigReader::FromString(saved_text, saved_name);
  for (const auto& s : sets) copy.ApplyOverride(s);
  if (seed) copy.ApplyOverride(fmt::format("seed={}", *seed), fmt::format("--seed {}", *seed));
  return copy.Dump();
}

void RequireSameConfig(const std::string& saved_text, const std::string& saved_name,
                       const std::string& other_text, const std::string& what) {
  const std::string a = ConfigReader::FromString(saved_text, saved_name).Dump();
  const std::string b = ConfigReader::FromString(other_text, what).Dump();
  if (a == b) return;
  const auto la = Lines(a), lb = Lines(b);
  std::size_t i = 0;
  while (i < la.size() && i < lb.size() && la[i] == lb[i]) ++i;
  const std::string mine = i < la.size() ? la[i] : "(end)";
  const std::string theirs = i < lb.size() ? lb[i] : "(end)";
  const std::string key = DottedKeyAt(i < la.size() ? la : lb, i);
  // report the line of the saved file (its text is the Dump, so lines match the saved file).
  throw InputError(saved_name, static_cast<int>(std::min(i, la.size())) + 1, key,
                   fmt::format("the resume folder was made from another config: it has '{}' "
                               "where {} has '{}'",
                               mine, what, theirs));
}

}  // namespace evoball::config
