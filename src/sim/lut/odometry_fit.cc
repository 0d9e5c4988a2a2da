#include "sim/lut/odometry_fit.h"

#include <fmt/core.h>

#include <cmath>

#include "core/error.h"

namespace evoball::sim {

void WheelMovementsFromPoses(const Pose2& start, const Pose2& end, double wheel_base_m,
                             double* d_left_m, double* d_right_m, double* arc_m,
                             double* turn_rad) noexcept {
  const double c = std::cos(start.theta), s = std::sin(start.theta);
  const double gx = end.x - start.x, gy = end.y - start.y;
  const double dx = c * gx + s * gy;  // robot frame at the start: x forward, y left
  const double dy = -s * gx + c * gy;
  const double w = WrapAngle(end.theta - start.theta);
  // The arc of length L and turn w ends at L * (sx, sy); L by least squares on both components.
  double sx, sy;
  if (std::abs(w) < 1e-4) {
    const double w2 = w * w;
    sx = 1.0 - w2 / 6.0;
    sy = w * (0.5 - w2 / 24.0);
  } else {
    sx = std::sin(w) / w;
    sy = (1.0 - std::cos(w)) / w;
  }
  const double length = (dx * sx + dy * sy) / (sx * sx + sy * sy);
  *arc_m = length;
  *turn_rad = w;
  *d_left_m = length - 0.5 * w * wheel_base_m;
  *d_right_m = length + 0.5 * w * wheel_base_m;
}

OdometryFit FitOdometryTable(std::span<const OdometryLogRow> rows, const OdometryFitOptions& o,
                             const std::string& log_name) {
  constexpr int kN = world::kNumSpeedLevels;
  struct Acc {
    std::vector<double> left, right, arc, turn;
  };
  std::array<std::array<Acc, kN>, kN> acc;
  OdometryFit fit;
  fit.table.step_s = o.step_s;
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    const OdometryLogRow& a = rows[i];
    if (a.left < 0) continue;
    const double dt = rows[i + 1].t_s - a.t_s;
    if (std::abs(dt - o.step_s) > o.step_tolerance * o.step_s) {
      ++fit.steps_skipped;
      continue;
    }
    double dl, dr, arc, turn;
    WheelMovementsFromPoses(a.pose, rows[i + 1].pose, o.wheel_base_m, &dl, &dr, &arc, &turn);
    Acc& c = acc[static_cast<std::size_t>(a.left)][static_cast<std::size_t>(a.right)];
    c.left.push_back(dl);
    c.right.push_back(dr);
    c.arc.push_back(arc);
    c.turn.push_back(turn);
    ++fit.steps_used;
  }
  auto mean_sd = [](const std::vector<double>& v, double* mean, double* var) {
    double m = 0.0;
    for (double x : v) m += x;
    m /= static_cast<double>(v.size());
    double q = 0.0;
    for (double x : v) q += (x - m) * (x - m);
    *mean = m;
    *var = v.size() > 1 ? q / static_cast<double>(v.size() - 1) : 0.0;
  };
  // Variance the tracker adds to one wheel's movement: two independent poses each contribute
  // their along-track position noise and, through the turn, half the wheel base times their
  // heading noise.
  const double noise_var = 2.0 * o.tracker_sd_m * o.tracker_sd_m +
                           2.0 * std::pow(0.5 * o.wheel_base_m * o.tracker_sd_rad, 2);
  std::vector<std::string> missing;
  for (int l = 0; l < kN; ++l)
    for (int r = 0; r < kN; ++r) {
      const Acc& c = acc[static_cast<std::size_t>(l)][static_cast<std::size_t>(r)];
      OdometryCellFit& cell = fit.cells[static_cast<std::size_t>(l)][static_cast<std::size_t>(r)];
      cell.samples = static_cast<int>(c.left.size());
      if (cell.samples == 0) {
        missing.push_back(fmt::format("{} {}", l, r));
        continue;
      }
      world::WheelStats& e =
          fit.table.entries[static_cast<std::size_t>(l)][static_cast<std::size_t>(r)];
      double lv, rv, av, tv;
      mean_sd(c.left, &e.left_mean_m, &lv);
      mean_sd(c.right, &e.right_mean_m, &rv);
      mean_sd(c.arc, &cell.arc_mean_m, &av);
      mean_sd(c.turn, &cell.turn_mean_rad, &tv);
      cell.arc_sd_m = std::sqrt(av);
      cell.turn_sd_rad = std::sqrt(tv);
      if (cell.samples > 1 && noise_var > 0.0 && (lv < noise_var || rv < noise_var))
        fit.warnings.push_back(fmt::format(
            "command {} {}: the wheel spread ({:.4f} / {:.4f} mm) is below the tracker noise "
            "({:.4f} mm): sd set to 0",
            l, r, std::sqrt(lv) * 1e3, std::sqrt(rv) * 1e3, std::sqrt(noise_var) * 1e3));
      e.left_sd_m = std::sqrt(std::max(0.0, lv - noise_var));
      e.right_sd_m = std::sqrt(std::max(0.0, rv - noise_var));
      if (cell.samples < o.min_samples)
        fit.warnings.push_back(
            fmt::format("command {} {}: only {} step{} (fewer than {}): mean and sd are rough", l,
                        r, cell.samples, cell.samples == 1 ? "" : "s", o.min_samples));
    }
  if (!missing.empty())
    throw InputError(log_name, rows.empty() ? 0 : rows.front().line, "left,right",
                     fmt::format("{} of the 64 commands never occur in a usable step ({}{}); "
                                 "every command must be measured",
                                 missing.size(), missing.size() > 8 ? "first: " : "", [&] {
                                   std::string s;
                                   for (std::size_t k = 0; k < missing.size() && k < 8; ++k)
                                     s += (k ? ", " : "") + missing[k];
                                   return s;
                                 }()));
  return fit;
}

}  // namespace evoball::sim
