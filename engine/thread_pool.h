// A small work-sharing thread pool. `run(n, job)` calls job(0..n-1), each
// exactly once, on the pool's workers and on the calling thread, and returns
// when all are done. A job may itself call run() (nested parallelism): a
// waiting thread keeps executing queued jobs, so nesting cannot deadlock.
// Which thread runs which index is unspecified; callers get determinism by
// making each index write only its own outputs. If jobs throw, every job
// still runs to completion and run() rethrows the first exception caught.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace grounded {

class ThreadPool {
 public:
  // threads = total threads including the caller; 1 = run everything inline.
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return threads_; }
  void run(size_t n, const std::function<void(size_t)>& job);

 private:
  struct Batch;
  struct Item {
    std::shared_ptr<Batch> batch;
    size_t index;
  };
  bool run_one(std::unique_lock<std::mutex>& lock);
  void worker();

  int threads_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Item> queue_;
  bool stopping_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace grounded
