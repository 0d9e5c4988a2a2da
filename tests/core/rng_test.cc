#include "core/rng.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

#include "core/hash.h"

namespace evoball {
namespace {

TEST(RngTest, SameSeedSameStream) {
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.Next(), b.Next());
}

TEST(RngTest, DerivedStreamsDifferPerKey) {
  std::set<std::uint64_t> firsts;
  for (std::uint64_t g = 0; g < 10; ++g)
    for (std::uint64_t i = 0; i < 10; ++i)
      for (std::uint64_t t = 0; t < 10; ++t) firsts.insert(Rng::Derive(7, {g, i, t}).Next());
  EXPECT_EQ(firsts.size(), 1000u);
  // key order matters: (1, 2) and (2, 1) are different streams.
  EXPECT_NE(Rng::Derive(7, {1, 2}).Next(), Rng::Derive(7, {2, 1}).Next());
  EXPECT_NE(Rng::Derive(7, {1}).Next(), Rng::Derive(8, {1}).Next());
}

TEST(RngTest, UniformMomentsAndRange) {
  Rng rng(1);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = rng.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_NEAR(sum2 / n - 0.25, 1.0 / 12.0, 0.002);
}

TEST(RngTest, UniformIntCoversRangeEvenly) {
  Rng rng(3);
  int counts[7] = {};
  for (int i = 0; i < 70000; ++i) ++counts[rng.UniformInt(7)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
  for (int i = 0; i < 1000; ++i) {
    const int v = rng.UniformInt(-3, 3);
    EXPECT_GE(v, -3);
    EXPECT_LE(v, 3);
  }
}

TEST(RngTest, NormalMoments) {
  Rng rng(5);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double z = rng.Normal(2.0, 3.0);
    sum += z;
    sum2 += z * z;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 2.0, 0.03);
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), 3.0, 0.03);
}

TEST(RngTest, NormalsGivesTheSameValuesAndStateAsNormalCalls) {
  // counts below, at and above a batch of 32 pairs, odd and even, with and without a cached
  // second value at the start
  for (int n : {0, 1, 2, 3, 31, 63, 64, 65, 127, 200}) {
    for (bool spare : {false, true}) {
      Rng a(static_cast<std::uint64_t>(100 + n)), b(static_cast<std::uint64_t>(100 + n));
      if (spare) {
        EXPECT_EQ(a.Normal(), b.Normal());
      }
      std::vector<double> calls(static_cast<std::size_t>(n)), batch(calls.size());
      for (double& z : calls) z = a.Normal();
      b.Normals(batch.data(), n);
      for (int i = 0; i < n; ++i)
        ASSERT_EQ(std::bit_cast<std::uint64_t>(calls[i]), std::bit_cast<std::uint64_t>(batch[i]))
            << "n " << n << ", spare " << spare << ", deviate " << i;
      // the same cached second value and generator state after
      EXPECT_EQ(a.Normal(), b.Normal()) << "n " << n << ", spare " << spare;
      EXPECT_EQ(a.state(), b.state()) << "n " << n << ", spare " << spare;
    }
  }
}

TEST(RngTest, GoldenHashPinsTheStream) {
  // pins the generator and derivation: any change here changes every result in the project.
  Fnv1a h;
  Rng rng = Rng::Derive(2026, {1, 2, 3});
  for (int i = 0; i < 1000; ++i) h.Add(rng.Next());
  for (int i = 0; i < 1000; ++i) h.Add(rng.Normal());
  EXPECT_EQ(h.value(), 0x9302e316ba76c5f6ULL) << std::hex << h.value();
}

}  // namespace
}  // namespace evoball
