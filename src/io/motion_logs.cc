#include "io/motion_logs.h"

#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "core/error.h"
#include "io/files.h"

namespace evoball::io {
namespace {

std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string f;
  while (std::getline(in, f, ',')) {
    const auto a = f.find_first_not_of(" \t");
    const auto b = f.find_last_not_of(" \t");
    out.push_back(a == std::string::npos ? "" : f.substr(a, b - a + 1));
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// A CSV with a fixed set of columns in any order: '#' comments, blank lines and CRLF allowed.
class Table {
 public:
  Table(const std::string& path, const std::vector<std::string>& columns) : path_(path) {
    std::istringstream in(ReadFile(path));
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      const auto hash = line.find('#');
      if (hash != std::string::npos) line.erase(hash);
      if (line.find_first_not_of(" \t") == std::string::npos) continue;
      if (header_line_ == 0) {
        header_line_ = n;
        const std::vector<std::string> names = Fields(line);
        for (std::size_t i = 0; i < names.size(); ++i) {
          if (std::find(columns.begin(), columns.end(), names[i]) == columns.end())
            throw InputError(path, n, names[i],
                             fmt::format("unknown column (expected {})", fmt::join(columns, ",")));
          if (!index_.emplace(names[i], i).second)
            throw InputError(path, n, names[i], "column given twice");
        }
        for (const std::string& c : columns)
          if (!index_.count(c)) throw InputError(path, n, c, "missing column");
        width_ = names.size();
        continue;
      }
      std::vector<std::string> f = Fields(line);
      if (f.size() != width_)
        throw InputError(path, n, "",
                         fmt::format("ragged row: {} fields, the header has {}", f.size(), width_));
      rows_.push_back({n, std::move(f)});
    }
    if (header_line_ == 0) throw InputError(path, 0, "", "empty file (expected a header line)");
    if (rows_.empty()) throw InputError(path, 0, "", "no rows after the header");
  }
  std::size_t size() const { return rows_.size(); }
  int Line(std::size_t r) const { return rows_[r].first; }
  const std::string& Text(std::size_t r, const std::string& c) const {
    return rows_[r].second[index_.at(c)];
  }
  double Double(std::size_t r, const std::string& c) const {
    const std::string& t = Text(r, c);
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || end != t.c_str() + t.size() || !std::isfinite(v)) Bad(r, c, "a finite number");
    return v;
  }
  int Int(std::size_t r, const std::string& c, int lo, int hi) const {
    const std::string& t = Text(r, c);
    int v = 0;
    const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || p != t.data() + t.size() || v < lo || v > hi)
      Bad(r, c, fmt::format("an integer {}..{}", lo, hi));
    return v;
  }
  [[noreturn]] void Bad(std::size_t r, const std::string& c, const std::string& what) const {
    throw InputError(path_, Line(r), c, fmt::format("expected {}, got '{}'", what, Text(r, c)));
  }

 private:
  std::string path_;
  int header_line_ = 0;
  std::size_t width_ = 0;
  std::map<std::string, std::size_t> index_;
  std::vector<std::pair<int, std::vector<std::string>>> rows_;
};

}  // namespace

std::vector<sim::OdometryLogRow> ReadOdometryLog(const std::string& path) {
  const Table t(path, {"t_s", "x_m", "y_m", "theta_rad", "left", "right"});
  std::vector<sim::OdometryLogRow> rows;
  rows.reserve(t.size());
  for (std::size_t r = 0; r < t.size(); ++r) {
    sim::OdometryLogRow row;
    row.line = t.Line(r);
    row.t_s = t.Double(r, "t_s");
    row.pose = {t.Double(r, "x_m"), t.Double(r, "y_m"), t.Double(r, "theta_rad")};
    const bool none_l = t.Text(r, "left") == "-", none_r = t.Text(r, "right") == "-";
    if (none_l != none_r)
      throw InputError(path, row.line, none_l ? "right" : "left",
                       "must be '-' too: a row has both commands or neither");
    if (!none_l) {
      row.left = t.Int(r, "left", 0, world::kNumSpeedLevels - 1);
      row.right = t.Int(r, "right", 0, world::kNumSpeedLevels - 1);
    }
    if (!rows.empty() && !(row.t_s > rows.back().t_s))
      throw InputError(path, row.line, "t_s",
                       fmt::format("times must increase ({} after {})", row.t_s, rows.back().t_s));
    rows.push_back(row);
  }
  return rows;
}

std::string FormatOdometryLog(const std::vector<sim::OdometryLogRow>& rows) {
  std::string s = "t_s,x_m,y_m,theta_rad,left,right\n";
  for (const auto& r : rows) {
    if (r.left < 0)
      s += fmt::format("{},{},{},{},-,-\n", r.t_s, r.pose.x, r.pose.y, r.pose.theta);
    else
      s += fmt::format("{},{},{},{},{},{}\n", r.t_s, r.pose.x, r.pose.y, r.pose.theta, r.left,
                       r.right);
  }
  return s;
}

std::vector<sim::BallLogRow> ReadBallLog(const std::string& path) {
  const Table t(path, {"run", "t_s", "x_m", "y_m"});
  std::vector<sim::BallLogRow> rows;
  rows.reserve(t.size());
  std::map<std::string, int> runs;
  std::string current;
  for (std::size_t r = 0; r < t.size(); ++r) {
    sim::BallLogRow row;
    row.line = t.Line(r);
    const std::string& run = t.Text(r, "run");
    if (run.empty()) t.Bad(r, "run", "a run name");
    if (run != current) {
      if (runs.count(run))
        throw InputError(path, row.line, "run",
                         fmt::format("rows of run '{}' must be contiguous", run));
      runs.emplace(run, static_cast<int>(runs.size()));
      current = run;
    }
    row.run = runs.at(run);
    row.run_name = run;
    row.t_s = t.Double(r, "t_s");
    row.position = {t.Double(r, "x_m"), t.Double(r, "y_m")};
    if (!rows.empty() && rows.back().run == row.run && !(row.t_s > rows.back().t_s))
      throw InputError(
          path, row.line, "t_s",
          fmt::format("times must increase within a run ({} after {})", row.t_s, rows.back().t_s));
    rows.push_back(row);
  }
  return rows;
}

std::string FormatBallLog(const std::vector<sim::BallLogRow>& rows) {
  std::string s = "run,t_s,x_m,y_m\n";
  for (const auto& r : rows)
    s += fmt::format("{},{},{},{}\n", r.run_name.empty() ? std::to_string(r.run) : r.run_name,
                     r.t_s, r.position.x(), r.position.y());
  return s;
}

std::string FormatBallFitYaml(const sim::BallFit& fit, double inertia_factor,
                              const std::string& provenance, const std::string& log_name) {
  const auto bad = [&](const char* key, double v, const char* range) {
    throw InputError(log_name, 0, key,
                     fmt::format("the fitted value {:.4g} is outside the backend's range {}: "
                                 "check the log's walls, timing and protocol",
                                 v, range));
  };
  const sim::FitEstimate& crr = fit.rolling_resistance;
  if (!(crr.value > 0.0 && crr.value <= 1.0)) bad("ball_rolling_resistance", crr.value, "(0, 1]");
  std::string s = fmt::format(
      "# {}\n# {} runs; rolling deceleration {:.5f} m/s^2 (95% CI {:.5f} .. {:.5f}).\n"
      "# Intervals: 95% Student t over the independent pieces (docs/bullet.md).\n"
      "bullet:\n  ball_inertia_factor: {}\n"
      "  ball_rolling_resistance: {}  # 95% CI {:.5f} .. {:.5f}, {} free-rolling stretches\n",
      provenance, fit.runs, fit.deceleration_mps2.value, fit.deceleration_mps2.lo,
      fit.deceleration_mps2.hi, inertia_factor, crr.value, crr.lo, crr.hi, crr.pieces);
  if (fit.floor_friction.pieces > 0) {
    const sim::FitEstimate& mu = fit.floor_friction;
    if (!(mu.value > 0.0 && mu.value <= 10.0)) bad("ball_floor_friction", mu.value, "(0, 10]");
    s += fmt::format("  ball_floor_friction: {}  # 95% CI {:.4f} .. {:.4f}, {} sliding starts\n",
                     mu.value, mu.lo, mu.hi, mu.pieces);
  } else {
    s += "  # no sliding start in the log: ball_floor_friction keeps its default\n";
  }
  if (fit.restitution.pieces > 0) {
    const sim::FitEstimate& e = fit.restitution;
    if (!(e.value > 0.0 && e.value <= 1.0)) bad("ball_wall_restitution", e.value, "(0, 1]");
    s += fmt::format("  ball_wall_restitution: {}  # 95% CI {:.4f} .. {:.4f}, {} bounces\n",
                     e.value, e.lo, e.hi, e.pieces);
  } else {
    s += "  # no usable wall bounce in the log: ball_wall_restitution keeps its default\n";
  }
  return s;
}

}  // namespace evoball::io
