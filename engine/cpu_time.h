// CPU time, for the run's profile (provenance.cpu_s always; each node's cpu_seconds with
// `grounded run --profile`): where a node's wall time went on the CPU, and where it went waiting
// (a session waiting for its worker processes, a node blocked on a file). Not deterministic,
// never part of a result. thread_cpu_seconds() is a system call (~1.9 us on the development VM).
#pragma once

namespace grounded {

// CPU seconds used by the calling thread so far (CLOCK_THREAD_CPUTIME_ID).
double thread_cpu_seconds();

struct ProcessCpu {
  double self_s = 0;      // this process, every thread (user + system)
  double children_s = 0;  // its child processes that have ended and been waited for (the sessions' trial workers)
};
ProcessCpu process_cpu();

}  // namespace grounded
