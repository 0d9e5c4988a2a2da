#pragma once
/// @file One field list per config struct. Each struct has a free function
/// `template <class Archive> void Serialize(Archive* a, T* value)` (in the struct's *_config.h)
/// that names every field once with its key (the unit is in the key: `_m`, `_deg`, `_s`) and its
/// range check; ReadArchive applies it to a ConfigReader mapping, WriteArchive writes the same
/// fields back as YAML text that ReadArchive reads to the same values. Range errors are InputError
/// at the key's line with one wording: "must be > 0, got X", "must be >= 0, got X", "must be in
/// [lo, hi], got X" (a parenthesis for an open end), followed by an optional note.
///
/// Besides scalars, lists and child sections, a field list may hold an optional field (present
/// or not: `std::optional<T>`), a list of sections (`SectionList`: `- {k: v}` items) and a
/// mapping keyed by names the user chooses (`Named`: a NamedList, entries in file order, each a
/// section or a scalar). Checks between fields of one struct are `Require` at a key of its
/// mapping; checks between items are `RequireAt` at a dotted path below it ("evolve[1].name").

#include <fmt/format.h>

#include <array>
#include <cstddef>
#include <functional>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "config/config_reader.h"

namespace evoball::config {

/// Entries keyed by names the user chooses, in file order (a YAML mapping whose keys are data,
/// e.g. the conditions of a study); names are distinct.
template <class T>
using NamedList = std::vector<std::pair<std::string, T>>;

/// What is wrong with a name of a NamedList ("" when it is fine).
using NameCheck = std::function<std::string(const std::string&)>;

/// Throws InputError at a key below section given as a dotted path ("islands.count",
/// "evolve[1].name", "conditions.sim"), at the line of the key in its own mapping; a path that
/// ends in a list item ("evolve[1]") is the item's line.
[[noreturn]] inline void FailAtPath(ConfigReader& section, const std::string& dotted,
                                    const std::string& message) {
  const auto dot = dotted.find('.');
  const std::string head = dotted.substr(0, dot);
  const auto bracket = head.find('[');
  const bool item = bracket != std::string::npos && bracket + 2 < head.size() &&
                    head.back() == ']' &&
                    head.find_first_not_of("0123456789", bracket + 1) == head.size() - 1;
  if (!item) {
    if (dot == std::string::npos) section.Fail(dotted, message);
    ConfigReader child = section.Child(head);
    FailAtPath(child, dotted.substr(dot + 1), message);
  }
  const std::string key = head.substr(0, bracket);
  const std::size_t index = std::stoul(head.substr(bracket + 1, head.size() - bracket - 2));
  std::vector<ConfigReader> items = section.ChildList(key);
  if (index >= items.size()) section.Fail(key, message);
  if (dot == std::string::npos) items[index].Fail("", message);
  FailAtPath(items[index], dotted.substr(dot + 1), message);
}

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
  /// True: this archive reads, so checks between fields apply.
  static constexpr bool kReads = true;

  /// Reads an optional field (absent keeps the default), then applies the check to the value.
  template <class T>
  void Field(std::string_view key, T* value, const Check& check = {}) {
    r_->Read(key, value);
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      if (!check.empty() && !check.Accepts(static_cast<double>(*value)))
        r_->Fail(key, check.Message(fmt::format("{}", *value)));
    }
  }

  /// Reads an optional field that stays empty when absent (present: read and checked as Field).
  template <class T>
  void Field(std::string_view key, std::optional<T>* value, const Check& check = {}) {
    T v{};
    if (!r_->Has(key)) {
      r_->Read(key, &v);  // marks the key as known, keeps the field empty
      return;
    }
    Field(key, &v, check);
    *value = std::move(v);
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

  /// Reads a list of mappings, each with its own Serialize (unknown keys rejected per item);
  /// absent keeps *value.
  template <class S>
  void SectionList(std::string_view key, std::vector<S>* value) {
    const bool given = r_->Has(key);
    std::vector<ConfigReader> items = r_->ChildList(key);
    if (!given) return;
    value->clear();
    for (ConfigReader& item : items) {
      S s{};
      ReadArchive a(&item);
      Serialize(&a, &s);
      item.Finish();
      value->push_back(std::move(s));
    }
  }

  /// Reads a mapping keyed by names the user chooses, in file order: each entry a section (T
  /// with a Serialize, unknown keys rejected) or a scalar. A repeated name never gets here (the
  /// reader refuses a duplicate key when it loads the text); check (when given) refuses a name at
  /// its line. Absent keeps *value.
  template <class T>
  void Named(std::string_view key, NamedList<T>* value, const NameCheck& check = {}) {
    const bool given = r_->Has(key);
    ConfigReader map = r_->Child(key);
    if (!given) return;
    value->clear();
    for (const std::string& name : map.Keys()) {
      if (check) {
        const std::string problem = check(name);
        if (!problem.empty()) map.Fail(name, problem);
      }
      T item{};
      if constexpr (std::is_class_v<T> && !std::is_same_v<T, std::string>) {
        ConfigReader child = map.Child(name);
        ReadArchive a(&child);
        Serialize(&a, &item);
        child.Finish();
      } else {
        map.Read(name, &item);
      }
      value->emplace_back(name, std::move(item));
    }
    map.Finish();
  }

  /// As Named, but an absent key is "is required".
  template <class T>
  void RequiredNamed(std::string_view key, NamedList<T>* value, const NameCheck& check = {}) {
    if (!r_->Has(key)) r_->Fail(key, "is required");
    Named(key, value, check);
  }

  /// A check between fields (after they are read): InputError at key unless ok.
  void Require(bool ok, std::string_view key, const std::string& message) {
    r_->Require(ok, key, message);
  }

  /// A check between items (after they are read): InputError at a dotted path below this
  /// mapping ("evolve[1].name", FailAtPath) unless ok.
  void RequireAt(bool ok, const std::string& dotted, const std::string& message) {
    if (!ok) FailAtPath(*r_, dotted, message);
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
  /// False: checks between fields apply when reading only.
  static constexpr bool kReads = false;

  /// Writes a scalar or a list field; the check is for reading only.
  template <class T>
  void Field(std::string_view key, T* value, const Check& = {}) {
    Put(key, Text(*value));
  }

  /// Writes an optional field when it holds a value.
  template <class T>
  void Field(std::string_view key, std::optional<T>* value, const Check& check = {}) {
    if (value->has_value()) Field(key, &**value, check);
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
    child.flow_ = flow_;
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

  /// Writes a list of sections as `- k: v` block items (`[{k: v}, ...]` inside a flow section
  /// or when empty).
  template <class S>
  void SectionList(std::string_view key, std::vector<S>* value) {
    if (flow_ || value->empty()) {
      std::string items;
      for (S& s : *value) {
        WriteArchive child(0);
        child.flow_ = true;
        Serialize(&child, &s);
        items += (items.empty() ? "{" : ", {") + child.flow_text_ + "}";
      }
      Put(key, "[" + items + "]");
      return;
    }
    text_ += fmt::format("{:{}}{}:\n", "", indent_, key);
    for (S& s : *value) {
      WriteArchive child(indent_ + 4);
      Serialize(&child, &s);
      if (child.text_.empty()) {
        text_ += fmt::format("{:{}}- {{}}\n", "", indent_ + 2);
        continue;
      }
      child.text_.replace(static_cast<std::size_t>(indent_ + 2), 2, "- ");
      text_ += child.text_;
    }
  }

  /// Writes a mapping keyed by names as a block, names quoted, in order (`{...}` inside a flow
  /// section or when empty).
  template <class T>
  void Named(std::string_view key, NamedList<T>* value, const NameCheck& = {}) {
    constexpr bool kSections = std::is_class_v<T> && !std::is_same_v<T, std::string>;
    if (flow_ || value->empty()) {
      std::string entries;
      for (auto& [name, item] : *value) {
        entries += entries.empty() ? "" : ", ";
        if constexpr (kSections) {
          WriteArchive child(0);
          child.flow_ = true;
          Serialize(&child, &item);
          entries += YamlQuoted(name) + ": {" + child.flow_text_ + "}";
        } else {
          entries += YamlQuoted(name) + ": " + Text(item);
        }
      }
      Put(key, "{" + entries + "}");
      return;
    }
    text_ += fmt::format("{:{}}{}:\n", "", indent_, key);
    for (auto& [name, item] : *value) {
      if constexpr (kSections) {
        WriteArchive child(indent_ + 4);
        Serialize(&child, &item);
        text_ += fmt::format("{:{}}{}:{}\n", "", indent_ + 2, YamlQuoted(name),
                             child.text_.empty() ? " {}" : "");
        text_ += child.text_;
      } else {
        text_ += fmt::format("{:{}}{}: {}\n", "", indent_ + 2, YamlQuoted(name), Text(item));
      }
    }
  }

  /// As Named.
  template <class T>
  void RequiredNamed(std::string_view key, NamedList<T>* value, const NameCheck& check = {}) {
    Named(key, value, check);
  }

  /// Checks between fields apply when reading only.
  void Require(bool, std::string_view, const std::string&) {}
  /// Checks between items apply when reading only.
  void RequireAt(bool, const std::string&, const std::string&) {}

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
    } else if constexpr (std::is_same_v<typename T::value_type, std::string>) {
      std::string items;
      for (const std::string& item : value) items += (items.empty() ? "" : ", ") + Text(item);
      return "[" + items + "]";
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
  /// False: checks between fields are the reader's.
  static constexpr bool kReads = false;

  /// Checks one number field (variable-length lists are not checked).
  template <class T>
  void Field(std::string_view key, T* value, const Check& check = {}) {
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      if (problem_.empty() && !check.empty() && !check.Accepts(static_cast<double>(*value))) {
        key_ = prefix_ + std::string(key);
        problem_ = check.Message(fmt::format("{}", *value));
      }
    }
  }
  /// Checks every item of a fixed-size list ("item i: ..." as ReadArchive).
  template <class T, std::size_t N>
  void Field(std::string_view key, std::array<T, N>* value, const Check& check = {}) {
    for (std::size_t i = 0; i < N && problem_.empty() && !check.empty(); ++i) {
      if (!check.Accepts(static_cast<double>((*value)[i]))) {
        key_ = prefix_ + std::string(key);
        problem_ = fmt::format("item {}: {}", i, check.Message(fmt::format("{}", (*value)[i])));
      }
    }
  }
  /// Checks an optional number field when it holds a value.
  template <class T>
  void Field(std::string_view key, std::optional<T>* value, const Check& check = {}) {
    if (value->has_value()) Field(key, &**value, check);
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
  /// Checks every item's fields (keys reported as "key[i].field").
  template <class S>
  void SectionList(std::string_view key, std::vector<S>* value) {
    for (std::size_t i = 0; i < value->size(); ++i)
      Section(fmt::format("{}[{}]", key, i), &(*value)[i]);
  }
  /// Checks every entry (keys reported as "key.name.field"; scalar entries hold no range).
  template <class T>
  void Named(std::string_view key, NamedList<T>* value, const NameCheck& = {}) {
    if constexpr (std::is_class_v<T> && !std::is_same_v<T, std::string>)
      for (auto& [name, item] : *value) Section(std::string(key) + "." + name, &item);
  }
  /// As Named.
  template <class T>
  void RequiredNamed(std::string_view key, NamedList<T>* value, const NameCheck& check = {}) {
    Named(key, value, check);
  }
  /// Checks between fields are the reader's.
  void Require(bool, std::string_view, const std::string&) {}
  /// Checks between items are the reader's.
  void RequireAt(bool, const std::string&, const std::string&) {}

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

/// Reads *value from section with its Serialize and rejects unknown keys.
template <class S>
void ReadSection(ConfigReader& section, S* value) {
  ReadArchive a(&section);
  Serialize(&a, value);
  section.Finish();
}

}  // namespace evoball::config
