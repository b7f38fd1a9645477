// Real-time factor (simulated seconds per wall second) of one chapter-5-like trial on one core:
// the right arm reaches over the object, the block drops in and rattles, the object is picked up
// (scripted as a kinematic path, as if held), moved, shaken, flipped and dropped, while the hand
// closes and opens. 10 s of simulated time per iteration.
//   bench_sim --benchmark_filter=Physics      physics alone
//   bench_sim --benchmark_filter=Microphone   physics + microphone
//   bench_sim --benchmark_filter=Chapter5     physics + ZCam (20 fps RGB-D) + microphone: what chapter 5 records
//   bench_sim --benchmark_filter=AllSensors   + the two head cameras (15 fps): every sensor on
// A consumer drains the rig after every step, as the HAL does. "/drop" frees every frame at once
// (a consumer that encodes or discards frames: malloc hands the same memory back); "/keep" holds
// every frame of the trial (the HAL's default 200-frame buffers do that for a 10 s trial), so each
// frame is fresh memory the kernel must fault in and zero, which on the development VM costs more
// than rendering the frame.
// Counters: rtf = simulated seconds / wall seconds; rtf_cpu = simulated seconds / CPU seconds of
// the stepping thread, user + system (the same on an idle machine; fairer on a loaded one);
// frames = camera frames per trial.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <iterator>
#include <numbers>
#include <vector>

#include "engine/cpu_time.h"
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

struct Consumer {
  bool keep = false;
  std::vector<TimedRgbd> rgbd;
  std::vector<TimedImage> images;
  std::int64_t frames = 0, audio_samples = 0;
  void drain(SensorRig& rig) {
    std::vector<TimedRgbd> r = rig.drain_rgbd();
    std::vector<TimedImage> i = rig.drain_head_images();
    frames += static_cast<std::int64_t>(r.size() + i.size());
    audio_samples += static_cast<std::int64_t>(rig.drain_audio().size());
    if (keep) {
      std::move(r.begin(), r.end(), std::back_inserter(rgbd));
      std::move(i.begin(), i.end(), std::back_inserter(images));
    }
  }
};

void trial(World& w, SensorRig* rig, Consumer& consumer, Experimenter& e, double seconds) {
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
    if (rig) {
      rig->step();
      consumer.drain(*rig);
    } else {
      w.step();
    }
  }
}

struct Sensors {
  bool any = false, zcam = false, head = false, keep = false;
};

void run(benchmark::State& state, Sensors sensors) {
  const ObjectSpec bucket = find_object(load_shipped_object_set("ch5"), "red_bucket").spec;
  const BlockSpec block = find_block(load_shipped_blocks(), "small_block");
  const double seconds = 10.0;
  double wall = 0, cpu = 0, contacts = 0, frames = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    state.PauseTiming();
    WorldConfig c;
    auto w = std::make_unique<World>(c);
    Experimenter e(*w);
    e.reset(bucket, block, seed++);
    std::unique_ptr<SensorRig> rig;
    if (sensors.any)
      rig = std::make_unique<SensorRig>(*w, SensorRigConfig{.zcam = sensors.zcam, .head_cameras = sensors.head});
    auto consumer = std::make_unique<Consumer>();
    consumer->keep = sensors.keep;
    state.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_seconds();
    trial(*w, rig.get(), *consumer, e, seconds);
    cpu += thread_cpu_seconds() - c0;
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    contacts += static_cast<double>(rig ? rig->drain_contact_events().size() : w->drain_contact_events().size());
    frames += static_cast<double>(consumer->frames);
    benchmark::DoNotOptimize(w->state_hash());
    state.PauseTiming();
    consumer.reset();  // freeing kept frames is not part of the trial
    state.ResumeTiming();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["rtf"] = seconds * n / wall;
  // On a shared (loaded) machine the thread's CPU time is the fairer measure of one core.
  state.counters["rtf_cpu"] = seconds * n / cpu;
  state.counters["contact_events_per_sim_s"] = contacts / (seconds * n);
  state.counters["frames"] = frames / n;
}

void BM_Chapter5TrialPhysics(benchmark::State& state) { run(state, {}); }
void BM_Chapter5TrialMicrophone(benchmark::State& state) { run(state, {.any = true}); }
void BM_Chapter5TrialChapter5Sensors(benchmark::State& state) {
  run(state, {.any = true, .zcam = true, .keep = state.range(0) != 0});
}
void BM_Chapter5TrialAllSensors(benchmark::State& state) {
  run(state, {.any = true, .zcam = true, .head = true, .keep = state.range(0) != 0});
}
BENCHMARK(BM_Chapter5TrialPhysics)->Unit(benchmark::kSecond)->Iterations(2);
BENCHMARK(BM_Chapter5TrialMicrophone)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_Chapter5TrialChapter5Sensors)->ArgName("keep")->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_Chapter5TrialAllSensors)->ArgName("keep")->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace grounded::sim
