// Speed of vision.FlowCap's update (chapter 6's flow correction): one 640x480 frame after another,
// the hand, the block and the object moving 4 px right and 2 px down and back, three features.
// Dense flow by Farneback or DIS (FlowCapOptions::method), over the whole frame or only around the
// blobs (roi_margin 64, as graphs/ch6_dependency.yaml); on one thread (the graph's threads take
// the features' regions in turn, which this measures as their sum).
//   bench_vision --benchmark_filter=FlowCap
#include <benchmark/benchmark.h>

#include "bench/vision/bench_frame.h"
#include "nodes/vision/flow_cap.h"

namespace {

using namespace grounded::vision;

// The three shapes of bench_frame.h, moved by s: their boxes and centres, as the tracker gives them.
std::vector<RawPosition> features(cv::Point s) {
  std::vector<RawPosition> out;
  for (const cv::Rect& box : {bench::kHandBox, bench::kBlockBox, bench::kObjectBox}) {
    const cv::Rect b = box + s;
    out.push_back({Eigen::Vector2d(b.x + 0.5 * b.width, b.y + 0.5 * b.height), b});
  }
  return out;
}

// state.range(0): 0 Farneback, 1 DIS (fast); state.range(1): roi_margin (-1 = whole frame).
void BM_FlowCap(benchmark::State& state) {
  FlowCapOptions o;
  o.method = state.range(0) == 0 ? FlowMethod::farneback : FlowMethod::dis;
  o.roi_margin = static_cast<int>(state.range(1));
  FlowCap cap(o);
  const cv::Point moved(4, 2);
  const cv::Mat frames[2] = {bench::frame(), bench::frame(moved)};
  const std::vector<RawPosition> raw[2] = {features({0, 0}), features(moved)};
  cap.update(frames[0], raw[0]);
  int k = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(cap.update(frames[k], raw[k]).data());
    k = 1 - k;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["max_flow_object"] = cap.max_flow_in(raw[1 - k][2].box);
}
BENCHMARK(BM_FlowCap)
    ->ArgNames({"dis", "roi_margin"})
    ->Args({0, -1})
    ->Args({0, 64})
    ->Args({1, -1})
    ->Args({1, 64})
    ->Unit(benchmark::kMillisecond);

}  // namespace
