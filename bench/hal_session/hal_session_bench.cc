// One chapter-5 trial (red_bucket, seed 3: look, grasp block, position above, drop block, grasp
// object, move right, shake, flip, drop object; audio and RGB-D recorded as the protocol says)
// through hal::Session, on `sim` and on `wam:emulated` (the WAM driver, CAN frames on the virtual
// bus, the puck emulator, the same world and sensor rig). Counters: simulated seconds and the
// real-time factor (simulated / wall). The session's construction (the WAM's start-up) is
// included: it is part of what a run pays.
#include <benchmark/benchmark.h>

#include <chrono>

#include "hal/session/protocol.h"
#include "hal/session/session.h"

namespace {

void one_trial(benchmark::State& state, const char* binding) {
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    grounded::hal::Protocol p = grounded::hal::load_shipped_protocol("ch5");
    p.objects = {"red_bucket"};
    grounded::hal::SessionOptions o;
    o.seed = 3;
    o.trials = 1;
    o.binding = binding;
    grounded::hal::Session session(p, o);
    grounded::hal::RecordedInteraction r;
    std::size_t interactions = 0;
    while (session.next(r)) ++interactions;
    benchmark::DoNotOptimize(interactions);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.counters["sim_s"] = session.progress().sim_seconds;
    state.counters["realtime_x"] = session.progress().sim_seconds / wall;
  }
}

BENCHMARK_CAPTURE(one_trial, sim, "sim")->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK_CAPTURE(one_trial, wam_emulated, "wam:emulated")->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
