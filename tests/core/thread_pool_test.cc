#include "core/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/rng.h"

namespace evoball {
namespace {

TEST(ThreadPoolTest, EveryIndexRunsOnce) {
  for (int threads : {1, 2, 4}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
    for (int round = 0; round < 20; ++round) {
      std::vector<std::atomic<int>> hits(1000);
      pool.ParallelFor(hits.size(), [&](std::size_t i, int worker) {
        EXPECT_GE(worker, 0);
        EXPECT_LT(worker, threads);
        ++hits[i];
      });
      for (auto& h : hits) ASSERT_EQ(h.load(), 1);
    }
  }
}

TEST(ThreadPoolTest, EmptyRangeIsANoOp) {
  ThreadPool pool(2);
  pool.ParallelFor(0, [](std::size_t, int) { FAIL(); });
}

TEST(ThreadPoolTest, ExceptionPropagatesAndPoolStaysUsable) {
  ThreadPool pool(2);
  EXPECT_THROW(pool.ParallelFor(100,
                                [](std::size_t i, int) {
                                  if (i == 50) throw std::runtime_error("boom");
                                }),
               std::runtime_error);
  std::atomic<int> n{0};
  pool.ParallelFor(10, [&](std::size_t, int) { ++n; });
  EXPECT_EQ(n.load(), 10);
}

TEST(ThreadPoolTest, ThreadCountIsBounded) {
  EXPECT_NO_THROW(CheckThreadCount(kMaxThreads, "--threads"));
  EXPECT_NO_THROW(CheckThreadCount(1, "--threads"));
  try {
    CheckThreadCount(100000, "--threads");
    FAIL() << "100000 threads accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "--threads");
    EXPECT_NE(std::string(e.what()).find("256"), std::string::npos) << e.what();
  }
  EXPECT_THROW(CheckThreadCount(0, "--threads"), InputError);
  EXPECT_THROW(CheckThreadCount(-3, "--threads"), InputError);
}

// A worker that wakes only after the caller has finished the job's items (the first item threw,
// so items remain unclaimed) must not run the job once ParallelFor has returned: the job and
// its captures are gone by then.
TEST(ThreadPoolTest, NoWorkerRunsAJobAfterItsExceptionWasRethrown) {
  ThreadPool pool(16);
  std::atomic<bool> open{false};
  std::atomic<int> in_flight{0};
  std::atomic<int> late_calls{0};
  for (int round = 0; round < 3000; ++round) {
    open = true;
    try {
      pool.ParallelFor(64, [&](std::size_t i, int) {
        ++in_flight;
        if (!open) ++late_calls;
        --in_flight;
        if (i == 0) throw std::runtime_error("first");
      });
    } catch (const std::runtime_error&) {
    }
    open = false;
    ASSERT_EQ(in_flight.load(), 0) << "round " << round;
  }
  EXPECT_EQ(late_calls.load(), 0);
}

// Many short jobs with random throws on pools of 2..16 threads: each item runs at most once,
// every item runs when nothing throws, the rethrown exception is one that an item threw, and no
// item runs after ParallelFor returned.
TEST(ThreadPoolTest, StressRandomThrows) {
  for (int threads = 2; threads <= 16; ++threads) {
    ThreadPool pool(threads);
    Rng rng = Rng::Derive(20261218, {static_cast<std::uint64_t>(threads)});
    std::atomic<bool> open{false};
    std::atomic<int> late_calls{0};
    for (int job = 0; job < 200; ++job) {
      const std::size_t n = rng.UniformInt(std::uint64_t{40});
      const double p_throw = rng.Bernoulli(0.5) ? 0.0 : rng.Uniform(0.0, 0.2);
      std::vector<char> throws(n);
      bool any_throw = false;
      for (auto& t : throws) {
        t = rng.Bernoulli(p_throw) ? 1 : 0;
        any_throw |= t != 0;
      }
      std::vector<std::atomic<int>> hits(n);
      std::atomic<int> in_flight{0};
      open = true;
      std::string caught;
      try {
        pool.ParallelFor(n, [&](std::size_t i, int worker) {
          ++in_flight;
          if (!open || worker < 0 || worker >= threads) ++late_calls;
          ++hits[i];
          --in_flight;
          if (throws[i]) throw std::runtime_error(std::to_string(i));
        });
      } catch (const std::runtime_error& e) {
        caught = e.what();
      }
      open = false;
      ASSERT_EQ(in_flight.load(), 0);
      for (std::size_t i = 0; i < n; ++i) {
        ASSERT_LE(hits[i].load(), 1) << "item " << i << " ran twice";
        if (!any_throw) {
          ASSERT_EQ(hits[i].load(), 1) << "item " << i << " skipped";
        }
      }
      if (any_throw) {
        ASSERT_FALSE(caught.empty()) << "an exception was swallowed";
        const std::size_t i = std::stoul(caught);
        ASSERT_LT(i, n);
        ASSERT_TRUE(throws[i]);
        ASSERT_EQ(hits[i].load(), 1);
      } else {
        ASSERT_TRUE(caught.empty());
      }
    }
    EXPECT_EQ(late_calls.load(), 0) << threads << " threads";
  }
}

}  // namespace
}  // namespace evoball
