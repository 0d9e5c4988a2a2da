#pragma once
/// @file A fixed pool of worker threads with a blocking ParallelFor. Work items are independent;
/// each gets its index and the worker's id (for per-worker state such as a simulator instance).

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace evoball {

/// Upper bound on the threads of one pool (threads): more than this is a typo, not a machine.
inline constexpr int kMaxThreads = 256;

/// Throws InputError naming `where` (a flag such as "--threads", or a file) unless
/// 1 <= threads <= kMaxThreads.
void CheckThreadCount(int threads, const std::string& where);

/// Runs index ranges on N threads (the calling thread is worker 0). Not re-entrant.
class ThreadPool {
 public:
  /// 1 <= threads <= kMaxThreads; threads == 1 runs everything on the caller.
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  /// Number of workers, including the caller.
  int size() const { return static_cast<int>(workers_.size()) + 1; }

  /// Calls fn(index, worker) for index in [0, n), blocking until all are done. Items are handed
  /// out dynamically; results must not depend on which worker runs which item. After an item
  /// throws, no further items start; the first exception is rethrown here once every worker has
  /// left the job (so fn and what it captures may be destroyed as soon as this returns).
  void ParallelFor(std::size_t n, const std::function<void(std::size_t, int)>& fn);

 private:
  void WorkerLoop(int worker);
  void RunItems(int worker);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  const std::function<void(std::size_t, int)>* job_ = nullptr;
  std::size_t job_size_ = 0;
  std::size_t next_ = 0;
  int pending_ = 0;  // workers that have not yet left the current job
  std::uint64_t epoch_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace evoball
