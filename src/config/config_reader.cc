#include "config/config_reader.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <system_error>
#include <type_traits>

#include "core/error.h"

namespace evoball::config {

struct ConfigReader::Impl {
  std::string file;
  YAML::Node root;
  /// (dotted key, flag text) of every override applied, in order: errors at such a key name the
  /// flag instead of the file's line.
  std::vector<std::pair<std::string, std::string>> overrides;
};

namespace {

YAML::Node& NodeOf(const std::shared_ptr<void>& p) { return *static_cast<YAML::Node*>(p.get()); }

std::shared_ptr<void> Wrap(const YAML::Node& n) {
  return std::static_pointer_cast<void>(std::make_shared<YAML::Node>(n));
}

int LineOf(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.is_null() ? 0 : m.line + 1;
}

const char* TypeName(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Scalar:
      return "a scalar";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    default:
      return "undefined";
  }
}

std::string Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// Throws InputError at the second of two equal keys in any mapping of the tree (yaml-cpp keeps
// both and lookups find the first, so a repeated key would silently lose).
// line_numbers: false for a flag's text, whose lines are not the user's.
void RejectDuplicateKeys(const YAML::Node& n, const std::string& path, const std::string& file,
                         bool line_numbers = true) {
  if (n.IsMap()) {
    std::map<std::string, int> seen;  // key -> line of its first occurrence
    for (auto it = n.begin(); it != n.end(); ++it) {
      // keys are names: an empty (null), sequence or mapping key would throw in every lookup.
      if (!it->first.IsScalar()) {
        const char* kind = it->first.IsSequence() ? "a sequence"
                           : it->first.IsMap()    ? "a mapping"
                                                  : "empty";
        throw InputError(file, line_numbers ? LineOf(it->first) : 0, path.empty() ? "?" : path,
                         std::string("a key must be a name, got ") + kind + " key");
      }
      const std::string k = it->first.Scalar();
      const auto [at, fresh] = seen.emplace(k, LineOf(it->first));
      if (!fresh && !line_numbers) throw InputError(file, 0, Join(path, k), "duplicate key");
      if (!fresh)
        throw InputError(file, LineOf(it->first), Join(path, k),
                         "duplicate key (first given at line " + std::to_string(at->second) + ")");
      RejectDuplicateKeys(it->second, Join(path, k), file, line_numbers);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i)
      RejectDuplicateKeys(n[i], path + "[" + std::to_string(i) + "]", file, line_numbers);
  }
}

}  // namespace

ConfigReader::ConfigReader(std::shared_ptr<Impl> impl, std::shared_ptr<void> node, std::string path)
    : impl_(std::move(impl)),
      node_(std::move(node)),
      path_(std::move(path)),
      used_(std::make_shared<std::vector<std::string>>()) {}

ConfigReader ConfigReader::FromString(const std::string& text, const std::string& name) {
  auto impl = std::make_shared<Impl>();
  impl->file = name;
  // yaml-cpp reads a NUL byte as the end of a scalar and reports a misleading escape error.
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos)
    throw InputError(name, 1 + static_cast<int>(std::count(text.begin(), text.begin() + nul, '\n')),
                     "", "contains a NUL byte: a config is YAML text");
  try {
    impl->root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(name, e.mark.is_null() ? 0 : e.mark.line + 1, "", "malformed YAML: " + e.msg);
  }
  RejectDuplicateKeys(impl->root, "", name);
  if (impl->root.IsNull()) impl->root = YAML::Node(YAML::NodeType::Map);
  if (!impl->root.IsMap()) throw InputError(name, LineOf(impl->root), "", "expected a mapping");
  return ConfigReader(impl, Wrap(impl->root), "");
}

ConfigReader ConfigReader::FromFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw InputError(path, 0, "", "cannot read file");
  if (!fs::is_regular_file(status)) throw InputError(path, 0, "", "not a regular file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputError(path, 0, "", "cannot read file");
  if (size > kMaxConfigBytes)
    throw InputError(path, 0, "",
                     fmt::format("file is {} bytes, larger than the {} MiB limit for a config",
                                 size, kMaxConfigBytes >> 20));
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot read file");
  std::stringstream ss;
  ss << in.rdbuf();
  return FromString(ss.str(), path);
}

const std::string& ConfigReader::file() const { return impl_->file; }

std::string ConfigReader::Dotted(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void ConfigReader::ApplyOverride(const std::string& assignment, const std::string& flag) {
  const std::string where = flag.empty() ? "--set " + assignment : flag;
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError(where, 0, "", "expected key=value");
  const std::string key = assignment.substr(0, eq);
  const std::string dotted = Dotted(key);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw InputError(where, 0, dotted, "malformed value: " + e.msg);
  }
  RejectDuplicateKeys(value, dotted, where, false);
  // walk the dotted path from this mapping, creating mappings as needed. yaml-cpp's operator[]
  // rebinds on assignment, so keep the chain of nodes alive and assign through them.
  std::vector<std::string> parts;
  std::string::size_type start = 0;
  for (;;) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  YAML::Node node = NodeOf(node_);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (parts[i].empty()) throw InputError(where, 0, dotted, "empty key segment");
    YAML::Node child = node[parts[i]];
    if (!child.IsDefined() || child.IsNull()) {
      node[parts[i]] = YAML::Node(YAML::NodeType::Map);
      child = node[parts[i]];
    } else if (!child.IsMap()) {
      throw InputError(where, 0, dotted, "'" + parts[i] + "' is not a mapping");
    }
    node.reset(child);
  }
  if (parts.back().empty()) throw InputError(where, 0, dotted, "empty key segment");
  node[parts.back()] = value;
  impl_->overrides.emplace_back(dotted, where);
}

void ConfigReader::Throw(int line, const std::string& dotted, const std::string& message) const {
  // the last override that set this key or a mapping above it is where the value came from
  for (auto it = impl_->overrides.rbegin(); it != impl_->overrides.rend(); ++it) {
    const std::string& k = it->first;
    if (dotted == k || (dotted.size() > k.size() && dotted.compare(0, k.size(), k) == 0 &&
                        (dotted[k.size()] == '.' || dotted[k.size()] == '[')))
      throw InputError(it->second, 0, dotted, message);
  }
  throw InputError(impl_->file, line, dotted, message);
}

bool ConfigReader::Has(std::string_view key) const {
  const YAML::Node& n = NodeOf(node_);
  for (auto it = n.begin(); it != n.end(); ++it)
    if (it->first.as<std::string>() == key) return true;
  return false;
}

std::vector<std::string> ConfigReader::Keys() const {
  std::vector<std::string> keys;
  const YAML::Node& n = NodeOf(node_);
  for (auto it = n.begin(); it != n.end(); ++it) keys.push_back(it->first.as<std::string>());
  return keys;
}

void ConfigReader::ReadPositive(std::string_view key, double* value) {
  Read(key, value);
  Require(*value > 0.0, key, fmt::format("must be > 0, got {}", *value));
}

void ConfigReader::ReadNonNegative(std::string_view key, double* value) {
  Read(key, value);
  Require(*value >= 0.0, key, fmt::format("must be >= 0, got {}", *value));
}

void ConfigReader::ReadInRange(std::string_view key, double* value, double lo, double hi) {
  Read(key, value);
  Require(*value >= lo && *value <= hi, key,
          fmt::format("must be in [{}, {}], got {}", lo, hi, *value));
}

void ConfigReader::Require(bool ok, std::string_view key, const std::string& message) const {
  if (!ok) Fail(key, message);
}

void ConfigReader::Fail(std::string_view key, const std::string& message) const {
  const YAML::Node& n = NodeOf(node_);
  int line = LineOf(n);
  if (!key.empty()) {
    for (auto it = n.begin(); it != n.end(); ++it)
      if (it->first.as<std::string>() == key) line = LineOf(it->first);
  }
  Throw(line, key.empty() ? path_ : Dotted(key), message);
}

namespace {

/// True for an optionally signed run of decimal digits (an integer too wide for its type).
bool IsIntegerLiteral(const std::string& text) {
  std::size_t i = (!text.empty() && (text[0] == '-' || text[0] == '+')) ? 1 : 0;
  if (i == text.size()) return false;
  for (; i < text.size(); ++i)
    if (text[i] < '0' || text[i] > '9') return false;
  return true;
}

template <class T>
T ScalarAs(const ConfigReader& r, const YAML::Node& n, std::string_view key, const char* what) {
  if (!n.IsScalar()) r.Fail(key, std::string("expected ") + what + ", got " + TypeName(n));
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    std::string range;
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
      if (IsIntegerLiteral(n.Scalar()))
        range = fmt::format(" (outside [{}, {}])", std::numeric_limits<T>::min(),
                            std::numeric_limits<T>::max());
    }
    r.Fail(key, std::string("expected ") + what + ", got '" + n.Scalar() + "'" + range);
  }
}

template <class T>
void ReadScalar(ConfigReader& r, const YAML::Node& map, std::vector<std::string>& used,
                std::string_view key, T* value, const char* what) {
  used.emplace_back(key);
  if (!r.Has(key)) return;
  *value = ScalarAs<T>(r, map[std::string(key)], key, what);
}

template <class T>
void ReadList(ConfigReader& r, const YAML::Node& map, std::vector<std::string>& used,
              std::string_view key, std::vector<T>* value, const char* what) {
  used.emplace_back(key);
  if (!r.Has(key)) return;
  const YAML::Node n = map[std::string(key)];
  if (!n.IsSequence()) r.Fail(key, std::string("expected a list of ") + what);
  value->clear();
  for (const auto& item : n) value->push_back(ScalarAs<T>(r, item, key, what));
}

}  // namespace

void ConfigReader::Read(std::string_view key, bool* value) {
  ReadScalar(*this, NodeOf(node_), *used_, key, value, "true or false");
}
void ConfigReader::Read(std::string_view key, int* value) {
  ReadScalar(*this, NodeOf(node_), *used_, key, value, "an integer");
}
void ConfigReader::Read(std::string_view key, std::int64_t* value) {
  ReadScalar(*this, NodeOf(node_), *used_, key, value, "an integer");
}
void ConfigReader::Read(std::string_view key, std::uint64_t* value) {
  if (Has(key)) {
    const YAML::Node n = NodeOf(node_)[std::string(key)];
    if (n.IsScalar() && !n.Scalar().empty() && n.Scalar()[0] == '-')
      Fail(key, "expected a non-negative integer, got '" + n.Scalar() + "'");
  }
  ReadScalar(*this, NodeOf(node_), *used_, key, value, "a non-negative integer");
}
void ConfigReader::Read(std::string_view key, double* value) {
  ReadScalar(*this, NodeOf(node_), *used_, key, value, "a number");
  if (Has(key) && !std::isfinite(*value))
    Fail(key, "expected a finite number, got '" + NodeOf(node_)[std::string(key)].Scalar() + "'");
}
void ConfigReader::Read(std::string_view key, std::string* value) {
  ReadScalar(*this, NodeOf(node_), *used_, key, value, "a string");
}
void ConfigReader::Read(std::string_view key, std::vector<double>* value) {
  ReadList(*this, NodeOf(node_), *used_, key, value, "numbers");
  for (std::size_t i = 0; i < value->size(); ++i)
    if (!std::isfinite((*value)[i]))
      Fail(key, fmt::format("item {}: expected a finite number, got {}", i, (*value)[i]));
}
void ConfigReader::Read(std::string_view key, std::vector<int>* value) {
  ReadList(*this, NodeOf(node_), *used_, key, value, "integers");
}
void ConfigReader::Read(std::string_view key, std::vector<std::string>* value) {
  ReadList(*this, NodeOf(node_), *used_, key, value, "strings");
}

ConfigReader ConfigReader::Child(std::string_view key, bool required) {
  used_->emplace_back(key);
  if (!Has(key)) {
    if (required) Fail(key, "is required");
    return ConfigReader(impl_, Wrap(YAML::Node(YAML::NodeType::Map)), Dotted(key));
  }
  YAML::Node n = NodeOf(node_)[std::string(key)];
  if (n.IsNull()) n = YAML::Node(YAML::NodeType::Map);
  if (!n.IsMap()) Fail(key, std::string("expected a mapping, got ") + TypeName(n));
  return ConfigReader(impl_, Wrap(n), Dotted(key));
}

std::vector<ConfigReader> ConfigReader::ChildList(std::string_view key) {
  std::vector<ConfigReader> out;
  used_->emplace_back(key);
  if (!Has(key)) return out;
  const YAML::Node n = NodeOf(node_)[std::string(key)];
  if (!n.IsSequence()) Fail(key, std::string("expected a list, got ") + TypeName(n));
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsMap()) Fail(key, "item " + std::to_string(i) + " is not a mapping");
    out.push_back(ConfigReader(impl_, Wrap(n[i]), Dotted(key) + "[" + std::to_string(i) + "]"));
  }
  return out;
}

void ConfigReader::Finish() const {
  const YAML::Node& n = NodeOf(node_);
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.as<std::string>();
    if (std::find(used_->begin(), used_->end(), k) == used_->end()) {
      std::vector<std::string> known(*used_);
      std::sort(known.begin(), known.end());
      known.erase(std::unique(known.begin(), known.end()), known.end());
      std::string list;
      for (const auto& u : known) list += (list.empty() ? "" : ", ") + u;
      Throw(LineOf(it->first), Dotted(k),
            "unknown key" + (list.empty() ? std::string() : " (expected one of: " + list + ")"));
    }
  }
}

std::string ConfigReader::Dump() const {
  YAML::Emitter out;
  out << impl_->root;
  return std::string(out.c_str()) + "\n";
}

std::string YamlQuoted(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

}  // namespace evoball::config
