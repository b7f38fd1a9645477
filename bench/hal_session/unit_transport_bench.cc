// What it costs to bring a trial's images from the session's worker processes to the session
// (trial_workers.h), apart from making them: two workers each send units of a chapter-5 trial's
// ZCam frames (250 BGR images of 640 x 480 and 250 float depth images of 320 x 240, 307 MB), made
// once and sent again for every unit; the session takes each unit in order, reads every byte of
// it as a tracker would, and lets it go. Arg 1: through shared memory where slots are free
// (shared_frames.h), the default; arg 0: every byte through the pipes. Second arg: units sent.
// Counters: CPU seconds per unit of the session's process (`session_cpu_s`) and of the workers
// (`workers_cpu_s`, all of them together), and the session's wall time per unit.
#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <chrono>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "hal/session/trial_workers.h"

namespace {

using grounded::hal::RecordedInteraction;
using grounded::hal::RgbdSample;
using grounded::hal::TrialWorkers;
using grounded::hal::UnitResult;

constexpr int kFrames = 250;

double cpu_seconds(int who) {
  rusage u{};
  ::getrusage(who, &u);
  const auto s = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
  return s(u.ru_utime) + s(u.ru_stime);
}

// Every byte read, as the session's trackers read every pixel.
std::uint64_t read_all(const cv::Mat& m) {
  std::uint64_t sum = 0;
  const auto* p = reinterpret_cast<const std::uint64_t*>(m.data);
  for (std::size_t i = 0, n = m.total() * m.elemSize() / 8; i < n; ++i) sum += p[i];
  return sum;
}

void units_through_workers(benchmark::State& state) {
  const bool share = state.range(0) != 0;
  const auto units = std::size_t(state.range(1));
  for (auto _ : state) {
    const double self0 = cpu_seconds(RUSAGE_SELF), children0 = cpu_seconds(RUSAGE_CHILDREN);
    const auto t0 = std::chrono::steady_clock::now();
    std::uint64_t sum = 0;
    {
      TrialWorkers workers(2, units, [](std::size_t) {
        static const std::vector<RgbdSample> frames = [] {
          std::vector<RgbdSample> f;
          cv::RNG rng(7);
          for (int i = 0; i < kFrames; ++i) {
            RgbdSample s{0, std::uint64_t(i), cv::Mat(480, 640, CV_8UC3), cv::Mat(240, 320, CV_32F)};
            rng.fill(s.colour, cv::RNG::UNIFORM, 0, 255);
            rng.fill(s.depth, cv::RNG::UNIFORM, 0.3, 3.0);
            f.push_back(std::move(s));
          }
          return f;
        }();
        UnitResult r;
        RecordedInteraction x;
        x.rgbd = frames;  // shares the images: a unit costs its sending, not its making
        r.interactions.push_back(std::move(x));
        return r;
      }, share);
      for (std::size_t u = 0; u < units; ++u) {
        const UnitResult r = workers.take(u);
        for (const auto& f : r.interactions[0].rgbd) sum += read_all(f.colour) + read_all(f.depth);
      }
    }  // the workers are reaped: their CPU is counted in RUSAGE_CHILDREN
    benchmark::DoNotOptimize(sum);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.counters["session_cpu_s"] = (cpu_seconds(RUSAGE_SELF) - self0) / double(units);
    state.counters["workers_cpu_s"] = (cpu_seconds(RUSAGE_CHILDREN) - children0) / double(units);
    state.counters["wall_s"] = wall / double(units);
  }
}

// 12 units: a short run, in which each worker's slots are written for the first time (on the
// development VM a page's first write costs ~4 us); 48: nearer a long run's steady state.
BENCHMARK(units_through_workers)->ArgNames({"shared", "units"})->ArgsProduct({{0, 1}, {12, 48}})->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
