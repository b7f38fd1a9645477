#include "hal/session/trial_workers.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include "hal/session/unit_codec.h"

namespace grounded::hal {

namespace {

// Each worker's shared slots: for two workers, room for two chapter-5 trials' ZCam frames each
// (250 colour images of 0.9 MB, 250 depth images of 0.3 MB a trial) beside the trial the graph
// is consuming; 768 MiB each, reserved only as written. More workers share 1.5 GiB.
std::vector<SharedFrames::SizeClass> shared_slots(int workers) {
  const std::size_t slots = std::max<std::size_t>(64, std::size_t(1024) / std::size_t(std::max(workers, 2)));
  return {{std::size_t{512} << 10, slots}, {std::size_t{1} << 20, slots}};
}

}  // namespace

TrialWorkers::TrialWorkers(int workers, std::size_t units, RunUnit run, bool share_frames) : units_(units) {
  if (workers < 1) throw std::invalid_argument("session workers: " + std::to_string(workers) + " (need at least 1)");
  const pid_t parent = ::getpid();
  for (int w = 0; w < workers; ++w) {
    std::unique_ptr<SharedFrames> frames;
    try {
      if (share_frames) frames = std::make_unique<SharedFrames>(shared_slots(workers));
    } catch (const std::runtime_error&) {
      // No shared memory to be had (a tight address-space limit): this worker's images go through
      // its pipe, as fast as before this existed.
    }
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) {
      end_all();
      throw std::runtime_error(std::string("session workers: cannot make a pipe: ") + std::strerror(errno));
    }
    // A trial's recording is hundreds of megabytes; a larger pipe means fewer wake-ups.
    (void)::fcntl(fds[1], F_SETPIPE_SZ, 1 << 20);
    const pid_t pid = ::fork();
    if (pid < 0) {
      ::close(fds[0]), ::close(fds[1]);
      end_all();
      throw std::runtime_error(std::string("session workers: cannot start a process: ") + std::strerror(errno));
    }
    if (pid == 0) {
      // The child: it must not outlive the session, nor read the other workers' pipes.
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(1);
      ::close(fds[0]);
      for (const Worker& other : workers_) ::close(other.fd);
      serve(w, workers, units, run, fds[1], frames.get());
    }
    ::close(fds[1]);
    workers_.push_back({pid, fds[0], std::move(frames)});
  }
}

void TrialWorkers::serve(int worker, int workers, std::size_t units, const RunUnit& run, int fd,
                         SharedFrames* frames) {
  // A unit's frames (hundreds of megabytes) are freed together once written: kept in the heap,
  // the next unit's frames reuse them instead of faulting fresh pages in.
  sim::keep_freed_memory_in_heap(std::size_t{1} << 30);
  int status = 0;
  try {
    for (std::size_t u = std::size_t(worker); u < units; u += std::size_t(workers)) {
      UnitResult r = run(u);
      write_unit(fd, r, frames);
      if (r.error != UnitResult::Error::None) break;  // the session stops at this unit
    }
  } catch (...) {
    status = 1;  // the session went away (a write failed) or the unit could not be encoded
  }
  ::close(fd);
  ::_exit(status);  // no destructors, no atexit handlers, no stdio buffers of the parent's
}

UnitResult TrialWorkers::take(std::size_t unit) {
  if (unit != next_ || unit >= units_)
    throw std::logic_error("session workers: unit " + std::to_string(unit) + " taken out of order");
  Worker& w = workers_[unit % workers_.size()];
  UnitResult r;
  bool got = false;
  try {
    got = read_unit(w.fd, r, frames_, w.frames.get());
  } catch (const UnitRecordCutShort& e) {  // it died part-way
    throw std::runtime_error(std::string(e.what()) + ": " + why_ended(w, false));
  } catch (const std::exception& e) {       // unreadable: it may still be writing
    throw std::runtime_error(std::string(e.what()) + ": " + why_ended(w, true));
  }
  if (!got) throw std::runtime_error("session worker " + std::to_string(unit % workers_.size()) +
                                     " ended before its unit " + std::to_string(unit) + ": " + why_ended(w, false));
  ++next_;
  return r;
}

std::string TrialWorkers::why_ended(Worker& w, bool still_writing) {
  if (w.pid <= 0) return "ended";
  // A worker whose record could not be read may be blocked writing the rest: stop it rather than
  // wait for it. One whose pipe reached its end is exiting: wait for its status.
  if (still_writing) ::kill(w.pid, SIGKILL);
  int status = 0;
  while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
  }
  w.pid = -1;
  if (still_writing) return "its record could not be read, so it was stopped";
  if (WIFSIGNALED(status)) return std::string("killed by signal ") + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  return "ended";
}

void TrialWorkers::end_all() {
  for (Worker& w : workers_) {
    if (w.fd >= 0) ::close(w.fd), w.fd = -1;  // a worker blocked writing gets EPIPE and ends
    if (w.pid > 0) {
      ::kill(w.pid, SIGKILL);  // one still simulating need not finish its unit
      while (::waitpid(w.pid, nullptr, 0) < 0 && errno == EINTR) {
      }
      w.pid = -1;
    }
  }
  workers_.clear();
}

TrialWorkers::~TrialWorkers() { end_all(); }

}  // namespace grounded::hal
