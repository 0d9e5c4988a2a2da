// Plain-text table files: tokenising, strict parsing with file:line:key errors, reproducible
// formatting, and the Nolfi sample importer. Formats: docs/formats.md.

#include "io/tables.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <optional>
#include <vector>

#include "config/project_path.h"
#include "core/error.h"
#include "io/files.h"

namespace evoball::io {
namespace {

/// One non-empty, non-comment line split at whitespace.
struct Line {
  int number = 0;                        ///< 1-based line number
  std::vector<std::string_view> tokens;  ///< whitespace-separated tokens
  std::string_view rest;                 ///< the text after the first token, trimmed
};

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/// Splits text into lines of tokens, skipping blank lines and `#` comments.
std::vector<Line> Tokenise(std::string_view text) {
  std::vector<Line> lines;
  int number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view raw = text.substr(pos, end - pos);
    ++number;
    pos = end + 1;
    const std::size_t hash = raw.find('#');
    if (hash != std::string_view::npos) raw = raw.substr(0, hash);
    Line line;
    line.number = number;
    std::size_t i = 0;
    while (i < raw.size()) {
      while (i < raw.size() && IsSpace(raw[i])) ++i;
      const std::size_t start = i;
      while (i < raw.size() && !IsSpace(raw[i])) ++i;
      if (i > start) line.tokens.push_back(raw.substr(start, i - start));
    }
    if (!line.tokens.empty()) {
      std::size_t r = raw.find(line.tokens[0]) + line.tokens[0].size();
      while (r < raw.size() && IsSpace(raw[r])) ++r;
      std::size_t e = raw.size();
      while (e > r && IsSpace(raw[e - 1])) --e;
      line.rest = raw.substr(r, e - r);
      lines.push_back(std::move(line));
    }
    if (end == text.size()) break;
  }
  return lines;
}

double ToDouble(std::string_view token, const std::string& name, int line, const std::string& key) {
  double v = 0.0;
  const auto [p, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || p != token.data() + token.size() || !std::isfinite(v))
    throw InputError(name, line, key, fmt::format("'{}' is not a finite number", token));
  return v;
}

int ToInt(std::string_view token, const std::string& name, int line, const std::string& key) {
  int v = 0;
  const auto [p, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || p != token.data() + token.size())
    throw InputError(name, line, key, fmt::format("'{}' is not an integer", token));
  return v;
}

/// The key-value header of a table: magic line, then `key value` lines up to `data`.
class Header {
 public:
  Header(const std::vector<Line>& lines, const std::string& name, std::string_view magic,
         std::vector<std::string> known)
      : lines_(lines), name_(name), known_(std::move(known)) {
    if (lines.empty())
      throw InputError(name, 0, "", fmt::format("empty table file (expected '{} 1')", magic));
    const Line& first = lines[0];
    if (first.tokens[0] != magic)
      throw InputError(name, first.number, "",
                       fmt::format("not a table of this kind: expected '{} 1' first", magic));
    if (first.tokens.size() != 2 || first.tokens[1] != "1")
      throw InputError(name, first.number, std::string(magic), "unsupported version (expected 1)");
    std::size_t i = 1;
    for (; i < lines.size(); ++i) {
      const Line& l = lines[i];
      const std::string key(l.tokens[0]);
      if (key == "data") {
        data_begin_ = i + 1;
        data_line_ = l.number;
        return;
      }
      bool ok = false;
      for (const auto& k : known_) ok = ok || k == key;
      if (!ok) {
        std::string list;
        for (const auto& k : known_) list += (list.empty() ? "" : ", ") + k;
        throw InputError(name, l.number, key, fmt::format("unknown key (known: {}, data)", list));
      }
      if (l.tokens.size() < 2) throw InputError(name, l.number, key, "has no value");
      for (const auto& e : entries_)
        if (e.key == key) throw InputError(name, l.number, key, "given twice");
      entries_.push_back({key, l.rest, l.number, l.tokens.size() == 2 ? l.tokens[1] : l.rest});
    }
    throw InputError(name, lines.back().number, "data", "missing 'data' line before the rows");
  }

  /// A required numeric value.
  double Number(const std::string& key) const {
    const Entry& e = Get(key);
    return ToDouble(e.single, name_, e.line, key);
  }
  /// A required integer value.
  int Integer(const std::string& key) const {
    const Entry& e = Get(key);
    return ToInt(e.single, name_, e.line, key);
  }
  /// An optional text value (the rest of the line).
  std::string Text(const std::string& key) const {
    for (const auto& e : entries_)
      if (e.key == key) return std::string(e.rest);
    return {};
  }
  /// Line of a key (for range errors).
  int LineOf(const std::string& key) const { return Get(key).line; }
  /// Index of the first data row in the token lines.
  std::size_t data_begin() const { return data_begin_; }
  /// Line number of the `data` line.
  int data_line() const { return data_line_; }

 private:
  struct Entry {
    std::string key;
    std::string_view rest;
    int line;
    std::string_view single;
  };
  const Entry& Get(const std::string& key) const {
    for (const auto& e : entries_)
      if (e.key == key) return e;
    throw InputError(name_, lines_.empty() ? 0 : lines_[0].number, key, "is required");
  }

  const std::vector<Line>& lines_;
  const std::string& name_;
  std::vector<std::string> known_;
  std::vector<Entry> entries_;
  std::size_t data_begin_ = 0;
  int data_line_ = 0;
};

/// Checks the data block has exactly `rows` rows of `columns` tokens.
void CheckRows(const std::vector<Line>& lines, const Header& h, std::size_t rows,
               std::size_t columns, const std::string& name) {
  const std::size_t have = lines.size() - h.data_begin();
  if (have < rows) {
    const int last = have == 0 ? h.data_line() : lines.back().number;
    throw InputError(name, last, "data",
                     fmt::format("expected {} data rows, found {}", rows, have));
  }
  if (have > rows)
    throw InputError(name, lines[h.data_begin() + rows].number, "data",
                     fmt::format("more than the expected {} data rows", rows));
  for (std::size_t i = 0; i < rows; ++i) {
    const Line& l = lines[h.data_begin() + i];
    if (l.tokens.size() != columns)
      throw InputError(name, l.number, "data",
                       fmt::format("expected {} columns, found {}", columns, l.tokens.size()));
  }
}

std::string Column(int c, const char* const* names) { return names[c]; }

/// The longest control step an odometry table may describe, s.
constexpr double kMaxStepS = 10.0;
/// The fastest a wheel of a table's robot may move, m/s (a Khepera's top speed is 1 m/s).
constexpr double kMaxWheelSpeedMps = 1.0;
/// The largest first distance and distance step of an IR table, mm (the pitch is 2 m long).
constexpr double kMaxIrDistanceMm = 10000.0;

constexpr const char* kIrColumns[] = {"distance_mm", "angle_deg", "s0", "s1", "s2",
                                      "s3",          "s4",        "s5", "s6", "s7"};
constexpr const char* kNoiseColumns[] = {"reading_lo", "reading_hi", "sd"};
constexpr const char* kOdoColumns[] = {"left",       "right",         "left_mean_mm",
                                       "left_sd_mm", "right_mean_mm", "right_sd_mm"};

}  // namespace

world::IrObjectTable ParseIrObjectTable(std::string_view text, const std::string& name) {
  const std::vector<Line> lines = Tokenise(text);
  const Header h(lines, name, "evoball_ir_table",
                 {"object", "source", "first_distance_mm", "distance_step_mm", "num_distances",
                  "num_angles", "num_sensors"});
  world::IrObjectTable t;
  const double first_mm = h.Number("first_distance_mm");
  const double step_mm = h.Number("distance_step_mm");
  t.num_distances = h.Integer("num_distances");
  t.num_angles = h.Integer("num_angles");
  const int sensors = h.Integer("num_sensors");
  if (!(first_mm >= 0.0 && first_mm <= kMaxIrDistanceMm))
    throw InputError(name, h.LineOf("first_distance_mm"), "first_distance_mm",
                     fmt::format("must be in [0, {:g}] mm", kMaxIrDistanceMm));
  if (!(step_mm > 0.0 && step_mm <= kMaxIrDistanceMm))
    throw InputError(name, h.LineOf("distance_step_mm"), "distance_step_mm",
                     fmt::format("must be in (0, {:g}] mm", kMaxIrDistanceMm));
  if (t.num_distances < 1 || t.num_distances > 100000)
    throw InputError(name, h.LineOf("num_distances"), "num_distances", "must be in 1..100000");
  if (t.num_angles < 1 || t.num_angles > 3600)
    throw InputError(name, h.LineOf("num_angles"), "num_angles", "must be in 1..3600");
  if (sensors != world::kNumIr)
    throw InputError(name, h.LineOf("num_sensors"), "num_sensors",
                     fmt::format("must be {} (the Khepera's sensors)", world::kNumIr));
  t.first_distance_m = first_mm * 1e-3;
  t.distance_step_m = step_mm * 1e-3;
  const std::size_t rows = static_cast<std::size_t>(t.num_distances) * t.num_angles;
  CheckRows(lines, h, rows, 2 + world::kNumIr, name);
  t.readings.resize(rows * world::kNumIr);
  for (std::size_t i = 0; i < rows; ++i) {
    const Line& l = lines[h.data_begin() + i];
    const int d = static_cast<int>(i / t.num_angles), a = static_cast<int>(i % t.num_angles);
    const double dist = ToDouble(l.tokens[0], name, l.number, kIrColumns[0]);
    const double ang = ToDouble(l.tokens[1], name, l.number, kIrColumns[1]);
    const double want_d = first_mm + d * step_mm, want_a = a * 360.0 / t.num_angles;
    if (std::abs(dist - want_d) > 1e-3)
      throw InputError(name, l.number, kIrColumns[0],
                       fmt::format("row {} should be at {:g} mm, found {:g}", i, want_d, dist));
    if (std::abs(ang - want_a) > 1e-3)
      throw InputError(name, l.number, kIrColumns[1],
                       fmt::format("row {} should be at {:g} deg, found {:g}", i, want_a, ang));
    for (int s = 0; s < world::kNumIr; ++s) {
      const double v = ToDouble(l.tokens[2 + s], name, l.number, Column(2 + s, kIrColumns));
      if (v < 0.0 || v > 1.0)
        throw InputError(name, l.number, Column(2 + s, kIrColumns),
                         fmt::format("reading {:g} outside [0, 1]", v));
      t.readings[i * world::kNumIr + s] = static_cast<float>(v);
    }
  }
  return t;
}

world::IrNoiseTable ParseIrNoiseTable(std::string_view text, const std::string& name) {
  const std::vector<Line> lines = Tokenise(text);
  const Header h(lines, name, "evoball_ir_noise", {"source", "num_buckets"});
  const int n = h.Integer("num_buckets");
  if (n < 1 || n > 10000)
    throw InputError(name, h.LineOf("num_buckets"), "num_buckets", "must be in 1..10000");
  CheckRows(lines, h, n, 3, name);
  world::IrNoiseTable t;
  t.sd_by_bucket.resize(n);
  for (int b = 0; b < n; ++b) {
    const Line& l = lines[h.data_begin() + b];
    const double lo = ToDouble(l.tokens[0], name, l.number, kNoiseColumns[0]);
    const double hi = ToDouble(l.tokens[1], name, l.number, kNoiseColumns[1]);
    const double sd = ToDouble(l.tokens[2], name, l.number, kNoiseColumns[2]);
    if (std::abs(lo - static_cast<double>(b) / n) > 1e-4)
      throw InputError(
          name, l.number, kNoiseColumns[0],
          fmt::format("bucket {} should start at {:g}", b, static_cast<double>(b) / n));
    if (std::abs(hi - static_cast<double>(b + 1) / n) > 1e-4)
      throw InputError(name, l.number, kNoiseColumns[1],
                       fmt::format("bucket {} should end at {:g}", b, (b + 1.0) / n));
    if (sd < 0.0) throw InputError(name, l.number, kNoiseColumns[2], "negative sd");
    if (sd > 1.0)
      throw InputError(name, l.number, kNoiseColumns[2],
                       fmt::format("sd {:g} is larger than the whole reading range [0, 1]", sd));
    t.sd_by_bucket[b] = static_cast<float>(sd);
  }
  return t;
}

world::OdometryTable ParseOdometryTable(std::string_view text, const std::string& name) {
  const std::vector<Line> lines = Tokenise(text);
  const Header h(lines, name, "evoball_odometry", {"source", "step_s"});
  world::OdometryTable t;
  t.step_s = h.Number("step_s");
  if (!(t.step_s > 0.0 && t.step_s <= kMaxStepS))
    throw InputError(name, h.LineOf("step_s"), "step_s",
                     fmt::format("{:g} s is outside (0, {:g}] s", t.step_s, kMaxStepS));
  // no wheel moves faster than kMaxWheelSpeedMps: bounds every mean and sd of a step.
  const double max_mm = kMaxWheelSpeedMps * t.step_s * 1e3;
  constexpr int kN = world::kNumSpeedLevels;
  CheckRows(lines, h, kN * kN, 6, name);
  for (int i = 0; i < kN * kN; ++i) {
    const Line& l = lines[h.data_begin() + i];
    const int left = ToInt(l.tokens[0], name, l.number, kOdoColumns[0]);
    const int right = ToInt(l.tokens[1], name, l.number, kOdoColumns[1]);
    if (left != i / kN)
      throw InputError(name, l.number, kOdoColumns[0],
                       fmt::format("row {} should have left level {}", i, i / kN));
    if (right != i % kN)
      throw InputError(name, l.number, kOdoColumns[1],
                       fmt::format("row {} should have right level {}", i, i % kN));
    double v[4];
    for (int c = 0; c < 4; ++c) {
      v[c] = ToDouble(l.tokens[2 + c], name, l.number, kOdoColumns[2 + c]);
      const bool sd = c % 2 == 1;
      if (sd && v[c] < 0.0) throw InputError(name, l.number, kOdoColumns[2 + c], "negative sd");
      if (std::abs(v[c]) > max_mm)
        throw InputError(
            name, l.number, kOdoColumns[2 + c],
            fmt::format("{:g} mm is outside [{:g}, {:g}] mm: no wheel moves faster "
                        "than {:g} m/s ({:g} mm in a step of {:g} s)",
                        v[c], sd ? 0.0 : -max_mm, max_mm, kMaxWheelSpeedMps, max_mm, t.step_s));
    }
    t.entries[left][right] = {v[0] * 1e-3, v[1] * 1e-3, v[2] * 1e-3, v[3] * 1e-3};
  }
  return t;
}

std::string FormatIrObjectTable(const world::IrObjectTable& t, std::string_view object,
                                std::string_view source) {
  std::string out;
  out.reserve(64 + t.readings.size() * 9 + t.readings.size() / world::kNumIr * 16);
  fmt::format_to(std::back_inserter(out),
                 "evoball_ir_table 1\n# IR mean readings (0..1) by distance (body surface to "
                 "object surface) and bearing (counter-clockwise from the heading).\n"
                 "object {}\nsource {}\nfirst_distance_mm {:g}\ndistance_step_mm {:g}\n"
                 "num_distances {}\nnum_angles {}\nnum_sensors {}\n"
                 "# distance_mm angle_deg s0 s1 s2 s3 s4 s5 s6 s7\ndata\n",
                 object, source, t.first_distance_m * 1e3, t.distance_step_m * 1e3, t.num_distances,
                 t.num_angles, world::kNumIr);
  for (int d = 0; d < t.num_distances; ++d)
    for (int a = 0; a < t.num_angles; ++a) {
      fmt::format_to(std::back_inserter(out), "{:g} {:g}",
                     std::round((t.first_distance_m + d * t.distance_step_m) * 1e6) / 1e3,
                     std::round(a * 360.0 / t.num_angles * 1e3) / 1e3);
      const float* r =
          &t.readings[(static_cast<std::size_t>(d) * t.num_angles + a) * world::kNumIr];
      for (int s = 0; s < world::kNumIr; ++s)
        fmt::format_to(std::back_inserter(out), " {:.6f}", r[s]);
      out.push_back('\n');
    }
  return out;
}

std::string FormatIrNoiseTable(const world::IrNoiseTable& t, std::string_view source) {
  const int n = static_cast<int>(t.sd_by_bucket.size());
  std::string out = fmt::format(
      "evoball_ir_noise 1\n# IR noise: standard deviation of a reading by reading bucket.\n"
      "source {}\nnum_buckets {}\n# reading_lo reading_hi sd\ndata\n",
      source, n);
  for (int b = 0; b < n; ++b)
    fmt::format_to(std::back_inserter(out), "{:.4f} {:.4f} {:.6f}\n", static_cast<double>(b) / n,
                   (b + 1.0) / n, t.sd_by_bucket[b]);
  return out;
}

std::string FormatOdometryTable(const world::OdometryTable& t, std::string_view source) {
  std::string out = fmt::format(
      "evoball_odometry 1\n# Wheel movement per control step for each (left, right) speed-level "
      "index, mm.\nsource {}\nstep_s {:g}\n"
      "# left right left_mean_mm left_sd_mm right_mean_mm right_sd_mm\ndata\n",
      source, t.step_s);
  for (int l = 0; l < world::kNumSpeedLevels; ++l)
    for (int r = 0; r < world::kNumSpeedLevels; ++r) {
      const world::WheelStats& e = t.entries[l][r];
      fmt::format_to(std::back_inserter(out), "{} {} {:.5f} {:.5f} {:.5f} {:.5f}\n", l, r,
                     e.left_mean_m * 1e3, e.left_sd_m * 1e3, e.right_mean_m * 1e3,
                     e.right_sd_m * 1e3);
    }
  return out;
}

world::IrObjectTable ReadIrObjectTable(const std::string& path) {
  return ParseIrObjectTable(ReadFile(path), path);
}
world::IrNoiseTable ReadIrNoiseTable(const std::string& path) {
  return ParseIrNoiseTable(ReadFile(path), path);
}
world::OdometryTable ReadOdometryTable(const std::string& path) {
  return ParseOdometryTable(ReadFile(path), path);
}

world::OdometryTable ReadOdometryTable(const std::string& path, double control_step_s) {
  const std::string text = ReadFile(path);
  world::OdometryTable t = ParseOdometryTable(text, path);
  if (std::abs(t.step_s - control_step_s) > 1e-6 * control_step_s) {
    const std::vector<Line> lines = Tokenise(text);
    int line = 0;
    for (const Line& l : lines)
      if (l.tokens[0] == "step_s") line = l.number;
    throw InputError(path, line, "step_s",
                     fmt::format("the table was measured with control steps of {:g} s, but the "
                                 "config's world.robot.control_step_s is {:g} s (measure a table "
                                 "for that step with evoball calibrate, or use the table's step)",
                                 t.step_s, control_step_s));
  }
  return t;
}

world::IrTables ReadIrTables(const config::TablePaths& paths) {
  world::IrTables t;
  t.wall = ReadForKey("tables.ir_wall",
                      [&] { return ReadIrObjectTable(config::ResolveProjectPath(paths.ir_wall)); });
  t.ball = ReadForKey("tables.ir_ball",
                      [&] { return ReadIrObjectTable(config::ResolveProjectPath(paths.ir_ball)); });
  t.noise = ReadForKey("tables.ir_noise", [&] {
    return ReadIrNoiseTable(config::ResolveProjectPath(paths.ir_noise));
  });
  return t;
}

world::IrObjectTable ParseNolfiSample(std::string_view text, const std::string& name) {
  const std::vector<Line> lines = Tokenise(text);
  if (lines.empty()) throw InputError(name, 0, "", "empty sample file");
  const Line& head = lines[0];
  if (head.tokens.size() != 5)
    throw InputError(name, head.number, "header",
                     "expected 5 integers 'nsensors nangles ndistances initdist distinterval'");
  static constexpr const char* kHead[] = {"nsensors", "nangles", "ndistances", "initdist",
                                          "distinterval"};
  int hv[5];
  for (int i = 0; i < 5; ++i) hv[i] = ToInt(head.tokens[i], name, head.number, kHead[i]);
  if (hv[0] != world::kNumIr)
    throw InputError(name, head.number, "nsensors", fmt::format("must be {}", world::kNumIr));
  if (hv[1] < 1 || hv[1] > 3600)
    throw InputError(name, head.number, "nangles", "must be in 1..3600");
  if (hv[2] < 1 || hv[2] > 100000)
    throw InputError(name, head.number, "ndistances", "must be in 1..100000");
  if (hv[3] < 0) throw InputError(name, head.number, "initdist", "must be >= 0");
  if (hv[4] < 1) throw InputError(name, head.number, "distinterval", "must be >= 1");
  world::IrObjectTable t;
  t.num_angles = hv[1];
  t.num_distances = hv[2];
  t.first_distance_m = hv[3] * 1e-3;
  t.distance_step_m = hv[4] * 1e-3;
  t.readings.assign(static_cast<std::size_t>(t.num_distances) * t.num_angles * world::kNumIr, 0);
  std::size_t i = 1;
  for (int d = 0; d < t.num_distances; ++d) {
    if (i >= lines.size())
      throw InputError(name, lines.back().number, "TURN",
                       fmt::format("file ends before block 'TURN {}'", d));
    const Line& turn = lines[i++];
    if (turn.tokens[0] != "TURN" || turn.tokens.size() != 2)
      throw InputError(name, turn.number, "TURN", fmt::format("expected 'TURN {}'", d));
    if (ToInt(turn.tokens[1], name, turn.number, "TURN") != d)
      throw InputError(name, turn.number, "TURN", fmt::format("expected block 'TURN {}'", d));
    for (int k = 0; k < t.num_angles; ++k) {
      if (i >= lines.size())
        throw InputError(
            name, lines.back().number, "TURN",
            fmt::format("block {} ends after {} of {} orientations", d, k, t.num_angles));
      const Line& l = lines[i++];
      if (l.tokens.size() != world::kNumIr)
        throw InputError(
            name, l.number, fmt::format("TURN {} orientation {}", d, k),
            fmt::format("expected {} readings, found {}", world::kNumIr, l.tokens.size()));
      const int a = (t.num_angles - k) % t.num_angles;  // clockwise k -> counter-clockwise
      for (int s = 0; s < world::kNumIr; ++s) {
        const std::string key = fmt::format("TURN {} orientation {} sensor {}", d, k, s);
        const double v = ToDouble(l.tokens[s], name, l.number, key);
        if (v < 0.0 || v > 1.0)
          throw InputError(name, l.number, key, fmt::format("reading {:g} outside [0, 1]", v));
        t.readings[(static_cast<std::size_t>(d) * t.num_angles + a) * world::kNumIr + s] =
            static_cast<float>(v);
      }
    }
  }
  if (i < lines.size() && lines[i].tokens.size() == 1 && lines[i].tokens[0] == "END") ++i;
  if (i < lines.size())
    throw InputError(name, lines[i].number, "", "unexpected content after the last block");
  return t;
}

}  // namespace evoball::io
