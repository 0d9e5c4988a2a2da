#pragma once
/// @file One field list per config struct. Each struct has a free function
/// `template <class Archive> void Serialize(Archive* a, T* value)` (in the struct's *_config.h)
/// that names every field once with its key (the unit is in the key: `_m`, `_deg`, `_s`) and its
/// range check; ReadArchive applies it to a ConfigReader mapping, WriteArchive writes the same
/// fields back as YAML text that ReadArchive reads to the same values. Range errors are InputError
/// at the key's line with one wording: "must be > 0, got X", "must be >= 0, got X", "must be in
/// [lo, hi], got X" (a parenthesis for an open end), followed by an optional note.

#include <fmt/format.h>

#include <array>
#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "config/config_reader.h"

namespace evoball::config {

/// A range check declared with a field; the default checks nothing (finiteness is always
/// checked by the reader).
struct Check {
  bool has_lo = false;   ///< a lower bound applies
  bool has_hi = false;   ///< an upper bound applies
  double lo = 0.0;       ///< the lower bound, in the field's unit
  double hi = 0.0;       ///< the upper bound, in the field's unit
  bool lo_open = false;  ///< lo itself is excluded
  bool hi_open = false;  ///< hi itself is excluded
  std::string note;      ///< appended to the message, e.g. "(0: no re-evaluation)"

  /// value > 0.
  static Check Positive() { return {true, false, 0.0, 0.0, true, false, {}}; }
  /// value >= 0.
  static Check NonNegative() { return {true, false, 0.0, 0.0, false, false, {}}; }
  /// value >= lo.
  static Check AtLeast(double lo) { return {true, false, lo, 0.0, false, false, {}}; }
  /// value <= hi.
  static Check AtMost(double hi) { return {false, true, 0.0, hi, false, false, {}}; }
  /// lo <= value <= hi.
  static Check InRange(double lo, double hi) { return {true, true, lo, hi, false, false, {}}; }
  /// lo < value < hi.
  static Check Open(double lo, double hi) { return {true, true, lo, hi, true, true, {}}; }
  /// lo < value <= hi.
  static Check LeftOpen(double lo, double hi) { return {true, true, lo, hi, true, false, {}}; }
  /// lo <= value < hi.
  static Check RightOpen(double lo, double hi) { return {true, true, lo, hi, false, true, {}}; }
  /// This check with a note after the message (e.g. the unit or what a value means).
  Check With(std::string text) const {
    Check c = *this;
    c.note = std::move(text);
    return c;
  }

  /// True when no bound applies.
  bool empty() const { return !has_lo && !has_hi; }
  /// True when v satisfies the bounds.
  bool Accepts(double v) const {
    if (has_lo && (lo_open ? !(v > lo) : !(v >= lo))) return false;
    if (has_hi && (hi_open ? !(v < hi) : !(v <= hi))) return false;
    return true;
  }
  /// "must be in [lo, hi], got X (note)" for value text x.
  std::string Message(const std::string& x) const {
    std::string m;
    if (has_lo && has_hi) {
      m = fmt::format("must be in {}{}, {}{}, got {}", lo_open ? "(" : "[", lo, hi,
                      hi_open ? ")" : "]", x);
    } else if (has_lo) {
      m = fmt::format("must be {} {}, got {}", lo_open ? ">" : ">=", lo, x);
    } else {
      m = fmt::format("must be {} {}, got {}", hi_open ? "<" : "<=", hi, x);
    }
    return note.empty() ? m : m + " " + note;
  }
};

/// Reads the fields a Serialize function lists from one ConfigReader mapping.
class ReadArchive {
 public:
  /// Reads from reader (which must outlive the archive).
  explicit ReadArchive(ConfigReader* reader) : r_(reader) {}

  /// False: this archive reads (a Serialize may skip an alias when writing).
  static constexpr bool kWrites = false;

  /// Reads an optional field (absent keeps the default), then applies the check to the value.
  template <class T>
  void Field(std::string_view key, T* value, const Check& check = {}) {
    r_->Read(key, value);
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      if (!check.empty() && !check.Accepts(static_cast<double>(*value)))
        r_->Fail(key, check.Message(fmt::format("{}", *value)));
    }
  }

  /// As Field, but an absent key is "is required".
  template <class T>
  void RequiredField(std::string_view key, T* value, const Check& check = {}) {
    if (!r_->Has(key)) r_->Fail(key, "is required");
    Field(key, value, check);
  }

  /// Reads a list that must hold exactly N items when given; check applies to every item.
  template <class T, std::size_t N>
  void Field(std::string_view key, std::array<T, N>* value, const Check& check = {}) {
    std::vector<T> items;
    r_->Read(key, &items);
    if (!r_->Has(key)) return;
    r_->Require(items.size() == N, key, fmt::format("needs {} values, got {}", N, items.size()));
    for (std::size_t i = 0; i < N; ++i) {
      if (!check.empty() && !check.Accepts(static_cast<double>(items[i])))
        r_->Fail(key, fmt::format("item {}: {}", i, check.Message(fmt::format("{}", items[i]))));
      (*value)[i] = items[i];
    }
  }

  /// Reads an enum given by name; an unknown name is "unknown value 'x' (expected one of: ...)".
  template <class E>
  void Enum(std::string_view key, E* value,
            std::initializer_list<std::pair<const char*, E>> names) {
    std::string text;
    for (const auto& [name, e] : names)
      if (e == *value) text = name;
    r_->Read(key, &text);
    std::string known;
    for (const auto& [name, e] : names) {
      if (text == name) {
        *value = e;
        return;
      }
      known += known.empty() ? "" : ", ";
      known += name;
    }
    r_->Fail(key, "unknown value '" + text + "' (expected one of: " + known + ")");
  }

  /// Reads a child mapping with its own Serialize, then rejects its unknown keys.
  template <class S>
  void Section(std::string_view key, S* value) {
    ConfigReader child = r_->Child(key);
    ReadArchive a(&child);
    Serialize(&a, value);
    child.Finish();
  }

  /// As Section; the style ({k: v, ...} on one line) only matters when writing.
  template <class S>
  void FlowSection(std::string_view key, S* value) {
    Section(key, value);
  }

  /// A check between fields (after they are read): InputError at key unless ok.
  void Require(bool ok, std::string_view key, const std::string& message) {
    r_->Require(ok, key, message);
  }

  /// The mapping being read.
  ConfigReader& reader() { return *r_; }

 private:
  ConfigReader* r_;
};

/// Writes the fields a Serialize function lists as YAML text: `key: value` lines, lists as
/// `[a, b]`, sections as indented blocks and flow sections as `{k: v, ...}`. Numbers are written
/// in the shortest form that reads back to the same value (fmt's `{}`).
class WriteArchive {
 public:
  /// A block mapping at indent spaces (nested sections add two).
  explicit WriteArchive(int indent = 0) : indent_(indent) {}

  /// True: this archive writes.
  static constexpr bool kWrites = true;

  /// Writes a scalar or a list field; the check is for reading only.
  template <class T>
  void Field(std::string_view key, T* value, const Check& = {}) {
    Put(key, Text(*value));
  }

  /// Writes a field that reading requires, as Field.
  template <class T>
  void RequiredField(std::string_view key, T* value, const Check& check = {}) {
    Field(key, value, check);
  }

  /// Writes an enum by its name.
  template <class E>
  void Enum(std::string_view key, E* value,
            std::initializer_list<std::pair<const char*, E>> names) {
    for (const auto& [name, e] : names) {
      if (e == *value) {
        Put(key, name);
        return;
      }
    }
  }

  /// Writes a child mapping as an indented block.
  template <class S>
  void Section(std::string_view key, S* value) {
    WriteArchive child(indent_ + 2);
    Serialize(&child, value);
    if (flow_) {
      Put(key, "{" + child.flow_text_ + "}");
      return;
    }
    text_ += fmt::format("{:{}}{}:\n", "", indent_, key);
    text_ += child.text_;
  }

  /// Writes a child mapping on one line: `key: {k: v, ...}`.
  template <class S>
  void FlowSection(std::string_view key, S* value) {
    WriteArchive child(indent_ + 2);
    child.flow_ = true;
    Serialize(&child, value);
    Put(key, "{" + child.flow_text_ + "}");
  }

  /// Checks between fields apply when reading only.
  void Require(bool, std::string_view, const std::string&) {}

  /// The YAML text written so far.
  const std::string& text() const { return text_; }

 private:
  template <class T>
  static std::string Text(const T& value) {
    if constexpr (std::is_same_v<T, std::string>) {
      std::string quoted = "\"";
      for (char c : value) {
        if (c == '\n') {
          quoted += "\\n";
          continue;
        }
        if (c == '"' || c == '\\') quoted += '\\';
        quoted += c;
      }
      return quoted + "\"";
    } else if constexpr (std::is_arithmetic_v<T>) {
      return fmt::format("{}", value);
    } else {
      return fmt::format("[{}]", fmt::join(value, ", "));
    }
  }

  void Put(std::string_view key, const std::string& value) {
    if (flow_) {
      flow_text_ += fmt::format("{}{}: {}", flow_text_.empty() ? "" : ", ", key, value);
    } else {
      text_ += fmt::format("{:{}}{}: {}\n", "", indent_, key, value);
    }
  }

  int indent_;
  bool flow_ = false;
  std::string text_;
  std::string flow_text_;
};

/// Checks the values already in a struct against the ranges its Serialize declares (for values
/// set in code rather than read, e.g. a randomised draw): the first field outside its range.
class CheckArchive {
 public:
  /// False: this archive only looks.
  static constexpr bool kWrites = false;

  /// Checks one number field (lists are not checked).
  template <class T>
  void Field(std::string_view key, T* value, const Check& check = {}) {
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      if (problem_.empty() && !check.empty() && !check.Accepts(static_cast<double>(*value))) {
        key_ = prefix_ + std::string(key);
        problem_ = check.Message(fmt::format("{}", *value));
      }
    }
  }
  /// As Field.
  template <class T>
  void RequiredField(std::string_view key, T* value, const Check& check = {}) {
    Field(key, value, check);
  }
  /// Enums hold a listed value by construction.
  template <class E>
  void Enum(std::string_view, E*, std::initializer_list<std::pair<const char*, E>>) {}
  /// Checks a child's fields (keys reported as "child.key").
  template <class S>
  void Section(std::string_view key, S* value) {
    CheckArchive child;
    child.prefix_ = prefix_ + std::string(key) + ".";
    Serialize(&child, value);
    if (problem_.empty()) {
      key_ = child.key_;
      problem_ = child.problem_;
    }
  }
  /// As Section.
  template <class S>
  void FlowSection(std::string_view key, S* value) {
    Section(key, value);
  }
  /// Checks between fields are the reader's.
  void Require(bool, std::string_view, const std::string&) {}

  /// The dotted key of the first field out of range, or empty when all are in range.
  const std::string& key() const { return key_; }
  /// Its "must be in [lo, hi], got X" message.
  const std::string& problem() const { return problem_; }

 private:
  std::string prefix_;
  std::string key_;
  std::string problem_;
};

/// The first field of value outside the range its Serialize declares: {dotted key, message}, or
/// two empty strings when every field is in range.
template <class S>
std::pair<std::string, std::string> FirstRangeProblem(S value) {
  CheckArchive a;
  Serialize(&a, &value);
  return {a.key(), a.problem()};
}

/// Throws InputError at a key below section given as a dotted path ("islands.count"), at the
/// line of the key in its own mapping.
[[noreturn]] inline void FailAtPath(ConfigReader& section, const std::string& dotted,
                                    const std::string& message) {
  const auto dot = dotted.find('.');
  if (dot == std::string::npos) section.Fail(dotted, message);
  ConfigReader child = section.Child(dotted.substr(0, dot));
  FailAtPath(child, dotted.substr(dot + 1), message);
}

/// Reads *value from section with its Serialize and rejects unknown keys.
template <class S>
void ReadSection(ConfigReader& section, S* value) {
  ReadArchive a(&section);
  Serialize(&a, value);
  section.Finish();
}

}  // namespace evoball::config
