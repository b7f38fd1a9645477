// Real-time factor (simulated seconds per wall second) of one chapter-5-like trial on one core:
// the right arm reaches over the object, the block drops in and rattles, the object is picked up
// (scripted as a kinematic path, as if held), moved, shaken, flipped and dropped, while the hand
// closes and opens. 10 s of simulated time per iteration.
//   bench_sim --benchmark_filter=Physics   physics alone
//   bench_sim --benchmark_filter=Sensors   plus the ZCam (20 fps RGB-D), two head cameras (15 fps), microphone
//   bench_sim --benchmark_filter=Microphone physics plus the microphone only
// Counters: rtf = simulated seconds / wall seconds; rtf_cpu = simulated seconds / CPU seconds of
// the stepping thread (the same on an idle machine; fairer on a loaded one).
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <numbers>

#include "sim/robot/robot.h"
#include "sim/world/experimenter.h"
#include "sim/world/sensor_rig.h"

namespace grounded::sim {
namespace {

// The object's scripted path relative to its start: lift, move right, shake, flip, drop.
Eigen::Isometry3d object_path(const Eigen::Isometry3d& start, double t) {
  using std::numbers::pi;
  auto ramp = [](double x) { return 0.5 - 0.5 * std::cos(pi * std::clamp(x, 0.0, 1.0)); };
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  d.z() = 0.15 * ramp((t - 3.0) / 1.0) - 0.13 * ramp((t - 8.5) / 0.3);  // lift, then drop most of the way
  d.y() = -0.2 * ramp((t - 4.0) / 1.0);                                 // move to the right
  if (t > 5.0 && t < 6.5) d.x() = 0.03 * std::sin(2 * pi * 3 * (t - 5.0));  // shake
  Eigen::Isometry3d p = start;
  p.translation() += d;
  p.rotate(Eigen::AngleAxisd(pi * ramp((t - 6.8) / 1.2), Eigen::Vector3d::UnitX()));  // flip
  return p;
}

void trial(World& w, SensorRig* rig, Experimenter& e, double seconds) {
  Arm& arm = w.robot().arm(0);
  const Eigen::Isometry3d start = w.pose(e.object_id());
  // Block released from the hand's height over the object at t = 1.5 s.
  const double dt = w.config().dt;
  const int steps = static_cast<int>(seconds / dt);
  bool dropped = false;
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    if (k == 0) {
      Eigen::Isometry3d over(Eigen::Translation3d(0.55, -0.10, 0.40));
      over.linear() = Arm::palm_down(0.0);
      arm.move_grasp_to(over);
    }
    if (!dropped && t >= 1.5) {
      w.set_pose(e.block_id(), Eigen::Isometry3d(Eigen::Translation3d(0.56, -0.09, 0.35)));
      dropped = true;
    }
    if (k == 2500) arm.hand().close();
    if (k == 9000) arm.hand().open();
    if (t >= 3.0) {
      if (t < 3.0 + dt) w.set_kinematic(e.object_id(), true);
      const Eigen::Isometry3d now = w.pose(e.object_id()), next = object_path(start, t + dt);
      const Eigen::AngleAxisd r(next.rotation() * now.rotation().transpose());
      w.set_velocity(e.object_id(), (next.translation() - now.translation()) / dt, r.axis() * r.angle() / dt);
    }
    if (t >= 8.8 && t < 8.8 + dt) w.set_kinematic(e.object_id(), false);
    if (rig) rig->step();
    else w.step();
  }
}

void run(benchmark::State& state, bool sensors, bool cameras = true) {
  const ObjectSpec bucket = find_object(load_shipped_object_set("ch5"), "red_bucket").spec;
  const BlockSpec block = find_block(load_shipped_blocks(), "small_block");
  const double seconds = 10.0;
  double wall = 0, cpu = 0, contacts = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    state.PauseTiming();
    WorldConfig c;
    auto w = std::make_unique<World>(c);
    Experimenter e(*w);
    e.reset(bucket, block, seed++);
    std::unique_ptr<SensorRig> rig;
    if (sensors) rig = std::make_unique<SensorRig>(*w, SensorRigConfig{.zcam = cameras, .head_cameras = cameras});
    state.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    timespec c0{}, c1{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
    trial(*w, rig.get(), e, seconds);
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu += (c1.tv_sec - c0.tv_sec) + 1e-9 * (c1.tv_nsec - c0.tv_nsec);
    contacts += static_cast<double>(rig ? rig->drain_contact_events().size() : w->drain_contact_events().size());
    benchmark::DoNotOptimize(w->state_hash());
  }
  state.counters["rtf"] = seconds * static_cast<double>(state.iterations()) / wall;
  // On a shared (loaded) machine the thread's CPU time is the fairer measure of one core.
  state.counters["rtf_cpu"] = seconds * static_cast<double>(state.iterations()) / cpu;
  state.counters["contact_events_per_sim_s"] = contacts / (seconds * static_cast<double>(state.iterations()));
}

void BM_Chapter5TrialPhysics(benchmark::State& state) { run(state, false); }
void BM_Chapter5TrialSensors(benchmark::State& state) { run(state, true); }
void BM_Chapter5TrialMicrophoneOnly(benchmark::State& state) { run(state, true, false); }
BENCHMARK(BM_Chapter5TrialPhysics)->Unit(benchmark::kSecond)->Iterations(2);
BENCHMARK(BM_Chapter5TrialSensors)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_Chapter5TrialMicrophoneOnly)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace grounded::sim
