#include "sim/bullet/ball_fit.h"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace evoball::sim {
namespace {

// Least squares y ~ sum_j c_j f_j(t) for up to three basis functions; false when singular.
template <int N, typename Basis>
bool LinearFit(std::span<const double> t, std::span<const double> y, Basis basis,
               std::array<double, N>* coef, double* sse) {
  std::array<std::array<double, N + 1>, N> m{};
  for (std::size_t i = 0; i < t.size(); ++i) {
    const std::array<double, N> f = basis(t[i]);
    for (int a = 0; a < N; ++a) {
      for (int b = 0; b < N; ++b) m[a][b] += f[a] * f[b];
      m[a][N] += f[a] * y[i];
    }
  }
  for (int c = 0; c < N; ++c) {  // Gauss-Jordan with partial pivoting
    int p = c;
    for (int r = c + 1; r < N; ++r)
      if (std::abs(m[r][c]) > std::abs(m[p][c])) p = r;
    if (std::abs(m[p][c]) < 1e-300) return false;
    std::swap(m[p], m[c]);
    for (int r = 0; r < N; ++r) {
      if (r == c) continue;
      const double k = m[r][c] / m[c][c];
      for (int q = c; q <= N; ++q) m[r][q] -= k * m[c][q];
    }
  }
  for (int a = 0; a < N; ++a) (*coef)[a] = m[a][N] / m[a][a];
  double s = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const std::array<double, N> f = basis(t[i]);
    double v = 0.0;
    for (int a = 0; a < N; ++a) v += (*coef)[a] * f[a];
    s += (y[i] - v) * (y[i] - v);
  }
  *sse = s;
  return true;
}

// y = c0 + c1 t + c2 t^2.
bool Quadratic(std::span<const double> t, std::span<const double> y, std::array<double, 3>* c,
               double* sse) {
  return LinearFit<3>(
      t, y,
      [](double x) {
        return std::array<double, 3>{1.0, x, x * x};
      },
      c, sse);
}

// A straight run along s: sliding at deceleration b until ts (a ball launched without spin),
// rolling at deceleration a until it stops at T, at rest after. For fixed ts and T the
// position is linear in (s0, V, b, a); ts = 0 drops b.
struct RollFit {
  double a = 0.0;        // rolling deceleration, m/s^2
  double b = 0.0;        // sliding deceleration, m/s^2 (0 without a slide)
  double slide_s = 0.0;  // sliding time from the first position, s
  double sse = 0.0;      // residual
};

constexpr double kSlideStepS = 0.0005;  // grid of a sliding start's end, s
constexpr double kMaxSlideS = 0.25;     // longest sliding start searched, s

RollFit FitRoll(std::span<const double> t, std::span<const double> s) {
  const double span_s = t.back() - t.front();
  std::vector<double> tau(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) tau[i] = t[i] - t.front();
  const auto fit = [&](double ts, double T) {
    RollFit r;
    r.sse = std::numeric_limits<double>::infinity();
    const auto pos = [&](double x) {
      x = std::min(x, T);
      const double slide = std::min(x, ts), roll = std::max(0.0, x - ts);
      // s = s0 + V x - b (slide^2 / 2 + ts roll) - a roll^2 / 2
      return std::array<double, 4>{1.0, x, -(0.5 * slide * slide + ts * roll), -0.5 * roll * roll};
    };
    if (ts <= 0.0) {
      std::array<double, 3> c{};
      double sse = 0.0;
      if (LinearFit<3>(
              tau, s,
              [&](double x) {
                const auto f = pos(x);
                return std::array<double, 3>{f[0], f[1], f[3]};
              },
              &c, &sse))
        r = {c[2], 0.0, 0.0, sse};
    } else {
      std::array<double, 4> c{};
      double sse = 0.0;
      if (LinearFit<4>(tau, s, pos, &c, &sse) && c[2] > c[3]) r = {c[3], c[2], ts, sse};
    }
    return r;
  };
  // The stop time on a log grid (no slide), then the slide's end on a fine grid at that stop
  // time, then the stop time again.
  constexpr int kGrid = 120;
  const auto best_stop = [&](double ts, double* T_out) {
    RollFit best;
    best.sse = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= kGrid; ++k) {
      const double T = span_s * 0.02 * std::pow(1000.0, static_cast<double>(k) / kGrid);
      const RollFit r = fit(ts, T);
      if (r.sse < best.sse) {
        best = r;
        *T_out = T;
      }
    }
    return best;
  };
  double T = span_s;
  const RollFit rolling = best_stop(0.0, &T);
  RollFit sliding;
  sliding.sse = std::numeric_limits<double>::infinity();
  for (double ts = kSlideStepS; ts <= std::min(kMaxSlideS, 0.5 * span_s); ts += kSlideStepS) {
    const RollFit r = fit(ts, T);
    if (r.sse < sliding.sse) sliding = r;
  }
  if (std::isfinite(sliding.sse)) sliding = best_stop(sliding.slide_s, &T);
  // The slide is kept only when it earns its two extra parameters (BIC).
  const double n = static_cast<double>(t.size());
  const auto bic = [n](double sse, int k) {
    return n * std::log(std::max(sse, 1e-300) / n) + k * std::log(n);
  };
  if (std::isfinite(sliding.sse) && bic(sliding.sse, 6) < bic(rolling.sse, 4)) return sliding;
  return rolling;
}

constexpr double kPostWindowS = 0.4;    // rebound positions fitted, s after the first
constexpr double kBreakStepS = 0.0005;  // grid of the end of the flight, s
constexpr int kBreakSteps = 200;        // up to 100 ms of flight

struct Wall {
  Vec2 normal;  // into the pitch
  double offset;
  double Distance(const Vec2& p) const { return normal.dot(p) - offset; }
};

}  // namespace

double StudentT975(int df) noexcept {
  static constexpr std::array<double, 30> kT{
      12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
      2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
      2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (df < 1) return std::numeric_limits<double>::infinity();
  if (df <= 30) return kT[static_cast<std::size_t>(df - 1)];
  return 1.95996 + 2.4 / df;
}

FitEstimate PoolEstimates(std::span<const double> v) {
  FitEstimate e;
  e.pieces = static_cast<int>(v.size());
  if (v.empty()) return e;
  double m = 0.0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  double q = 0.0;
  for (double x : v) q += (x - m) * (x - m);
  const double half =
      v.size() > 1 ? StudentT975(e.pieces - 1) * std::sqrt(q / (v.size() - 1) / v.size()) : 0.0;
  e.value = m;
  e.lo = m - half;
  e.hi = m + half;
  return e;
}

BallFit FitBallLog(std::span<const BallLogRow> rows, const BallFitOptions& o,
                   const std::string& log_name) {
  BallFit fit;
  const std::array<Wall, 4> walls{Wall{{1, 0}, 0.0}, Wall{{-1, 0}, -o.pitch_length_m},
                                  Wall{{0, 1}, 0.0}, Wall{{0, -1}, -o.pitch_width_m}};
  constexpr std::array<const char*, 4> kWallName{"x = 0", "x = length", "y = 0", "y = width"};
  struct Bounce {
    int wall;
    std::size_t index;  // closest approach, within the run
  };
  struct Run {
    std::vector<double> t;
    std::vector<Vec2> p;
    int line = 0;
    std::string name;
    std::vector<Bounce> bounces;
  };
  std::vector<Run> runs;
  int current = -1;
  for (const BallLogRow& r : rows) {
    if (runs.empty() || r.run != current) {
      runs.emplace_back();
      runs.back().line = r.line;
      runs.back().name = r.run_name.empty() ? std::to_string(r.run) : r.run_name;
      current = r.run;
    }
    runs.back().t.push_back(r.t_s);
    runs.back().p.push_back(r.position);
  }
  fit.runs = static_cast<int>(runs.size());
  const double near = o.ball_radius_m + o.contact_margin_m;

  // Bounces: the closest approach within each stretch of positions near one wall.
  for (Run& run : runs) {
    const std::size_t n = run.t.size();
    for (int w = 0; w < 4; ++w) {
      std::size_t i = 0;
      while (i < n) {
        if (walls[static_cast<std::size_t>(w)].Distance(run.p[i]) >= near) {
          ++i;
          continue;
        }
        std::size_t j = i, best = i;
        while (j < n && walls[static_cast<std::size_t>(w)].Distance(run.p[j]) < near) {
          if (walls[static_cast<std::size_t>(w)].Distance(run.p[j]) <
              walls[static_cast<std::size_t>(w)].Distance(run.p[best]))
            best = j;
          ++j;
        }
        if (best >= 3 && best + 4 < n)
          run.bounces.push_back({w, best});
        else
          fit.warnings.push_back(fmt::format(
              "run '{}': contact with the wall {} at t = {:.3f} s skipped (too few positions "
              "before or after it)",
              run.name, kWallName[static_cast<std::size_t>(w)], run.t[best]));
        i = j;
      }
    }
    std::sort(run.bounces.begin(), run.bounces.end(),
              [](const Bounce& a, const Bounce& b) { return a.index < b.index; });
  }

  // Free rolling: from the start of each run to its first bounce (or its end).
  std::vector<double> decel, slides;
  for (const Run& run : runs) {
    const std::size_t end = run.bounces.empty() ? run.t.size() : run.bounces.front().index;
    if (static_cast<int>(end) < o.min_rolling_points) {
      fit.warnings.push_back(fmt::format(
          "run '{}': {} positions before the first bounce, fewer than {}: no rolling estimate",
          run.name, end, o.min_rolling_points));
      continue;
    }
    // The direction of travel: first to last position of the segment.
    Vec2 u = run.p[end - 1] - run.p[0];
    if (u.norm() < 1e-6) {
      fit.warnings.push_back(fmt::format("run '{}': the ball does not move", run.name));
      continue;
    }
    u /= u.norm();
    std::vector<double> s(end);
    for (std::size_t i = 0; i < end; ++i) s[i] = u.dot(run.p[i] - run.p[0]);
    const RollFit r = FitRoll({run.t.data(), end}, s);
    if (!(r.a > 0.0)) {
      fit.warnings.push_back(fmt::format(
          "run '{}': the ball does not slow down (a = {:.4g}): skipped", run.name, r.a));
      continue;
    }
    decel.push_back(r.a);
    if (r.slide_s > 0.0) {
      slides.push_back(r.b / o.gravity_mps2);
      fit.slides.push_back({static_cast<int>(&run - runs.data()), r.slide_s, r.b});
    }
  }
  if (decel.empty())
    throw InputError(log_name, runs.empty() ? 0 : runs.front().line, "",
                     fmt::format("no free-rolling segment of at least {} positions: the rolling "
                                 "deceleration cannot be estimated",
                                 o.min_rolling_points));
  fit.segment_decelerations = decel;
  fit.deceleration_mps2 = PoolEstimates(decel);
  const double a_roll = fit.deceleration_mps2.value;
  const double k = o.inertia_factor;
  std::vector<double> crr;
  for (double a : decel) crr.push_back(a * (1.0 + k) / o.gravity_mps2);
  fit.rolling_resistance = PoolEstimates(crr);
  fit.floor_friction = PoolEstimates(slides);

  // Bounces: the approach (rolling, a quadratic in time of the wall distance) meets the
  // rebound (sliding: a quadratic whose curvature is the friction deceleration), which is
  // followed by rolling at a_roll until rest. The sliding time is the split that fits best.
  std::vector<double> es;
  for (const Run& run : runs) {
    for (std::size_t b = 0; b < run.bounces.size(); ++b) {
      const Bounce& bo = run.bounces[b];
      const Wall& wall = walls[static_cast<std::size_t>(bo.wall)];
      const std::size_t from = b == 0 ? 0 : run.bounces[b - 1].index + 1;
      const std::size_t to = b + 1 < run.bounces.size() ? run.bounces[b + 1].index : run.t.size();
      const double t0 = run.t[bo.index];
      std::vector<double> ta, da, tb, db;
      for (std::size_t i = from; i < bo.index; ++i) {
        ta.push_back(run.t[i] - t0);
        da.push_back(wall.Distance(run.p[i]));
      }
      for (std::size_t i = bo.index + 1; i < to; ++i) {
        tb.push_back(run.t[i] - t0);
        db.push_back(wall.Distance(run.p[i]));
      }
      std::array<double, 3> qa{};
      double sse_a = 0.0;
      if (b > 0 || ta.size() < 4 || !Quadratic(ta, da, &qa, &sse_a)) {
        if (b > 0)
          fit.warnings.push_back(fmt::format(
              "run '{}': bounce at t = {:.3f} s skipped (only a run's first bounce is fitted: "
              "the approach must be free rolling)",
              run.name, t0));
        continue;
      }
      // After the impact: free flight at the rebound speed V until t1 (bullet's wall friction
      // lifts the ball off the floor; 0 for a ball that stays down), a jump in speed on landing,
      // sliding at mu g (mu from the sliding starts) and rolling at a_roll. For fixed t1 and
      // sliding time the wall distance is linear in (c0, V, landing speed) once the known
      // decelerations are taken off.
      std::vector<double> tw, dw;
      for (std::size_t i = 0; i < tb.size() && tb[i] <= tb.front() + kPostWindowS; ++i) {
        tw.push_back(tb[i]);
        dw.push_back(db[i]);
      }
      BounceFit best;
      double best_sse = std::numeric_limits<double>::infinity();
      std::array<double, 3> best_c{};
      double best_t1 = 0.0, best_ts = 0.0;
      std::vector<double> target(tw.size());
      const double mu_g = fit.floor_friction.pieces > 0 ? fit.floor_friction.value * o.gravity_mps2
                                                        : std::numeric_limits<double>::infinity();
      if (tw.size() >= 6) {
        for (int i1 = 0; i1 <= kBreakSteps; ++i1) {
          const double t1 = ta.back() + i1 * kBreakStepS;
          // On landing the speed jumps (the floor's friction impulse) to vj; with mu known the
          // ball then slides for ts at mu g before rolling, without, it rolls at once.
          const int num_slides = std::isfinite(mu_g) ? kBreakSteps / 2 : 1;
          for (int i2 = 0; i2 < num_slides; ++i2) {
            const double ts = std::isfinite(mu_g) ? i2 * kBreakStepS : 0.0;
            const double t2 = t1 + ts;
            for (std::size_t i = 0; i < tw.size(); ++i) {
              const double x = tw[i];
              double known = x > t2 ? 0.5 * a_roll * (x - t2) * (x - t2) : 0.0;
              if (std::isfinite(mu_g) && x > t1) {
                const double sl = std::min(x, t2) - t1;
                known += mu_g * (0.5 * sl * sl + (x > t2 ? ts * (x - t2) : 0.0));
              }
              target[i] = dw[i] + known;
            }
            std::array<double, 3> c{};
            double sse = 0.0;
            const bool ok = LinearFit<3>(
                tw, target,
                [t1](double x) {
                  return std::array<double, 3>{1.0, std::min(x, t1), std::max(0.0, x - t1)};
                },
                &c, &sse);
            if (!ok) continue;
            if (sse < best_sse) {
              best_sse = sse;
              best_c = c;
              best_t1 = t1;
              best_ts = ts;
            }
          }
        }
      }
      if (std::isfinite(best_sse)) {
        // Impact: where the approach meets the rebound's flight line (extended back).
        const auto gap = [&](double t) {
          return qa[0] + qa[1] * t + qa[2] * t * t - (best_c[0] + best_c[1] * t);
        };
        double lo = ta.back(), hi = std::max(tw.front(), best_t1);
        if (gap(lo) * gap(hi) > 0.0) {
          best_sse = std::numeric_limits<double>::infinity();
        } else {
          for (int it = 0; it < 60; ++it) {
            const double mid = 0.5 * (lo + hi);
            (gap(lo) * gap(mid) <= 0.0 ? hi : lo) = mid;
          }
          const double ti = 0.5 * (lo + hi);
          best.run = static_cast<int>(&run - runs.data());
          best.t_impact_s = t0 + ti;
          best.v_in_mps = -(qa[1] + 2 * qa[2] * ti);
          best.v_out_mps = best_c[1];
          best.flight_s = std::max(0.0, best_t1 - ti);
          best.v_roll_mps = best_c[2] - (std::isfinite(mu_g) ? mu_g * best_ts : 0.0);
          if (!(best.v_in_mps > 0.0) || !(best.v_out_mps > 0.0))
            best_sse = std::numeric_limits<double>::infinity();
        }
      }
      if (!std::isfinite(best_sse)) {
        fit.warnings.push_back(fmt::format(
            "run '{}': bounce at t = {:.3f} s could not be fitted (too few positions after it, "
            "or no rebound)",
            run.name, t0));
        continue;
      }
      if (best.v_in_mps < o.min_impact_speed_mps) {
        fit.warnings.push_back(fmt::format(
            "run '{}': bounce at t = {:.3f} s skipped: approach speed {:.3f} m/s is below {:g}",
            run.name, t0, best.v_in_mps, o.min_impact_speed_mps));
        continue;
      }
      fit.bounces.push_back(best);
      es.push_back(best.v_out_mps / best.v_in_mps);
    }
  }
  fit.restitution = PoolEstimates(es);

  return fit;
}

}  // namespace evoball::sim
