// A session's units run in worker processes (hal::Session, SessionOptions::workers).
//
// Why processes: ODE's random generator (QuickStep's row order) is one per process, so two
// worlds cannot be stepped on two threads and stay deterministic; forked workers each have
// their own. Unit u runs in worker u % N, which runs its units in order and writes each result
// to its pipe; the session takes them back in protocol order (take(0), take(1), ...), so a
// worker is at most one unit ahead of the session (its write blocks until the session reads).
// The results do not depend on N: each unit runs in a world of its own (session_unit.h).
// A unit's large images go through memory shared with its worker (shared_frames.h) where slots
// are free, the rest of it through the pipe; the bytes that arrive are the same either way.
//
// The workers are forked when this is constructed, from the thread that constructs it; they run
// only `run` (the session's simulation code: ODE, the renderer, the microphone) and end with
// _exit, never returning into the caller's code. Constructing it while another thread of the
// process holds a lock that `run` needs would deadlock the child, so the session builds it
// before it hands out anything (in its constructor). Not thread-safe.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

#include "hal/session/session_unit.h"
#include "hal/session/shared_frames.h"
#include "sim/render/frame_pool.h"

namespace grounded::hal {

class TrialWorkers {
 public:
  using RunUnit = std::function<UnitResult(std::size_t unit)>;
  // Throws std::runtime_error if a pipe or a process cannot be made (those made are ended).
  // share_frames false sends every image through the pipes (for tests and benchmarks).
  TrialWorkers(int workers, std::size_t units, RunUnit run, bool share_frames = true);
  ~TrialWorkers();  // ends every worker still running and waits for it
  TrialWorkers(const TrialWorkers&) = delete;
  TrialWorkers& operator=(const TrialWorkers&) = delete;

  // The result of unit `unit`, which must be the next one in order. Throws std::runtime_error
  // naming the worker if it died before writing it.
  UnitResult take(std::size_t unit);
  int size() const { return static_cast<int>(workers_.size()); }

 private:
  struct Worker {
    pid_t pid = -1;
    int fd = -1;  // read end of its pipe
    std::unique_ptr<SharedFrames> frames;  // mapped before its fork: the images it hands over
  };
  [[noreturn]] static void serve(int worker, int workers, std::size_t units, const RunUnit& run, int fd,
                                 SharedFrames* frames);
  std::string why_ended(Worker& w, bool still_writing);  // reaps it (stopping it first if still writing)
  void end_all();

  std::vector<Worker> workers_;
  std::size_t next_ = 0, units_ = 0;
  // The images of the units taken that found no free shared slot: a chapter-5 trial brings
  // ~300 MB of images, released as the graph consumes them; this keeps enough for the next
  // trial to reuse.
  sim::FramePool frames_{std::size_t{512} << 20};
};

}  // namespace grounded::hal
