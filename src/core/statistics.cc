#include "core/statistics.h"

#include <algorithm>
#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/error.h"

namespace evoball {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool Constant(std::span<const double> x) {
  return std::all_of(x.begin(), x.end(), [&x](double v) { return v == x.front(); });
}

// z_{(1 + confidence) / 2}: the two-sided normal quantile of a confidence level in (0, 1).
double NormalQuantile(double confidence) {
  EVOBALL_CHECK(confidence > 0.0 && confidence < 1.0, "confidence must lie in (0, 1)");
  if (confidence == 0.95) return kZ975;
  return boost::math::quantile(boost::math::normal_distribution<double>(), 0.5 + 0.5 * confidence);
}

}  // namespace

double Mean(std::span<const double> x) {
  if (x.empty()) return 0.0;
  double s = 0.0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}

double SampleSd(std::span<const double> x) {
  if (x.size() < 2) return 0.0;
  const double m = Mean(x);
  double s = 0.0;
  for (double v : x) s += (v - m) * (v - m);
  return std::sqrt(s / static_cast<double>(x.size() - 1));
}

double SortedMedian(std::span<const double> sorted) {
  const std::size_t n = sorted.size();
  if (n == 0) return 0.0;
  return n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
}

double Median(std::span<const double> x) {
  std::vector<double> v(x.begin(), x.end());
  std::sort(v.begin(), v.end());
  return SortedMedian(v);
}

double SortedQuantile(std::span<const double> sorted, double q) {
  EVOBALL_CHECK(q >= 0.0 && q <= 1.0, "a quantile lies in [0, 1]");
  if (sorted.empty()) return 0.0;
  const double h = static_cast<double>(sorted.size() - 1) * q;
  const auto i = static_cast<std::size_t>(std::floor(h));
  if (i + 1 >= sorted.size()) return sorted.back();
  return sorted[i] + (h - static_cast<double>(i)) * (sorted[i + 1] - sorted[i]);
}

void TieAveragedRanks(std::span<const double> x, std::span<double> ranks,
                      std::span<std::size_t> order) noexcept {
  const std::size_t n = x.size();
  std::iota(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n), std::size_t{0});
  std::sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n),
            [&x](std::size_t a, std::size_t b) { return x[a] < x[b] || (x[a] == x[b] && a < b); });
  std::size_t i = 0;
  while (i < n) {
    std::size_t j = i + 1;
    while (j < n && x[order[j]] == x[order[i]]) ++j;
    // positions i..j-1 hold ranks i+1..j: their mean is (i + 1 + j) / 2.
    const double rank = 0.5 * static_cast<double>(i + 1 + j);
    for (std::size_t k = i; k < j; ++k) ranks[order[k]] = rank;
    i = j;
  }
}

std::vector<double> TieAveragedRanks(std::span<const double> x) {
  std::vector<double> ranks(x.size());
  std::vector<std::size_t> order(x.size());
  TieAveragedRanks(x, ranks, order);
  return ranks;
}

double PearsonR(std::span<const double> x, std::span<const double> y) {
  EVOBALL_CHECK(x.size() == y.size(), "Pearson correlation needs paired samples");
  if (x.size() < 2 || Constant(x) || Constant(y)) return 0.0;
  const double mx = Mean(x), my = Mean(y);
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double dx = x[i] - mx, dy = y[i] - my;
    sxy += dx * dy;
    sxx += dx * dx;
    syy += dy * dy;
  }
  if (sxx <= 0.0 || syy <= 0.0) return 0.0;
  return std::clamp(sxy / std::sqrt(sxx * syy), -1.0, 1.0);
}

double PearsonP(double r, int n) {
  if (n < 3) return 1.0;
  if (std::fabs(r) >= 1.0) return 0.0;
  const double t = r * std::sqrt((n - 2.0) / (1.0 - r * r));
  const boost::math::students_t dist(n - 2.0);
  return 2.0 * boost::math::cdf(boost::math::complement(dist, std::fabs(t)));
}

double SpearmanRho(std::span<const double> x, std::span<const double> y) {
  EVOBALL_CHECK(x.size() == y.size(), "rank correlation of samples of different sizes");
  const std::vector<double> rx = TieAveragedRanks(x);
  const std::vector<double> ry = TieAveragedRanks(y);
  return PearsonR(rx, ry);
}

SpearmanResult Spearman(std::span<const double> x, std::span<const double> y, double confidence) {
  SpearmanResult s;
  s.n = static_cast<int>(x.size());
  s.rho = SpearmanRho(x, y);
  s.p = PearsonP(s.rho, s.n);
  const double zq = NormalQuantile(confidence);
  if (s.n < 4) return s;
  const double z = std::atanh(s.rho);
  const double se = std::sqrt((1.0 + 0.5 * s.rho * s.rho) / (s.n - 3.0));
  s.lo = std::tanh(z - zq * se);
  s.hi = std::tanh(z + zq * se);
  return s;
}

AnovaResult OneWayAnova(std::span<const double> values, std::span<const int> group,
                        int num_groups) {
  EVOBALL_CHECK(values.size() == group.size(), "ANOVA values and groups differ in size");
  std::vector<double> sum(static_cast<std::size_t>(num_groups), 0.0);
  std::vector<int> count(static_cast<std::size_t>(num_groups), 0);
  double total = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    EVOBALL_CHECK(group[i] >= 0 && group[i] < num_groups, "ANOVA group out of range");
    sum[static_cast<std::size_t>(group[i])] += values[i];
    ++count[static_cast<std::size_t>(group[i])];
    total += values[i];
  }
  AnovaResult r;
  r.n = static_cast<int>(values.size());
  for (int c : count) r.groups += c > 0 ? 1 : 0;
  if (r.groups < 2 || r.n <= r.groups) return r;
  r.df_between = r.groups - 1;
  r.df_within = r.n - r.groups;
  const double grand = total / r.n;
  double ss_between = 0.0;
  for (int g = 0; g < num_groups; ++g) {
    const auto gi = static_cast<std::size_t>(g);
    if (count[gi] == 0) continue;
    const double d = sum[gi] / count[gi] - grand;
    ss_between += count[gi] * d * d;
  }
  double ss_within = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const auto gi = static_cast<std::size_t>(group[i]);
    const double d = values[i] - sum[gi] / count[gi];
    ss_within += d * d;
  }
  const double ms_between = ss_between / r.df_between;
  const double ms_within = ss_within / r.df_within;
  constexpr double kTiny = 1e-12;
  if (ms_within <= kTiny * std::max(1.0, ms_between)) {
    r.f = ms_between > kTiny ? kInf : 0.0;
    r.p = ms_between > kTiny ? 0.0 : 1.0;
    return r;
  }
  r.f = ms_between / ms_within;
  const boost::math::fisher_f_distribution<double> dist(r.df_between, r.df_within);
  r.p = boost::math::cdf(boost::math::complement(dist, r.f));
  return r;
}

WelchResult WelchTTest(std::span<const double> a, std::span<const double> b) {
  EVOBALL_CHECK(a.size() >= 2 && b.size() >= 2, "Welch's t-test needs two values per sample");
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  const double va = SampleSd(a) * SampleSd(a) / na, vb = SampleSd(b) * SampleSd(b) / nb;
  const double diff = Mean(a) - Mean(b);
  WelchResult r;
  if (va + vb == 0.0) {
    r.t = diff == 0.0 ? 0.0 : std::copysign(kInf, diff);
    r.df = na + nb - 2.0;
    r.p_two_sided = diff == 0.0 ? 1.0 : 0.0;
    return r;
  }
  r.t = diff / std::sqrt(va + vb);
  r.df = (va + vb) * (va + vb) / (va * va / (na - 1.0) + vb * vb / (nb - 1.0));
  const boost::math::students_t dist(r.df);
  r.p_two_sided = 2.0 * boost::math::cdf(boost::math::complement(dist, std::fabs(r.t)));
  return r;
}

Interval WelchDifferenceCi(std::span<const double> a, std::span<const double> b,
                           double confidence) {
  EVOBALL_CHECK(a.size() >= 2 && b.size() >= 2, "Welch's interval needs two values per sample");
  EVOBALL_CHECK(confidence > 0.0 && confidence < 1.0, "confidence must be in (0, 1)");
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  const double va = SampleSd(a) * SampleSd(a) / na, vb = SampleSd(b) * SampleSd(b) / nb;
  Interval r;
  r.estimate = Mean(a) - Mean(b);
  if (va + vb == 0.0) {
    r.lo = r.hi = r.estimate;
    return r;
  }
  const double df = (va + vb) * (va + vb) / (va * va / (na - 1.0) + vb * vb / (nb - 1.0));
  const double half = boost::math::quantile(boost::math::students_t(df), 0.5 * (1.0 + confidence)) *
                      std::sqrt(va + vb);
  r.lo = r.estimate - half;
  r.hi = r.estimate + half;
  return r;
}

MannWhitneyResult MannWhitneyU(std::span<const double> a, std::span<const double> b) {
  EVOBALL_CHECK(!a.empty() && !b.empty(), "the Mann-Whitney test needs two non-empty samples");
  std::vector<double> pooled(a.begin(), a.end());
  pooled.insert(pooled.end(), b.begin(), b.end());
  const std::vector<double> ranks = TieAveragedRanks(pooled);
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  const double n = na + nb;
  double rank_sum_a = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) rank_sum_a += ranks[i];
  MannWhitneyResult r;
  r.u = rank_sum_a - na * (na + 1.0) / 2.0;
  // tie term sum (t^3 - t) over groups of equal values.
  std::sort(pooled.begin(), pooled.end());
  double ties = 0.0;
  for (std::size_t i = 0; i < pooled.size();) {
    std::size_t j = i + 1;
    while (j < pooled.size() && pooled[j] == pooled[i]) ++j;
    const double t = static_cast<double>(j - i);
    ties += t * t * t - t;
    i = j;
  }
  const double variance = na * nb / 12.0 * ((n + 1.0) - ties / (n * (n - 1.0)));
  if (!(variance > 0.0)) return r;
  r.z = (std::fabs(r.u - na * nb / 2.0) - 0.5) / std::sqrt(variance);
  const boost::math::normal_distribution<double> normal;
  r.p_two_sided = std::min(1.0, 2.0 * boost::math::cdf(boost::math::complement(normal, r.z)));
  return r;
}

std::vector<double> HolmAdjust(std::span<const double> p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&p](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> adjusted(m);
  double running = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    EVOBALL_CHECK(p[order[k]] >= 0.0 && p[order[k]] <= 1.0, "a p-value lies in [0, 1]");
    running = std::max(running, std::min(1.0, static_cast<double>(m - k) * p[order[k]]));
    adjusted[order[k]] = running;
  }
  return adjusted;
}

Interval BootstrapMeanCi(std::span<const double> x, int replicates, Rng& rng, double confidence) {
  EVOBALL_CHECK(!x.empty() && replicates >= 1, "a bootstrap needs data and replicates");
  EVOBALL_CHECK(confidence > 0.0 && confidence < 1.0, "confidence must lie in (0, 1)");
  const std::uint64_t n = x.size();
  std::vector<double> means(static_cast<std::size_t>(replicates));
  for (double& m : means) {
    double s = 0.0;
    for (std::uint64_t i = 0; i < n; ++i) s += x[rng.UniformInt(n)];
    m = s / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  Interval r;
  r.estimate = Mean(x);
  r.lo = SortedQuantile(means, 0.5 * (1.0 - confidence));
  r.hi = SortedQuantile(means, 0.5 * (1.0 + confidence));
  return r;
}

Interval ExpandedBootstrapMeanCi(std::span<const double> x, int replicates, Rng& rng,
                                 double confidence) {
  EVOBALL_CHECK(confidence > 0.0 && confidence < 1.0, "confidence must lie in (0, 1)");
  if (x.size() < 2) return BootstrapMeanCi(x, replicates, rng, confidence);
  const double n = static_cast<double>(x.size());
  const double t = boost::math::quantile(boost::math::students_t_distribution<double>(n - 1.0),
                                         0.5 + 0.5 * confidence);
  const double tail =
      boost::math::cdf(boost::math::normal_distribution<double>(), -std::sqrt(n / (n - 1.0)) * t);
  // at n = 2 the widened level rounds to 1 (tail ~1e-72): the interval is then the range of the
  // bootstrap means
  return BootstrapMeanCi(x, replicates, rng, std::min(1.0 - 2.0 * tail, std::nextafter(1.0, 0.0)));
}

double CohensD(std::span<const double> a, std::span<const double> b) {
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  const double sa = SampleSd(a), sb = SampleSd(b);
  const double pooled = std::sqrt(((na - 1.0) * sa * sa + (nb - 1.0) * sb * sb) / (na + nb - 2.0));
  const double diff = Mean(a) - Mean(b);
  if (pooled == 0.0) return diff == 0.0 ? 0.0 : std::copysign(kInf, diff);
  return diff / pooled;
}

double HedgesG(std::span<const double> a, std::span<const double> b) {
  const double n = static_cast<double>(a.size() + b.size());
  return CohensD(a, b) * (1.0 - 3.0 / (4.0 * n - 9.0));
}

Interval HedgesGCi(std::span<const double> a, std::span<const double> b, double confidence) {
  EVOBALL_CHECK(a.size() >= 2 && b.size() >= 2, "Hedges' g needs two values per sample");
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  const double d = CohensD(a, b);
  const double j = 1.0 - 3.0 / (4.0 * (na + nb) - 9.0);
  Interval r;
  r.estimate = j * d;
  if (std::isinf(d)) {
    r.lo = r.hi = r.estimate;
    return r;
  }
  const double var_d = (na + nb) / (na * nb) + d * d / (2.0 * (na + nb));
  const double half = NormalQuantile(confidence) * j * std::sqrt(var_d);
  r.lo = r.estimate - half;
  r.hi = r.estimate + half;
  return r;
}

}  // namespace evoball
