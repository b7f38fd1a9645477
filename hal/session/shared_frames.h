// Camera frames handed from a session's trial worker to the session through shared memory
// (trial_workers.h; issue 7, speed). A chapter-5 trial records ~300 MB of images; through the
// worker's pipe each byte was copied into the kernel and out again, and the session's reader
// spun on the pipe's lock while the worker wrote: ~7 % of a chapter-5 run's CPU (perf, session
// 19). Here the worker copies a frame once, into a free slot of memory mapped shared before the
// fork, and the pipe carries only the slot's number; the session's cv::Mat is that slot, and
// the slot is free again when the session's last Mat of it goes.
//
// Slots come in size classes (e.g. 512 KiB for the ZCam's 320 x 240 float depth, 1 MiB for a
// 640 x 480 BGR image); a frame takes the lowest free slot of the first class, in the order given,
// that it fits. When none is free (the
// graph still holds that many frames) or a frame fits no class, put() says so and the caller
// sends the bytes through the pipe as before: slower, never wrong, never blocking.
//
// Ownership: one writer (the worker: put) and one reader (the session: take) per SharedFrames;
// a slot's state is an atomic in the shared mapping (free, or holding a frame for the session).
// The worker writes a slot only while it is free, and the session frees it only after its last
// read (the release store pairs with the worker's acquire load). Frames may outlive the object;
// the mapping goes when the object and every frame are gone. Memory is mapped NORESERVE: a page
// costs memory only once a frame has been written to it.
#pragma once

#include <cstddef>
#include <vector>

#include <opencv2/core.hpp>

namespace grounded::hal {

class SharedFrames {
 public:
  struct SizeClass {
    std::size_t slot_bytes = 0;
    std::size_t slots = 0;
  };
  // Maps the memory (before a fork, so both processes share it). Throws std::runtime_error if it
  // cannot be mapped, std::invalid_argument for a class of no slots or of zero bytes.
  explicit SharedFrames(const std::vector<SizeClass>& classes);
  ~SharedFrames();
  SharedFrames(const SharedFrames&) = delete;
  SharedFrames& operator=(const SharedFrames&) = delete;

  // Worker side: copies `m` (any layout) into a free slot it fits and hands the slot to the
  // session; returns the slot's number, or -1 when no slot it fits is free (send the bytes).
  long put(const cv::Mat& m);

  // Session side: the frame that put() wrote to `slot`, as a continuous rows x cols Mat of `type`
  // over the shared memory. Its last release frees the slot. Throws std::runtime_error for a slot
  // that does not exist, holds no frame, or is smaller than the frame.
  cv::Mat take(long slot, int rows, int cols, int type);

  std::size_t slots() const;       // in all classes
  std::size_t free_slots() const;  // free now (for tests)

 private:
  class Memory;
  Memory* memory_;  // deletes itself once this and every frame taken from it are gone
};

}  // namespace grounded::hal
