#include "core/thread_pool.h"

#include "core/error.h"

namespace evoball {

void CheckThreadCount(int threads, const std::string& where) {
  if (threads < 1 || threads > kMaxThreads)
    throw InputError(where, 0, "",
                     "must be between 1 and " + std::to_string(kMaxThreads) + " (threads), got " +
                         std::to_string(threads));
}

ThreadPool::ThreadPool(int threads) {
  EVOBALL_CHECK(threads >= 1 && threads <= kMaxThreads,
                "a thread pool needs 1 to kMaxThreads threads");
  for (int w = 1; w < threads; ++w) workers_.emplace_back([this, w] { WorkerLoop(w); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& t : workers_) t.join();
}

void ThreadPool::RunItems(int worker) {
  for (;;) {
    std::size_t index;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (next_ >= job_size_ || error_) return;
      index = next_++;
    }
    try {
      (*job_)(index, worker);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!error_) error_ = std::current_exception();
    }
  }
}

void ThreadPool::WorkerLoop(int worker) {
  std::uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || epoch_ != seen; });
      if (stop_) return;
      seen = epoch_;
    }
    RunItems(worker);
    bool last;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      last = --pending_ == 0;
    }
    if (last) done_.notify_all();
  }
}

void ThreadPool::ParallelFor(std::size_t n, const std::function<void(std::size_t, int)>& fn) {
  if (n == 0) return;
  if (workers_.empty()) {
    for (std::size_t i = 0; i < n; ++i) fn(i, 0);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &fn;
    job_size_ = n;
    next_ = 0;
    error_ = nullptr;
    pending_ = static_cast<int>(workers_.size());
    ++epoch_;
  }
  wake_.notify_all();
  RunItems(0);
  std::exception_ptr error;
  {
    // every worker checks in for every job, even one that woke after the items ran out, so
    // that none can touch the job (or the error) once this call has returned.
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return pending_ == 0; });
    job_ = nullptr;
    error = error_;
    error_ = nullptr;
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace evoball
