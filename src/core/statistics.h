#pragma once
/// @file The project's statistics, in one place: summaries (mean, standard deviation, median,
/// quantiles), tie-averaged ranks, Pearson and Spearman correlation, one-way ANOVA, and the
/// tests and intervals of reality-gap studies (Welch's t-test, Mann-Whitney U, Holm's step-down
/// correction, percentile bootstrap, Hedges' g). Distributions come from Boost.Math; every
/// random draw comes from an explicit Rng.

#include <cstddef>
#include <span>
#include <vector>

#include "core/rng.h"

namespace evoball {

/// The two-sided 95% standard normal quantile, z_{0.975}.
inline constexpr double kZ975 = 1.959963984540054;

/// Arithmetic mean, sum(x) / n; 0 for an empty sample.
double Mean(std::span<const double> x);
/// Sample standard deviation, sqrt(sum (x - mean)^2 / (n - 1)); 0 for fewer than two values.
double SampleSd(std::span<const double> x);
/// Median of an already sorted sample: the middle value, or the mean of the middle pair for
/// even sizes; 0 for an empty sample. No allocation.
double SortedMedian(std::span<const double> sorted);
/// Median (mean of the middle pair for even sizes); 0 for an empty sample.
double Median(std::span<const double> x);
/// Quantile q in [0, 1] of an already sorted sample by linear interpolation between order
/// statistics (Hyndman and Fan's type 7, numpy's and R's default): with h = (n - 1) q,
/// Q = x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]); 0 for an empty sample.
double SortedQuantile(std::span<const double> sorted, double q);

/// Ranks 1..n of x; tied values share the mean of the ranks they span. Writes ranks (size n);
/// order is scratch space of size n. No allocation.
void TieAveragedRanks(std::span<const double> x, std::span<double> ranks,
                      std::span<std::size_t> order) noexcept;
/// Ranks 1..n of x with ties averaged (allocating convenience form).
std::vector<double> TieAveragedRanks(std::span<const double> x);

/// Pearson correlation of paired samples (equal sizes, checked),
/// r = sum (x - mx)(y - my) / sqrt(sum (x - mx)^2 sum (y - my)^2), clamped to [-1, 1];
/// 0 when n < 2 or either sample is constant (all values equal). No allocation.
double PearsonR(std::span<const double> x, std::span<const double> y);
/// Two-sided p-value of a Pearson r over n pairs from t = r sqrt((n - 2) / (1 - r^2)) with
/// n - 2 degrees of freedom; 1 for n < 3, 0 for |r| = 1.
double PearsonP(double r, int n);

/// Spearman's rank correlation with ties: the Pearson r of the tie-averaged ranks of x and y
/// (Spearman's shortcut 1 - 6 sum d^2 / (n (n^2 - 1)) is wrong under ties), in [-1, 1]; 0 when
/// either sample is constant.
double SpearmanRho(std::span<const double> x, std::span<const double> y);

/// Spearman's rho with its p-value and its confidence interval.
struct SpearmanResult {
  int n = 0;         ///< pairs
  double rho = 0.0;  ///< rank correlation with ties (SpearmanRho)
  double p = 1.0;    ///< two-sided p-value, t approximation (PearsonP of rho)
  double lo = -1.0;  ///< lower end of the confidence interval
  double hi = 1.0;   ///< upper end of the confidence interval
};

/// Spearman's rho (SpearmanRho), its p-value (t = rho sqrt((n - 2) / (1 - rho^2)), n - 2 df, as
/// scipy's spearmanr) and a Fisher-z confidence interval at `confidence` with Bonett and
/// Wright's (2000) standard error for Spearman's rho: z = atanh(rho),
/// se = sqrt((1 + rho^2 / 2) / (n - 3)), interval tanh(z -+ z_{(1+confidence)/2} se).
/// For n < 4 the interval is [-1, 1]; for |rho| = 1 it collapses to rho.
SpearmanResult Spearman(std::span<const double> x, std::span<const double> y,
                        double confidence = 0.95);

/// The outcome of a one-way analysis of variance.
struct AnovaResult {
  int groups = 0;      ///< non-empty groups
  int n = 0;           ///< observations
  double f = 0.0;      ///< F statistic (between-group over within-group mean square)
  int df_between = 0;  ///< groups - 1
  int df_within = 0;   ///< n - groups
  double p = 1.0;      ///< P(F' >= f) under equal means
  /// True when the factor has an effect at significance level alpha.
  bool Significant(double alpha) const { return p < alpha; }
};

/// One-way ANOVA of values grouped by group[i] in [0, num_groups); empty groups are ignored.
/// F = (SS_between / (k - 1)) / (SS_within / (n - k)) with SS_between = sum_g n_g (mean_g -
/// mean)^2 and SS_within = sum_i (x_i - mean_{g(i)})^2 over k non-empty groups; p from the
/// F(k - 1, n - k) distribution. Fewer than two non-empty groups or no within-group degrees of
/// freedom gives p = 1. When the within-group variance is zero, p is 0 if the group means
/// differ and 1 otherwise.
AnovaResult OneWayAnova(std::span<const double> values, std::span<const int> group, int num_groups);

/// Result of Welch's unequal-variance t-test.
struct WelchResult {
  double t = 0.0;            ///< t statistic (mean a - mean b over its standard error)
  double df = 0.0;           ///< Welch-Satterthwaite degrees of freedom
  double p_two_sided = 1.0;  ///< two-sided p-value
};

/// Welch's t-test of mean(a) == mean(b); both samples need at least two values. With
/// va = sd_a^2 / na and vb = sd_b^2 / nb: t = (mean_a - mean_b) / sqrt(va + vb),
/// df = (va + vb)^2 / (va^2 / (na - 1) + vb^2 / (nb - 1)), p = 2 P(T_df > |t|). When both
/// variances are zero the p-value is 1 for equal means and 0 otherwise.
WelchResult WelchTTest(std::span<const double> a, std::span<const double> b);

/// Result of the Mann-Whitney U test.
struct MannWhitneyResult {
  double u = 0.0;            ///< U of sample a: R_a - na (na + 1) / 2 (scipy's U1)
  double z = 0.0;            ///< normal score with tie and continuity correction (>= -0.5/sd)
  double p_two_sided = 1.0;  ///< two-sided p-value of the normal approximation, at most 1
};

/// Mann-Whitney U test of a against b (both non-empty) by the normal approximation, as scipy's
/// mannwhitneyu(a, b, method="asymptotic", use_continuity=True). R_a is the sum of a's
/// tie-averaged ranks in the pooled sample; U = R_a - na (na + 1) / 2; under H0 U has mean
/// na nb / 2 and, with t_j the sizes of the tie groups and n = na + nb, variance
/// na nb / 12 ((n + 1) - sum (t_j^3 - t_j) / (n (n - 1))). z = (|U - na nb / 2| - 0.5) / sd,
/// p = min(1, 2 (1 - Phi(z))). When every value is tied (sd = 0), z = 0 and p = 1.
MannWhitneyResult MannWhitneyU(std::span<const double> a, std::span<const double> b);

/// Holm's step-down adjusted p-values, in the order of p: with p sorted ascending to
/// p_(1) <= ... <= p_(m), adjusted p_(i) = max_{j <= i} min(1, (m - j + 1) p_(j)) (R's
/// p.adjust(p, "holm")). Ties keep their input order. Rejecting where adjusted p < alpha
/// controls the family-wise error rate at alpha.
std::vector<double> HolmAdjust(std::span<const double> p);

/// A point estimate with a confidence interval.
struct Interval {
  double estimate = 0.0;  ///< point estimate
  double lo = 0.0;        ///< lower end
  double hi = 0.0;        ///< upper end
};

/// Welch's interval of mean(a) - mean(b) (both samples of at least two values): the difference
/// -+ t_{(1+confidence)/2, df} sqrt(va + vb) with WelchTTest's va, vb and df; a zero-width
/// interval when both variances are zero.
Interval WelchDifferenceCi(std::span<const double> a, std::span<const double> b,
                           double confidence = 0.95);

/// Percentile bootstrap confidence interval of the mean of x (non-empty): `replicates` (>= 1)
/// resamples of size n drawn with replacement by rng.UniformInt(n), their means sorted, and
/// the interval [Q((1 - confidence) / 2), Q((1 + confidence) / 2)] of those means
/// (SortedQuantile, type 7). The estimate is Mean(x). Deterministic given rng's state; rng
/// advances by replicates * n draws.
Interval BootstrapMeanCi(std::span<const double> x, int replicates, Rng& rng,
                         double confidence = 0.95);

/// Expanded percentile bootstrap interval of the mean (Hesterberg 2015, "What teachers should
/// know about the bootstrap", sec. 5): the percentile interval of BootstrapMeanCi taken at the
/// widened levels a / 2 = Phi(-sqrt(n / (n - 1)) t_{n-1, (1 + confidence) / 2}) and 1 - a / 2
/// instead of (1 -+ confidence) / 2. This corrects the percentile interval's narrowness bias
/// (the plug-in sd and z instead of t), which makes it under-cover at small n (about 93% at
/// n = 24 for a nominal 95%), and keeps it inside the range of the data. x of one value gives
/// [x, x]; at n = 2 the widened level rounds to 1 and the interval is the bootstrap means' range.
/// Same resampling (and rng advance) as BootstrapMeanCi.
Interval ExpandedBootstrapMeanCi(std::span<const double> x, int replicates, Rng& rng,
                                 double confidence = 0.95);

/// Cohen's d = (mean_a - mean_b) / s_p with the pooled standard deviation
/// s_p = sqrt(((na - 1) sd_a^2 + (nb - 1) sd_b^2) / (na + nb - 2)); 0 when both samples are
/// constant and equal, +-infinity when constant and different.
double CohensD(std::span<const double> a, std::span<const double> b);
/// Hedges' g = J d with the small-sample correction J = 1 - 3 / (4 (na + nb) - 9).
double HedgesG(std::span<const double> a, std::span<const double> b);
/// Hedges' g (both samples of at least two values) with its approximate interval at
/// `confidence`: g -+ z_{(1+confidence)/2} sqrt(V_g), with V_d = (na + nb) / (na nb) +
/// d^2 / (2 (na + nb)) and V_g = J^2 V_d (Hedges and Olkin 1985; Borenstein et al. 2009,
/// eqs. 4.20 and 4.24). An infinite g (constant, different samples) gets lo = hi = g.
Interval HedgesGCi(std::span<const double> a, std::span<const double> b, double confidence = 0.95);

}  // namespace evoball
