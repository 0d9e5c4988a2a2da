#pragma once
/// @file The project's only source of randomness: xoshiro256++ seeded through SplitMix64.
/// Streams are derived from (run seed, generation, individual, trial, ...) so that results do
/// not depend on thread count or evaluation order. Sampling is implemented here (not with
/// <random> distributions) so that numbers are identical across standard libraries.

#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace evoball {

/// One SplitMix64 step: advances state and returns a well-mixed 64-bit value.
constexpr std::uint64_t SplitMix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// Mixes a seed with a list of stream coordinates into an independent 64-bit seed.
constexpr std::uint64_t DeriveSeed(std::uint64_t seed, std::initializer_list<std::uint64_t> keys) {
  std::uint64_t state = seed ^ 0x6a09e667f3bcc909ULL;
  std::uint64_t h = SplitMix64(state);
  for (std::uint64_t k : keys) {
    state = h ^ (k * 0xd1b54a32d192ed03ULL + 0x8cb92ba72f3d8dd7ULL);
    h = SplitMix64(state);
  }
  return h;
}

/// xoshiro256++ generator with uniform, integer, normal and Bernoulli sampling. Small, POD-like
/// (copyable state); one per evaluation, never shared between threads.
class Rng {
 public:
  /// Seeds the four state words from SplitMix64(seed).
  explicit Rng(std::uint64_t seed = 0) { Seed(seed); }

  /// An independent generator for the stream (seed, keys...), e.g. Derive(run, {gen, ind, trial}).
  static Rng Derive(std::uint64_t seed, std::initializer_list<std::uint64_t> keys) {
    return Rng(DeriveSeed(seed, keys));
  }

  /// Re-seeds; clears any cached normal deviate.
  void Seed(std::uint64_t seed) {
    std::uint64_t sm = seed;
    for (auto& w : s_) w = SplitMix64(sm);
    has_spare_ = false;
  }

  /// Next raw 64-bit value.
  std::uint64_t Next() {
    const std::uint64_t result = Rotl(s_[0] + s_[3], 23) + s_[0];
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }

  /// Uniform double in [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
  /// Uniform double in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  /// Uniform integer in [0, n), n > 0 (Lemire's nearly divisionless method).
  std::uint64_t UniformInt(std::uint64_t n) {
    __extension__ using U128 = unsigned __int128;
    U128 m = static_cast<U128>(Next()) * n;
    auto low = static_cast<std::uint64_t>(m);
    if (low < n) {
      const std::uint64_t threshold = -n % n;
      while (low < threshold) {
        m = static_cast<U128>(Next()) * n;
        low = static_cast<std::uint64_t>(m);
      }
    }
    return static_cast<std::uint64_t>(m >> 64);
  }
  /// Uniform integer in [lo, hi], inclusive.
  int UniformInt(int lo, int hi) {
    return lo + static_cast<int>(UniformInt(static_cast<std::uint64_t>(hi - lo) + 1));
  }
  /// True with probability p.
  bool Bernoulli(double p) { return Uniform() < p; }
  /// Standard normal deviate (Marsaglia polar method, caching the second value).
  double Normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u, v, s;
    do {
      u = 2.0 * Uniform() - 1.0;
      v = 2.0 * Uniform() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * f;
    has_spare_ = true;
    return u * f;
  }
  /// n standard normal deviates into out: the same values as n calls of Normal() and the same
  /// state after (the cached second value included). The accepted pairs are drawn first, then
  /// their logarithms and square roots are taken in a loop of independent calls, which overlap.
  void Normals(double* out, int n) noexcept {
    int i = 0;
    if (n > 0 && has_spare_) {
      has_spare_ = false;
      out[i++] = spare_;
    }
    constexpr int kChunk = 32;                                      // pairs per batch
    double u[kChunk + 1], v[kChunk + 1], s[kChunk + 1], f[kChunk];  // + 1: a rejected draw's slot
    while (i < n) {
      const int pairs = (n - i + 1) / 2 < kChunk ? (n - i + 1) / 2 : kChunk;
      // Normal()'s rejection loop for each pair, without a branch on the outcome: every
      // candidate is stored and the slot advances only when it is accepted
      for (int k = 0; k < pairs;) {
        const double a = 2.0 * Uniform() - 1.0;
        const double b = 2.0 * Uniform() - 1.0;
        const double q = a * a + b * b;
        u[k] = a;
        v[k] = b;
        s[k] = q;
        k += static_cast<int>(q < 1.0 && q != 0.0);
      }
      for (int k = 0; k < pairs; ++k) f[k] = std::log(s[k]);
      // sqrt(-2 log(s) / s): a correctly rounded division and square root (of a positive value),
      // two at a time where SSE2 has them, which std::sqrt's errno check keeps from vectorising
      int j = 0;
#if defined(__SSE2__)
      for (; j + 1 < pairs; j += 2) {
        const __m128d q =
            _mm_div_pd(_mm_mul_pd(_mm_set1_pd(-2.0), _mm_loadu_pd(f + j)), _mm_loadu_pd(s + j));
        _mm_storeu_pd(f + j, _mm_sqrt_pd(q));
      }
#endif
      for (; j < pairs; ++j) f[j] = std::sqrt(-2.0 * f[j] / s[j]);
      for (int k = 0; k < pairs; ++k) {
        out[i++] = u[k] * f[k];
        if (i < n) {
          out[i++] = v[k] * f[k];
        } else {
          spare_ = v[k] * f[k];
          has_spare_ = true;
        }
      }
    }
  }
  /// Normal deviate with the given mean and standard deviation.
  double Normal(double mean, double sd) { return mean + sd * Normal(); }

  /// The raw state (for checkpoints and tests).
  const std::array<std::uint64_t, 4>& state() const { return s_; }

 private:
  static constexpr std::uint64_t Rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

  std::array<std::uint64_t, 4> s_{};
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace evoball
