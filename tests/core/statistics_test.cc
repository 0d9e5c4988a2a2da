#include "core/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/rng.h"

// Reference values marked "scipy" were printed by /usr/bin/python3 (scipy 1.10.1, Debian
// python3-scipy) with the call quoted beside them; "by hand" values follow from the formula in
// core/statistics.h, evaluated in python3 as quoted.

namespace evoball {
namespace {

TEST(StatisticsTest, MeanSdMedian) {
  const std::vector<double> x{2, 4, 4, 4, 5, 5, 7, 9};
  EXPECT_DOUBLE_EQ(Mean(x), 5.0);
  EXPECT_NEAR(SampleSd(x), 2.138089935, 1e-9);
  EXPECT_DOUBLE_EQ(Median(x), 4.5);
  EXPECT_DOUBLE_EQ(Median(std::vector<double>{3, 1, 2}), 2.0);
  EXPECT_DOUBLE_EQ(Median(std::vector<double>{}), 0.0);
  EXPECT_DOUBLE_EQ(SortedMedian(std::vector<double>{1, 2, 10, 11}), 6.0);
}

TEST(StatisticsTest, QuantileIsType7) {
  // numpy: np.quantile([0.5, 1.5, 2.0, 7.0, 9.25], q) for q = 0, 0.025, 0.3, 0.5, 0.975, 1
  const std::vector<double> q{0.5, 1.5, 2.0, 7.0, 9.25};
  EXPECT_DOUBLE_EQ(SortedQuantile(q, 0.0), 0.5);
  EXPECT_NEAR(SortedQuantile(q, 0.025), 0.6, 1e-12);
  EXPECT_NEAR(SortedQuantile(q, 0.3), 1.6, 1e-12);
  EXPECT_DOUBLE_EQ(SortedQuantile(q, 0.5), 2.0);
  EXPECT_NEAR(SortedQuantile(q, 0.975), 9.025, 1e-12);
  EXPECT_DOUBLE_EQ(SortedQuantile(q, 1.0), 9.25);
}

TEST(StatisticsTest, TiesShareTheMeanRank) {
  const std::vector<double> x{30, 10, 20, 20, 5};
  EXPECT_EQ(TieAveragedRanks(x), (std::vector<double>{5, 2, 3.5, 3.5, 1}));
  const std::vector<double> all_equal{7, 7, 7};
  EXPECT_EQ(TieAveragedRanks(all_equal), (std::vector<double>{2, 2, 2}));
}

TEST(StatisticsTest, WelchMatchesScipy) {
  const std::vector<double> a{19.1, 20.3, 21.0, 18.7, 20.9, 19.8, 20.2, 21.4, 19.5, 20.0};
  const std::vector<double> b{20.6, 22.4, 21.9, 19.8, 23.1, 21.5, 20.4, 22.8, 21.0, 20.9};
  const WelchResult r = WelchTTest(a, b);
  // scipy: st.ttest_ind(a, b, equal_var=False) -> t, p; df by hand from the Welch formula.
  EXPECT_NEAR(r.t, -3.0780017236814516, 1e-9);
  EXPECT_NEAR(r.df, 17.0463384746659, 1e-9);
  EXPECT_NEAR(r.p_two_sided, 0.0068017672391692124, 1e-9);
  // unequal sizes and variances.
  const std::vector<double> a2{3.1, 4.7, 2.2, 5.9, 4.4}, b2{6.3, 5.1, 7.7, 6.0, 8.2, 5.5, 6.9, 7.1};
  const WelchResult r2 = WelchTTest(a2, b2);
  // scipy: st.ttest_ind(a2, b2, equal_var=False); df: (va + vb)^2 / (va^2/4 + vb^2/7) in numpy.
  EXPECT_NEAR(r2.t, -3.400861145632358, 1e-9);
  EXPECT_NEAR(r2.df, 6.778521892593172, 1e-9);
  EXPECT_NEAR(r2.p_two_sided, 0.012003045850826403, 1e-9);
}

TEST(StatisticsTest, WelchDifferenceIntervalMatchesTheTTable) {
  // equal sizes and variances: df = 2 (n - 1) = 8, standard error 1, and t_{0.975, 8} =
  // 2.306004135 (tables), so the interval is 2 -+ 2.306004135.
  const std::vector<double> a{1, 2, 3, 4, 5}, b{-1, 0, 1, 2, 3};
  const Interval d = WelchDifferenceCi(a, b);
  EXPECT_DOUBLE_EQ(d.estimate, 2.0);
  EXPECT_NEAR(d.lo, 2.0 - 2.306004135, 1e-8);
  EXPECT_NEAR(d.hi, 2.0 + 2.306004135, 1e-8);
  // the interval's ends are where Welch's test of the shifted samples has p = 0.05.
  const std::vector<double> a2{3.1, 4.7, 2.2, 5.9, 4.4}, b2{6.3, 5.1, 7.7, 6.0, 8.2, 5.5, 6.9, 7.1};
  const Interval d2 = WelchDifferenceCi(a2, b2, 0.95);
  std::vector<double> shifted = a2;
  for (double& x : shifted) x -= d2.hi;
  EXPECT_NEAR(WelchTTest(shifted, b2).p_two_sided, 0.05, 1e-9);
  const std::vector<double> c{3, 3, 3}, e{1, 1};
  const Interval z = WelchDifferenceCi(c, e);
  EXPECT_EQ(z.lo, 2.0);
  EXPECT_EQ(z.hi, 2.0);
}

TEST(StatisticsTest, WelchOnIdenticalSamplesIsNotSignificant) {
  const std::vector<double> a{1, 2, 3, 4, 5};
  const WelchResult r = WelchTTest(a, a);
  EXPECT_DOUBLE_EQ(r.t, 0.0);
  EXPECT_NEAR(r.p_two_sided, 1.0, 1e-12);
  const std::vector<double> c{3, 3, 3};
  EXPECT_DOUBLE_EQ(WelchTTest(c, c).p_two_sided, 1.0);
}

TEST(StatisticsTest, WelchPValueAgreesWithLargeSampleNormal) {
  // with a huge df the t distribution is normal: t = 1.959964 gives p = 0.05.
  std::vector<double> a(2000), b(2000);
  for (int i = 0; i < 2000; ++i) {
    a[i] = (i % 2 ? 1.0 : -1.0);
    b[i] = (i % 2 ? 1.0 : -1.0);
  }
  const double shift = 1.959964 * std::sqrt(2.0 * SampleSd(a) * SampleSd(a) / 2000.0);
  for (double& v : a) v += shift;
  EXPECT_NEAR(WelchTTest(a, b).p_two_sided, 0.05, 1e-3);
}

TEST(StatisticsTest, PearsonMatchesScipy) {
  const std::vector<double> x{1, 2, 3, 4, 5}, y{2, 4, 6, 8, 10}, z{5, 4, 3, 2, 1};
  EXPECT_NEAR(PearsonR(x, y), 1.0, 1e-12);
  EXPECT_NEAR(PearsonR(x, z), -1.0, 1e-12);
  EXPECT_DOUBLE_EQ(PearsonR(x, std::vector<double>{1, 1, 1, 1, 1}), 0.0);
  // scipy: st.pearsonr([1, 2, 3, 4, 5, 6], [2, 1, 4, 3, 6, 5]); by hand r = 29 / 35.
  const std::vector<double> u{1, 2, 3, 4, 5, 6}, v{2, 1, 4, 3, 6, 5};
  EXPECT_NEAR(PearsonR(u, v), 29.0 / 35.0, 1e-12);
  EXPECT_NEAR(PearsonP(PearsonR(u, v), 6), 0.04156268221574357, 1e-9);
  // scipy: st.pearsonr(x2, y2) with the vectors below.
  const std::vector<double> x2{1.2, 2.4, 0.7, 3.9, 2.8, 5.1, 4.4, 3.3};
  const std::vector<double> y2{2.0, 2.9, 1.1, 3.5, 3.8, 6.2, 4.0, 2.7};
  EXPECT_NEAR(PearsonR(x2, y2), 0.9007099050011066, 1e-12);
  EXPECT_NEAR(PearsonP(PearsonR(x2, y2), 8), 0.0022685208329269718, 1e-9);
}

TEST(StatisticsTest, PearsonStaysInRangeAndRejectsUnpairedSamples) {
  // y = c x + 0.3 exactly linear: the unclamped quotient is 1.0000000000000002 in doubles
  // (found by a python3 search over random linear pairs), which made atanh(r) NaN.
  const std::vector<double> x{0.23308445025757263, 0.2308665415409843,  0.2187810373376886,
                              0.4596034657377336,  0.28978161459048557, 0.021489705265908876};
  const std::vector<double> y{2.2522640200516135, 2.233687305121169, 2.13246178366659,
                              4.149537404401136,  2.727146981329308, 0.47999303834205287};
  EXPECT_LE(PearsonR(x, y), 1.0);
  EXPECT_FALSE(std::isnan(std::atanh(PearsonR(x, y) * (1.0 - 1e-16))));
  // a constant whose computed mean is not exactly itself (0.1 + 0.1 + 0.1 != 0.3) is constant.
  const std::vector<double> c{0.1, 0.1, 0.1}, w{1, 2, 3.5};
  EXPECT_EQ(PearsonR(c, w), 0.0);
  // unequal sizes are a caller's bug, not a truncation.
  EXPECT_ANY_THROW(PearsonR(std::vector<double>{1, 2, 3}, std::vector<double>{1, 2}));
}

TEST(StatisticsTest, SpearmanWithTiesMatchesScipy) {
  const std::vector<double> x{1, 2, 2, 3, 4, 5, 5, 5, 6, 7};
  const std::vector<double> y{2, 1, 3, 3, 5, 4, 6, 6, 8, 7};
  const SpearmanResult s = Spearman(x, y);
  // scipy: st.spearmanr(x, y) -> rho, p.
  EXPECT_NEAR(s.rho, 0.9257365248800182, 1e-12);
  EXPECT_NEAR(s.p, 0.00012157407536297871, 1e-9);
  // by hand: z = atanh(rho); se = sqrt((1 + rho^2 / 2) / (n - 3)); tanh(z -+ 1.959964 se).
  EXPECT_NEAR(s.lo, 0.6305476802686454, 1e-9);
  EXPECT_NEAR(s.hi, 0.9869587041619069, 1e-9);
  EXPECT_EQ(s.n, 10);
  EXPECT_DOUBLE_EQ(SpearmanRho(x, y), s.rho);
}

TEST(StatisticsTest, SpearmanOfMonotoneFunctionsIsOne) {
  std::vector<double> x, y, z;
  for (int i = 0; i < 50; ++i) {
    x.push_back(i * 0.1);
    y.push_back(std::exp(i * 0.1));  // monotone, far from linear
    z.push_back(-i * i);
  }
  EXPECT_DOUBLE_EQ(SpearmanRho(x, y), 1.0);
  EXPECT_DOUBLE_EQ(SpearmanRho(x, z), -1.0);
  EXPECT_LT(PearsonR(x, y), 0.95);  // Pearson on raw values is not 1: ranks matter
  const SpearmanResult s = Spearman(x, y);
  EXPECT_DOUBLE_EQ(s.lo, 1.0);
  EXPECT_DOUBLE_EQ(s.hi, 1.0);
  const SpearmanResult few = Spearman(std::vector<double>{1, 2, 3}, std::vector<double>{1, 3, 2});
  EXPECT_EQ(few.lo, -1.0);
  EXPECT_EQ(few.hi, 1.0);
}

TEST(StatisticsTest, SpearmanTiesArePearsonOfAveragedRanks) {
  // y ties in pairs: ranks 1.5, 1.5, 3.5, 3.5 against 1..4 gives r = 4 / sqrt(5 * 4).
  const std::vector<double> x{0.1, 0.2, 0.3, 0.4};
  const std::vector<double> y{-2, -2, 9, 9};
  EXPECT_NEAR(SpearmanRho(x, y), 4.0 / std::sqrt(20.0), 1e-12);
  // Spearman's shortcut 1 - 6 sum d^2 / (n (n^2 - 1)) would give 0.9 here, not 0.894.
  const std::vector<double> constant{1, 1, 1, 1};
  EXPECT_EQ(SpearmanRho(x, constant), 0.0);
}

TEST(StatisticsTest, MannWhitneyWithTiesMatchesScipy) {
  const std::vector<double> a{1.1, 2.0, 2.0, 3.5, 4.0, 4.0, 5.2};
  const std::vector<double> b{2.0, 3.5, 4.0, 6.1, 7.0, 7.0, 8.3, 9.0};
  // scipy: st.mannwhitneyu(a, b, use_continuity=True, alternative='two-sided',
  // method='asymptotic') -> U1 = 10.5, p; z = st.norm.isf(p / 2).
  const MannWhitneyResult r = MannWhitneyU(a, b);
  EXPECT_DOUBLE_EQ(r.u, 10.5);
  EXPECT_NEAR(r.p_two_sided, 0.0471253041839123, 1e-12);
  EXPECT_NEAR(r.z, 1.9851723076118841, 1e-9);
  // the other way round: U1 = 45.5 = 7 * 8 - 10.5, same p.
  const MannWhitneyResult rev = MannWhitneyU(b, a);
  EXPECT_DOUBLE_EQ(rev.u, 45.5);
  EXPECT_NEAR(rev.p_two_sided, 0.0471253041839123, 1e-12);
  // scipy: st.mannwhitneyu([1, 1, 2], [1, 2, 2, 2], ...same options) -> 3.5, p.
  const MannWhitneyResult small =
      MannWhitneyU(std::vector<double>{1, 1, 2}, std::vector<double>{1, 2, 2, 2});
  EXPECT_DOUBLE_EQ(small.u, 3.5);
  EXPECT_NEAR(small.p_two_sided, 0.4142161782425252, 1e-12);
}

TEST(StatisticsTest, MannWhitneyDegenerateCases) {
  const std::vector<double> same{3, 3, 3};
  const MannWhitneyResult all_tied = MannWhitneyU(same, same);
  EXPECT_EQ(all_tied.p_two_sided, 1.0);
  // U at its mean: the continuity correction would push p above 1; it is capped.
  const MannWhitneyResult middle =
      MannWhitneyU(std::vector<double>{1, 4}, std::vector<double>{2, 3});
  EXPECT_DOUBLE_EQ(middle.u, 2.0);
  EXPECT_EQ(middle.p_two_sided, 1.0);
}

TEST(StatisticsTest, HolmMatchesHandComputation) {
  // by hand: sorted 0.005, 0.01, 0.03, 0.04, 0.2 times 5, 4, 3, 2, 1 -> 0.025, 0.04, 0.09, 0.08,
  // 0.2; running maximum 0.025, 0.04, 0.09, 0.09, 0.2; back in input order. (R: p.adjust(p,
  // "holm") gives the same.)
  const std::vector<double> p{0.01, 0.04, 0.03, 0.005, 0.20};
  const std::vector<double> h = HolmAdjust(p);
  ASSERT_EQ(h.size(), 5u);
  EXPECT_NEAR(h[0], 0.04, 1e-15);
  EXPECT_NEAR(h[1], 0.09, 1e-15);
  EXPECT_NEAR(h[2], 0.09, 1e-15);
  EXPECT_NEAR(h[3], 0.025, 1e-15);
  EXPECT_NEAR(h[4], 0.20, 1e-15);
  // capped at 1, and a single test is unadjusted.
  EXPECT_EQ(HolmAdjust(std::vector<double>{0.6, 0.7}), (std::vector<double>{1.0, 1.0}));
  EXPECT_EQ(HolmAdjust(std::vector<double>{0.3}), (std::vector<double>{0.3}));
  EXPECT_TRUE(HolmAdjust(std::vector<double>{}).empty());
}

TEST(StatisticsTest, AnovaMatchesScipy) {
  // scipy: st.f_oneway([4.2, 5.1, 3.9, 4.8], [5.5, 6.1, 5.9, 6.4, 5.0], [4.9, 5.3, 4.4]).
  const std::vector<double> v{4.2, 5.1, 3.9, 4.8, 5.5, 6.1, 5.9, 6.4, 5.0, 4.9, 5.3, 4.4};
  const std::vector<int> g{0, 0, 0, 0, 1, 1, 1, 1, 1, 2, 2, 2};
  const AnovaResult r = OneWayAnova(v, g, 3);
  EXPECT_EQ(r.df_between, 2);
  EXPECT_EQ(r.df_within, 9);
  EXPECT_NEAR(r.f, 7.049138161411013, 1e-9);
  EXPECT_NEAR(r.p, 0.01438742975851158, 1e-9);
}

TEST(StatisticsTest, AnovaMatchesTheClosedFormForTwoGroups) {
  const std::vector<double> v{1, 2, 3, 4, 5, 6};
  const std::vector<int> g{0, 0, 0, 1, 1, 1};
  const AnovaResult r = OneWayAnova(v, g, 2);
  EXPECT_EQ(r.groups, 2);
  EXPECT_EQ(r.df_between, 1);
  EXPECT_EQ(r.df_within, 4);
  EXPECT_NEAR(r.f, 13.5, 1e-12);
  // P(F(1,4) > 13.5) = I_x(2, 1/2) with x = 4 / (4 + 13.5), in closed form via s = sqrt(1 - x).
  const double s = std::sqrt(1.0 - 4.0 / 17.5);
  const double expected = (4.0 / 3.0 - 2.0 * s + 2.0 / 3.0 * s * s * s) / (4.0 / 3.0);
  EXPECT_NEAR(r.p, expected, 1e-10);
  EXPECT_TRUE(r.Significant(0.05));
  EXPECT_FALSE(r.Significant(0.01));
}

TEST(StatisticsTest, AnovaEqualGroupsAreNotSignificantAndEmptyGroupsIgnored) {
  std::vector<double> v;
  std::vector<int> g;
  for (int i = 0; i < 300; ++i) {
    v.push_back(i % 2);  // the same 0/1 pattern in each group
    g.push_back((i / 2) % 3 == 0 ? 0 : ((i / 2) % 3 == 1 ? 2 : 4));
  }
  const AnovaResult r = OneWayAnova(v, g, 6);
  EXPECT_EQ(r.groups, 3);
  EXPECT_NEAR(r.f, 0.0, 1e-12);
  EXPECT_NEAR(r.p, 1.0, 1e-9);
}

TEST(StatisticsTest, AnovaDegenerateCases) {
  const std::vector<double> v{1, 1, 0, 0};
  const std::vector<int> one_group{0, 0, 0, 0};
  EXPECT_EQ(OneWayAnova(v, one_group, 1).p, 1.0);
  const std::vector<int> two{0, 0, 1, 1};  // zero within-group variance, different means
  const AnovaResult r = OneWayAnova(v, two, 2);
  EXPECT_EQ(r.p, 0.0);
  EXPECT_TRUE(std::isinf(r.f));
}

TEST(StatisticsTest, EffectSizes) {
  const std::vector<double> a{2, 4, 6}, b{1, 3, 5};
  EXPECT_NEAR(CohensD(a, b), 0.5, 1e-12);
  EXPECT_NEAR(HedgesG(a, b), 0.5 * (1 - 3.0 / 15.0), 1e-12);
}

TEST(StatisticsTest, HedgesGIntervalMatchesHandComputation) {
  const std::vector<double> a{2.1, 3.4, 1.9, 4.0, 3.3, 2.8}, b{1.2, 2.0, 1.7, 2.6, 0.9, 1.5, 2.2};
  // by hand (numpy): d = (mean a - mean b) / s_p; J = 1 - 3 / (4 (na + nb) - 9);
  // V_d = (na + nb) / (na nb) + d^2 / (2 (na + nb)); g -+ 1.959964 J sqrt(V_d).
  EXPECT_NEAR(CohensD(a, b), 1.704788447504303, 1e-12);
  const Interval g = HedgesGCi(a, b);
  EXPECT_NEAR(g.estimate, 1.5858497186086538, 1e-12);
  EXPECT_NEAR(g.lo, 0.4024327595482886, 1e-9);
  EXPECT_NEAR(g.hi, 2.7692666776690187, 1e-9);
  EXPECT_DOUBLE_EQ(g.estimate, HedgesG(a, b));
  const Interval wide = HedgesGCi(a, b, 0.99);
  EXPECT_LT(wide.lo, g.lo);
  EXPECT_GT(wide.hi, g.hi);
}

TEST(StatisticsTest, BootstrapIsDeterministicFromTheRng) {
  const std::vector<double> x{1.5, 2.0, 4.5, 3.0, 0.5, 2.5, 6.0, 1.0};
  Rng r1 = Rng::Derive(7, {1}), r2 = Rng::Derive(7, {1}), r3 = Rng::Derive(7, {2});
  const Interval a = BootstrapMeanCi(x, 500, r1), b = BootstrapMeanCi(x, 500, r2);
  const Interval c = BootstrapMeanCi(x, 500, r3);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_TRUE(a.lo != c.lo || a.hi != c.hi);
  EXPECT_DOUBLE_EQ(a.estimate, Mean(x));
  EXPECT_LT(a.lo, a.estimate);
  EXPECT_GT(a.hi, a.estimate);
  // resample means lie between the sample's extremes.
  EXPECT_GE(a.lo, 0.5);
  EXPECT_LE(a.hi, 6.0);
  const std::vector<double> constant{2.25, 2.25, 2.25};
  Rng r4(3);
  const Interval k = BootstrapMeanCi(constant, 100, r4);
  EXPECT_EQ(k.lo, 2.25);
  EXPECT_EQ(k.hi, 2.25);
}

// The share of `replicates` intervals that hold the true mean 3 of samples of n normal values
// (sd 2), in percent; interval(x, rng) is the interval under test.
template <class Method>
double Coverage(std::uint64_t seed, int n, int replicates, Method interval) {
  constexpr double kTrueMean = 3.0;
  std::vector<double> x(static_cast<std::size_t>(n));
  int covered = 0;
  for (int rep = 0; rep < replicates; ++rep) {
    Rng data = Rng::Derive(seed, {1, static_cast<std::uint64_t>(rep)});
    for (double& v : x) v = data.Normal(kTrueMean, 2.0);
    Rng boot = Rng::Derive(seed, {2, static_cast<std::uint64_t>(rep)});
    const Interval ci = interval(x, boot);
    covered += ci.lo <= kTrueMean && kTrueMean <= ci.hi ? 1 : 0;
  }
  return 100.0 * covered / replicates;
}

// Coverage on synthetic data with a known mean, at the sample sizes of the studies: 24 trials a
// cell (the shipped studies' 8 starts x 3 repeats) and 8 (one repeat), with the studies' 2,000
// resamples, over one block of 2,000 replicates (seed 20261218, the only seed run): the
// expanded percentile interval must cover within 1.5 points of 95% (the Monte Carlo standard
// error is 0.49 points). The plain percentile interval under-covers at these sizes (its
// intervals are too narrow by the factor sqrt((n - 1) / n) z / t_{n-1}: nominally 93.1% at
// n = 24), which is why the studies use the expanded one.
TEST(StatisticsTest, ExpandedBootstrapCoversAKnownMeanAtTheStudysSampleSizes) {
  constexpr int kReplicates = 2000, kResamples = 2000;
  constexpr std::uint64_t kSeed = 20261218;
  auto expanded = [](std::span<const double> x, Rng& rng) {
    return ExpandedBootstrapMeanCi(x, kResamples, rng);
  };
  auto plain = [](std::span<const double> x, Rng& rng) {
    return BootstrapMeanCi(x, kResamples, rng);
  };
  for (int n : {24, 8}) {
    const double e = Coverage(kSeed, n, kReplicates, expanded);
    const double p = Coverage(kSeed, n, kReplicates, plain);
    std::printf("n = %d: expanded percentile covers %.2f%%, plain percentile %.2f%% of %d\n", n, e,
                p, kReplicates);
    EXPECT_NEAR(e, 95.0, 1.5) << "n = " << n;
    EXPECT_LT(p, 94.0) << "n = " << n;
  }
}

TEST(StatisticsTest, ExpandedBootstrapIsWiderThanPercentileAndStaysInTheDataRange) {
  const std::vector<double> x{1.5, 2.0, 4.5, 3.0, 0.5, 2.5, 6.0, 1.0};
  Rng r1 = Rng::Derive(7, {1}), r2 = Rng::Derive(7, {1});
  const Interval p = BootstrapMeanCi(x, 2000, r1), e = ExpandedBootstrapMeanCi(x, 2000, r2);
  EXPECT_EQ(e.estimate, p.estimate);
  EXPECT_LT(e.lo, p.lo);
  EXPECT_GT(e.hi, p.hi);
  EXPECT_GE(e.lo, 0.5);
  EXPECT_LE(e.hi, 6.0);
  // the widened level for n = 8: Phi(-sqrt(8 / 7) t_7(0.975)) = Phi(-2.52789) = 0.0057375.
  Rng r3 = Rng::Derive(7, {1}), r4 = Rng::Derive(7, {1});
  const Interval by_hand = BootstrapMeanCi(x, 2000, r3, 1.0 - 2.0 * 0.0057375);
  const Interval again = ExpandedBootstrapMeanCi(x, 2000, r4);
  EXPECT_NEAR(again.lo, by_hand.lo, 1e-3);
  EXPECT_NEAR(again.hi, by_hand.hi, 1e-3);
  const std::vector<double> one{4.0};
  Rng r5(3);
  const Interval single = ExpandedBootstrapMeanCi(one, 100, r5);
  EXPECT_EQ(single.lo, 4.0);
  EXPECT_EQ(single.hi, 4.0);
}

// Two values (a study cell where a metric applies to two trials): the widened level rounds to 1,
// and the interval is the range of the bootstrap means, the two values themselves.
TEST(StatisticsTest, ExpandedBootstrapOfTwoValuesIsTheirRange) {
  const std::vector<double> two{120.0, 310.0};
  Rng rng(5);
  const Interval e = ExpandedBootstrapMeanCi(two, 2000, rng);
  EXPECT_EQ(e.estimate, 215.0);
  EXPECT_EQ(e.lo, 120.0);
  EXPECT_EQ(e.hi, 310.0);
}

}  // namespace
}  // namespace evoball
