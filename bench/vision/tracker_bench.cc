// Speed of the colour tracker (vision.ColorBlobTracker, the most time-consuming node of a
// chapter-5 run after the session): one 640x480 ZCam frame with three features (hand, block,
// object), and its parts — the BGR -> HSV conversion, one range mask, the three ranges in one pass,
// the largest blob of a mask.
// The frame is drawn from fixed shapes (bench_frame.h), so runs are comparable.
//   bench_vision --benchmark_filter=Tracker   a whole update (three features)
//   bench_vision --benchmark_filter=FlowCap   vision.FlowCap's update (flow_cap_bench.cc)
// Memory: a loop of nothing but updates frees each frame's ~6 MB of images at the top of the heap,
// which glibc then hands back to the kernel and faults in again next time (on the development VM
// that tripled the time); in a run the engine's other allocations keep that memory in the heap.
// main() keeps freed memory in the heap (sim::keep_freed_memory_in_heap) as grounded run does.
#include <benchmark/benchmark.h>

#include "bench/vision/bench_frame.h"
#include "nodes/vision/blob.h"
#include "nodes/vision/color_blob_tracker.h"
#include "sim/render/frame_pool.h"

namespace {

using namespace grounded::vision;

using bench::frame;

BlobTrackerOptions three_features() {
  BlobTrackerOptions o;
  o.features = {{"hand", HsvRange{20, 35, 100, 255, 100, 255}},
                {"block", HsvRange{170, 10, 120, 255, 80, 255}},  // wraps around red
                {"object", HsvRange{100, 130, 120, 255, 80, 255}}};
  return o;
}

void BM_TrackerUpdate(benchmark::State& state) {
  const cv::Mat img = frame();
  ColorBlobTracker tracker(three_features());
  for (auto _ : state) {
    benchmark::DoNotOptimize(tracker.update(img).data());
    if (tracker.frames() >= 1000) tracker.finish();  // keeps the history bounded
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TrackerUpdate)->Unit(benchmark::kMillisecond);

void BM_HsvConversion(benchmark::State& state) {
  const cv::Mat img = frame();
  for (auto _ : state) benchmark::DoNotOptimize(hsv_image(img).data);
}
BENCHMARK(BM_HsvConversion)->Unit(benchmark::kMillisecond);

void BM_RangeMask(benchmark::State& state) {
  const cv::Mat hsv = hsv_image(frame());
  const HsvRange red{170, 10, 120, 255, 80, 255};
  for (auto _ : state) benchmark::DoNotOptimize(hsv_mask(hsv, red).data);
}
BENCHMARK(BM_RangeMask)->Unit(benchmark::kMillisecond);

// The tracker's segmentation: the three features' ranges in one pass (what three BM_RangeMask-like
// masks and their boxes cost before).
void BM_RangeBits(benchmark::State& state) {
  const cv::Mat hsv = hsv_image(frame());
  std::vector<HsvRange> ranges;
  for (const auto& f : three_features().features) ranges.push_back(f.range);
  for (auto _ : state) benchmark::DoNotOptimize(hsv_range_bits(hsv, ranges).bits.data);
}
BENCHMARK(BM_RangeBits)->Unit(benchmark::kMillisecond);

void BM_LargestBlob(benchmark::State& state) {
  const cv::Mat mask = hsv_mask(hsv_image(frame()), HsvRange{100, 130, 120, 255, 80, 255});
  for (auto _ : state) benchmark::DoNotOptimize(largest_blob(mask).area);
}
BENCHMARK(BM_LargestBlob)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  grounded::sim::keep_freed_memory_in_heap(std::size_t{1} << 30);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
