#include "engine/cpu_time.h"

#include <sys/resource.h>

#include <ctime>

namespace grounded {

double thread_cpu_seconds() {
  timespec t{};
  if (::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t) != 0) return 0.0;
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

namespace {
double seconds(const rusage& u) {
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
}  // namespace

ProcessCpu process_cpu() {
  ProcessCpu out;
  rusage u{};
  if (::getrusage(RUSAGE_SELF, &u) == 0) out.self_s = seconds(u);
  if (::getrusage(RUSAGE_CHILDREN, &u) == 0) out.children_s = seconds(u);
  return out;
}

}  // namespace grounded
