// What the simulated sensors cost per frame and per simulated second, on one core.
// Budget (issue 5): the simulation must run >= 20x real time with every sensor on; RGB-D at
// 20 fps then leaves ~2.5 ms per RGB-D frame, colour cameras at 15 fps ~3.3 ms per frame.
#include <benchmark/benchmark.h>

#include <vector>

#include "sim/render/cameras.h"
#include "sim/render/demo_scene.h"
#include "sim/render/counter_rng.h"
#include "sim/sound/microphone_synth.h"

namespace grounded::sim {
namespace {

void BM_ZCamRgbdFrame(benchmark::State& state) {
  const SceneView scene = demo_tabletop_scene();
  ZCamOptions o;
  o.colour.world_from_camera = demo_head_camera_pose();
  o.add_noise = state.range(0) != 0;
  ZCam cam(o);
  std::uint64_t frame = 0;
  for (auto _ : state) benchmark::DoNotOptimize(cam.capture(scene, frame++));
  state.counters["primitives"] = static_cast<double>(scene.primitives.size());
  state.SetLabel(o.add_noise ? "640x480 colour + 320x240 depth, noise on" : "noise off");
}
BENCHMARK(BM_ZCamRgbdFrame)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_ColourCameraFrame(benchmark::State& state) {
  const SceneView scene = demo_tabletop_scene();
  ColourCameraOptions o;
  o.camera.world_from_camera = demo_head_camera_pose();
  ColourCamera cam(o);
  std::uint64_t frame = 0;
  for (auto _ : state) benchmark::DoNotOptimize(cam.capture(scene, frame++));
  state.SetLabel("640x480 colour, noise on");
}
BENCHMARK(BM_ColourCameraFrame)->Unit(benchmark::kMillisecond);

// The ZCam's depth sensor as its own 320x240 camera at the head pose.
CameraModel depth_camera_320x240() {
  CameraModel cam;
  cam.width = 320, cam.height = 240, cam.fx = cam.fy = 262.5, cam.cx = 159.5, cam.cy = 119.5;
  cam.world_from_camera = demo_head_camera_pose();
  return cam;
}

void BM_DepthOnlyPass(benchmark::State& state) {
  const SceneView scene = demo_tabletop_scene();
  const CameraModel cam = depth_camera_320x240();
  Rasterizer r;
  RenderOptions ro;
  ro.colour = false;
  for (auto _ : state) benchmark::DoNotOptimize(r.render(scene, cam, ro));
  state.counters["triangles_in"] = static_cast<double>(r.last_stats().triangles_in);
  state.counters["triangles_drawn"] = static_cast<double>(r.last_stats().triangles_drawn);
}
BENCHMARK(BM_DepthOnlyPass)->Unit(benchmark::kMillisecond);

// The ZCam's depth model alone (edges, dropout, additive noise) on a 320x240 depth image.
void BM_DepthNoise320x240(benchmark::State& state) {
  Rasterizer r;
  RenderOptions ro;
  ro.colour = false;
  const cv::Mat clean = r.render(demo_tabletop_scene(), depth_camera_320x240(), ro).depth.clone();
  const DepthNoise noise(DepthNoiseOptions{}, 7);
  cv::Mat depth;
  std::uint64_t frame = 0;
  for (auto _ : state) {
    clean.copyTo(depth);
    noise.apply(clean, depth, frame++);
    benchmark::DoNotOptimize(depth.data);
  }
}
BENCHMARK(BM_DepthNoise320x240)->Unit(benchmark::kMicrosecond);

// One simulated second of a block rattling in a plastic bucket (an impact every ~30 ms, both
// bodies ringing) with sliding in between, pushed step by step as the physics would, plus room
// noise. Counter sim_s_per_wall_s is the real-time factor.
void BM_MicrophoneRattle(benchmark::State& state) {
  // Representative modal parameters (graphs/materials.yaml ships the real ones).
  const SoundMaterial plastic{900, 45, 0.6, 12}, metal{650, 4, 0.9, 24};
  const bool rattle = state.range(0) != 0;
  std::vector<ContactEvent> steps;  // one event per 1 ms step
  SplitMix64 rng(3);
  for (int k = 0; k < 1000; ++k) {
    ContactEvent e;
    e.time_s = 0.001 * k + 0.0005;
    e.body_a = 1, e.body_b = 2;
    e.material_a = k % 7 == 0 ? metal : plastic;
    e.material_b = plastic;
    e.size_a_m = 0.25, e.size_b_m = 0.05;
    e.position_world = {0.75, 0, 0.85};
    // Alternate between separate bounces (new contact every 30 ms) and sliding contact.
    e.normal_impulse = k % 30 == 0 ? 0.02 * (1.5 + rng.uniform_pm1()) : (k % 30 < 20 ? 0.0005 : 0.0);
    e.sliding_speed = k % 30 < 20 ? 0.2 : 0.0;
    steps.push_back(e);
  }
  double t0 = 0;
  MicrophoneSynth synth;
  std::vector<std::int16_t> out;
  for (auto _ : state) {
    out.clear();
    for (int k = 0; k < 1000; ++k) {
      if (rattle && steps[k].normal_impulse > 0) {
        ContactEvent e = steps[k];
        e.time_s += t0;
        synth.push(std::span(&e, 1));
      }
      synth.render_until(t0 + 0.001 * (k + 1), out);
    }
    t0 += 1.0;
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["modes_now"] = synth.stats().active_modes;
  state.SetLabel(rattle ? "rattle + sliding + room" : "room noise only");
}
BENCHMARK(BM_MicrophoneRattle)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace grounded::sim
