#include "sim/render/frame_pool.h"

#include <malloc.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <mutex>
#include <new>
#include <stdexcept>
#include <utility>

namespace grounded::sim {

// OpenCV calls allocate() from Mat::create and deallocate() when the last Mat sharing a buffer
// goes (through MatAllocator::unmap). Buffers are kept by size, newest last, up to the budget.
class FramePool::Allocator : public cv::MatAllocator {
 public:
  explicit Allocator(std::size_t max_free_bytes) : max_free_(max_free_bytes) {}

  ~Allocator() override {
    for (auto& [size, buffer] : free_) std::free(buffer);
  }

  cv::UMatData* allocate(int dims, const int* sizes, int type, void* data, std::size_t* step, cv::AccessFlag,
                         cv::UMatUsageFlags) const override {
    std::size_t total = CV_ELEM_SIZE(type);
    for (int i = dims - 1; i >= 0; --i) {
      if (step) {
        if (data && step[i] != cv::Mat::AUTO_STEP) total = step[i];
        else step[i] = total;
      }
      total *= static_cast<std::size_t>(sizes[i]);
    }
    auto* u = new cv::UMatData(this);
    u->size = total;
    if (data) {  // wraps caller-owned memory: nothing to pool
      u->data = u->origdata = static_cast<uchar*>(data);
      u->flags = static_cast<cv::UMatData::MemoryFlag>(u->flags | cv::UMatData::USER_ALLOCATED);
      return u;
    }
    u->data = u->origdata = take(total);
    return u;
  }

  bool allocate(cv::UMatData* u, cv::AccessFlag, cv::UMatUsageFlags) const override { return u != nullptr; }

  void deallocate(cv::UMatData* u) const override {
    if (!u) return;
    const bool user = (u->flags & cv::UMatData::USER_ALLOCATED) != 0;
    uchar* buffer = u->origdata;
    const std::size_t size = u->size;
    delete u;
    if (!user) give_back(buffer, size);
  }

  // The pool's owner is gone: free what is held, and this object once no frame is outstanding.
  void orphan() {
    bool last;
    {
      std::lock_guard lock(mutex_);
      orphaned_ = true;
      for (auto& [size, buffer] : free_) std::free(buffer);
      free_.clear();
      free_bytes_ = 0;
      last = outstanding_ == 0;
    }
    if (last) delete this;
  }

  std::size_t free_bytes() const {
    std::lock_guard lock(mutex_);
    return free_bytes_;
  }

 private:
  uchar* take(std::size_t size) const {
    {
      std::lock_guard lock(mutex_);
      ++outstanding_;
      if (auto it = free_.find(size); it != free_.end()) {
        uchar* b = it->second;
        free_.erase(it);
        free_bytes_ -= size;
        return b;
      }
    }
    // 64-byte alignment like OpenCV's own allocator; aligned_alloc needs a multiple of it.
    void* p = std::aligned_alloc(64, (size + 63) / 64 * 64);
    if (!p) {
      std::lock_guard lock(mutex_);
      --outstanding_;
      throw std::bad_alloc();
    }
    return static_cast<uchar*>(p);
  }

  void give_back(uchar* buffer, std::size_t size) const {
    bool last = false;
    {
      std::lock_guard lock(mutex_);
      --outstanding_;
      if (!orphaned_ && free_bytes_ + size <= max_free_) {
        free_.emplace(size, buffer);
        free_bytes_ += size;
        buffer = nullptr;
      }
      last = orphaned_ && outstanding_ == 0;
    }
    std::free(buffer);
    if (last) delete this;
  }

  const std::size_t max_free_;
  mutable std::mutex mutex_;
  mutable std::multimap<std::size_t, uchar*> free_;
  mutable std::size_t free_bytes_ = 0;
  mutable std::size_t outstanding_ = 0;
  bool orphaned_ = false;
};

FramePool::FramePool(std::size_t max_free_bytes) : allocator_(new Allocator(max_free_bytes)) {}

FramePool::~FramePool() {
  if (allocator_) allocator_->orphan();
}

FramePool::FramePool(FramePool&& other) noexcept : allocator_(std::exchange(other.allocator_, nullptr)) {}

FramePool& FramePool::operator=(FramePool&& other) noexcept {
  if (this != &other) {
    if (allocator_) allocator_->orphan();
    allocator_ = std::exchange(other.allocator_, nullptr);
  }
  return *this;
}

cv::Mat FramePool::make(int rows, int cols, int type) {
  if (!allocator_) throw std::logic_error("FramePool::make: the pool was moved from");
  cv::Mat m;
  m.allocator = allocator_;
  m.create(rows, cols, type);
  // The buffer remembers its allocator (UMatData::currAllocator) for its release; the Mat must
  // not, or a later create() on it could reach a pool that is gone.
  m.allocator = nullptr;
  return m;
}

std::size_t FramePool::free_bytes() const { return allocator_ ? allocator_->free_bytes() : 0; }

void keep_freed_memory_in_heap(std::size_t free_bytes) {
  ::mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest: a 1.2 MB frame is never an mmap of its own
  ::mallopt(M_TRIM_THRESHOLD, static_cast<int>(std::min<std::size_t>(free_bytes, std::size_t{1} << 30)));
}

}  // namespace grounded::sim
