// Recycled memory for camera frames (issue 5, speed): a frame the caller has released gives its
// buffer back to the pool that made it, and the next frame of that size reuses it, so a steady
// stream of frames does not make malloc return memory to the kernel and fault it in again (on
// the development VM a fresh 1 MB frame costs more to fault in than to render).
//
// The images are ordinary cv::Mat (refcounted, owned by whoever holds them); only where their
// bytes live differs. A frame from make() has unspecified contents: the caller writes every byte.
// Copies made with clone()/copyTo() use OpenCV's default allocator.
// Lifetime: frames may outlive the pool; their memory is then freed when the last one goes.
// Thread-safety: make() on one thread per pool; frames may be released from any thread.
#pragma once

#include <cstddef>
#include <opencv2/core.hpp>

namespace grounded::sim {

class FramePool {
 public:
  // Keeps at most max_free_bytes of released buffers (the rest are freed at once).
  explicit FramePool(std::size_t max_free_bytes = std::size_t{8} << 20);  // ~6 colour frames
  ~FramePool();
  FramePool(const FramePool&) = delete;
  FramePool& operator=(const FramePool&) = delete;
  FramePool(FramePool&& other) noexcept;  // the moved-from pool is empty: make() throws std::logic_error
  FramePool& operator=(FramePool&& other) noexcept;

  // A continuous rows x cols image of `type` whose memory comes from the pool.
  cv::Mat make(int rows, int cols, int type);

  std::size_t free_bytes() const;  // released buffers held now (for tests)

 private:
  class Allocator;
  Allocator* allocator_;  // deletes itself once the pool and every frame it made are gone
};

// The same cost for frames a pool does not make (every image a vision node allocates, a trial's
// frames freed together): tells glibc to serve images from the heap (not one mmap each) and to
// keep up to `free_bytes` freed at the heap's top instead of handing it back to the kernel after
// every frame, to be faulted in again for the next. Process-wide; a program calls it once at start
// (grounded run, the session's worker processes, the benchmarks).
void keep_freed_memory_in_heap(std::size_t free_bytes);

}  // namespace grounded::sim
