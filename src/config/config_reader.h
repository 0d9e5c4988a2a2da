#pragma once
/// @file Strict YAML reading for config structs: every key read is marked; Finish() rejects any
/// key nobody read (typos must not pass silently). Errors are InputError with file, line and the
/// dotted key. yaml-cpp stays behind this header.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace evoball::config {

/// The largest config file FromFile reads, bytes; larger files are refused before reading.
inline constexpr std::uintmax_t kMaxConfigBytes = std::uintmax_t{16} << 20;

/// A view of one YAML mapping inside a config file.
class ConfigReader {
 public:
  /// Parses a YAML file; throws InputError (file, line) on unreadable or malformed YAML, a
  /// duplicate key, a path that is not a regular file or a file over kMaxConfigBytes.
  static ConfigReader FromFile(const std::string& path);
  /// Parses YAML text (duplicate keys are errors); name is used in messages for a file name.
  static ConfigReader FromString(const std::string& text, const std::string& name);

  /// Applies "dotted.key=value" overrides (from --set) before reading; the value is parsed as
  /// YAML. Errors about an overridden key (a malformed value now, a bad value when read) name
  /// the flag (`--set key=value`, or `flag` when given) instead of a line of the file.
  void ApplyOverride(const std::string& assignment, const std::string& flag = "");

  /// True when the mapping has the key.
  bool Has(std::string_view key) const;
  /// The keys of this mapping, in file order.
  std::vector<std::string> Keys() const;

  /// Reads an optional scalar or list into *value; absent keeps the default. Wrong types and
  /// numbers that are not finite (.nan, .inf) are InputError naming the key.
  void Read(std::string_view key, bool* value);
  void Read(std::string_view key, int* value);                       ///< as above
  void Read(std::string_view key, std::int64_t* value);              ///< as above
  void Read(std::string_view key, std::uint64_t* value);             ///< as above
  void Read(std::string_view key, double* value);                    ///< as above
  void Read(std::string_view key, std::string* value);               ///< as above
  void Read(std::string_view key, std::vector<double>* value);       ///< as above
  void Read(std::string_view key, std::vector<int>* value);          ///< as above
  void Read(std::string_view key, std::vector<std::string>* value);  ///< as above

  /// Read, then InputError "must be > 0, got X" unless the value is positive.
  void ReadPositive(std::string_view key, double* value);
  /// Read, then InputError "must be >= 0, got X" unless the value is non-negative.
  void ReadNonNegative(std::string_view key, double* value);
  /// Read, then InputError "must be in [lo, hi], got X" unless lo <= value <= hi.
  void ReadInRange(std::string_view key, double* value, double lo, double hi);

  /// Like Read but the key must be present.
  template <class T>
  void ReadRequired(std::string_view key, T* value) {
    if (!Has(key)) Fail(key, "is required");
    Read(key, value);
  }

  /// A child mapping (marks the key read). Missing: an empty mapping when optional.
  ConfigReader Child(std::string_view key, bool required = false);
  /// A list of mappings under key (marks it read); missing gives an empty list.
  std::vector<ConfigReader> ChildList(std::string_view key);

  /// Throws InputError at the key's line (or the mapping's) unless ok.
  void Require(bool ok, std::string_view key, const std::string& message) const;
  /// Throws InputError at the key's line (or the mapping's).
  [[noreturn]] void Fail(std::string_view key, const std::string& message) const;

  /// Rejects keys that were never read: "unknown key 'populaton' (known: ...)".
  void Finish() const;

  /// The file name (or the name given to FromString).
  const std::string& file() const;
  /// The dotted path of this mapping ("" at the root).
  const std::string& path() const { return path_; }
  /// The whole document as YAML text after overrides (for the resolved config in a run folder).
  std::string Dump() const;

 private:
  struct Impl;
  ConfigReader(std::shared_ptr<Impl> impl, std::shared_ptr<void> node, std::string path);
  std::string Dotted(std::string_view key) const;
  [[noreturn]] void Throw(int line, const std::string& dotted, const std::string& message) const;

  std::shared_ptr<Impl> impl_;
  std::shared_ptr<void> node_;  // YAML::Node of this mapping
  std::string path_;
  std::shared_ptr<std::vector<std::string>> used_;
};

/// s as a YAML double-quoted scalar (quotes and backslashes escaped, newlines as \n).
std::string YamlQuoted(std::string_view s);

}  // namespace evoball::config
