#include "engine/thread_pool.h"

#include <exception>

namespace grounded {

struct ThreadPool::Batch {
  const std::function<void(size_t)>* job;
  size_t remaining;          // guarded by the pool mutex
  std::exception_ptr error;  // the first exception a job threw (guarded too)
};

ThreadPool::ThreadPool(int threads) : threads_(threads < 1 ? 1 : threads) {
  for (int i = 1; i < threads_; ++i) workers_.emplace_back([this] { worker(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  cv_.notify_all();
  for (auto& t : workers_) t.join();
}

bool ThreadPool::run_one(std::unique_lock<std::mutex>& lock) {
  if (queue_.empty()) return false;
  Item item = std::move(queue_.front());
  queue_.pop_front();
  lock.unlock();
  std::exception_ptr error;
  try {
    (*item.batch->job)(item.index);
  } catch (...) {
    error = std::current_exception();
  }
  lock.lock();
  if (error && !item.batch->error) item.batch->error = error;
  if (--item.batch->remaining == 0) cv_.notify_all();
  return true;
}

void ThreadPool::worker() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    if (run_one(lock)) continue;
    if (stopping_) return;
    cv_.wait(lock);
  }
}

void ThreadPool::run(size_t n, const std::function<void(size_t)>& job) {
  if (n == 0) return;
  if (threads_ == 1 || n == 1) {
    for (size_t i = 0; i < n; ++i) job(i);
    return;
  }
  auto batch = std::make_shared<Batch>(Batch{&job, n, nullptr});
  std::unique_lock<std::mutex> lock(mutex_);
  for (size_t i = 0; i < n; ++i) queue_.push_back({batch, i});
  cv_.notify_all();
  while (batch->remaining > 0) {
    if (!run_one(lock)) cv_.wait(lock);
  }
  if (batch->error) std::rethrow_exception(batch->error);
}

}  // namespace grounded
