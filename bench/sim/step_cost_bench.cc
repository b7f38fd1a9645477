// Where one physics step's cost goes (issue 5, "tell what limits it"): the world at rest, the arm
// holding its posture with the hand open, built up one part at a time. For about half of a
// chapter-5 trial the object stands on the table while the arm reaches or waits (these rows hold
// the arm still); the object is upright in half the trials and flipped in the other half.
// Physics only.
//   bench_sim --benchmark_filter=RestingStep      (the _median rows)
// Rows: robot (the arm and hand alone), robot_block (+ the small block on the table), upright
// (+ chapter 5's red bucket standing on its base), flipped (the same bucket on its rim), and
// flipped_no_robot (the flipped bucket and the block without the robot).
// Counters: us_per_step (CPU of the stepping thread, user + system, per 1 ms step), rtf_cpu (the
// real-time factor that cost allows), contact_points (contact points per step, every pair).
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "engine/cpu_time.h"
#include "sim/world/world.h"

namespace grounded::sim {
namespace {

struct RestingScene {
  bool robot = true, block = false;
  std::string object;  // "" = none; a ch5 object name, "/flipped" for its flipped pose
};

void BM_RestingStep(benchmark::State& state, const RestingScene& scene) {
  constexpr int kSteps = 2000;
  WorldConfig c;
  c.with_robot = scene.robot;
  double cpu = 0, points = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto w = std::make_unique<World>(c);
    // The experimenter's marks (sim/world/experimenter.h), without the noise.
    if (!scene.object.empty())
      w->load_object(find_object(load_shipped_object_set("ch5"), scene.object).spec, Placement{0.55, -0.10, 0.0});
    if (scene.block) w->load_block(find_block(load_shipped_blocks(), "small_block"), Placement{0.45, -0.35, 0.0});
    w->step_for(0.5);  // everything comes to rest
    state.ResumeTiming();
    const double c0 = thread_cpu_seconds();
    for (int k = 0; k < kSteps; ++k) {
      w->step();
      for (const ContactPairState& p : w->touching()) points += p.contacts;
    }
    cpu += thread_cpu_seconds() - c0;
    benchmark::DoNotOptimize(w->state_hash());
  }
  const double steps = kSteps * static_cast<double>(state.iterations());
  state.counters["us_per_step"] = 1e6 * cpu / steps;
  state.counters["rtf_cpu"] = steps * c.dt / cpu;
  state.counters["contact_points"] = points / steps;
}

// Three repetitions of five worlds each; read the medians (single runs vary by +-20 % on a shared VM).
#define GROUNDED_RESTING_STEP(name, ...)                                                 \
  BENCHMARK_CAPTURE(BM_RestingStep, name, RestingScene{__VA_ARGS__})                     \
      ->Unit(benchmark::kMillisecond)->Iterations(5)->Repetitions(3)->ReportAggregatesOnly(true)
GROUNDED_RESTING_STEP(robot, .robot = true, .block = false, .object = "");
GROUNDED_RESTING_STEP(robot_block, .robot = true, .block = true, .object = "");
GROUNDED_RESTING_STEP(upright, .robot = true, .block = true, .object = "red_bucket");
GROUNDED_RESTING_STEP(flipped, .robot = true, .block = true, .object = "red_bucket/flipped");
GROUNDED_RESTING_STEP(flipped_no_robot, .robot = false, .block = true, .object = "red_bucket/flipped");

}  // namespace
}  // namespace grounded::sim
