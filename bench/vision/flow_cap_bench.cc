// Speed of vision.FlowCap's update (chapter 6's flow correction): one 640x480 frame after another,
// the hand, the block and the object moving 4 px right and 2 px down and back, three features.
// Dense flow by Farneback or DIS (FlowCapOptions::method), over the whole frame or only around the
// blobs (roi_margin 64, as graphs/ch6_dependency.yaml); on one thread (the graph's threads take
// the features' regions in turn, which this measures as their sum). FlowCapBatch: what the node
// does, 16 frames pushed and drained at once, their regions on 1 or 2 threads.
//   bench_vision --benchmark_filter=FlowCap
#include <benchmark/benchmark.h>

#include <thread>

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
// state.range(0): threads; Farneback, roi_margin 64. Items: frames.
void BM_FlowCapBatch(benchmark::State& state) {
  FlowCapOptions o;
  o.roi_margin = 64;
  FlowCap cap(o);
  const int threads = static_cast<int>(state.range(0));
  const grounded::ParallelFor on_threads = [threads](std::size_t n, const std::function<void(std::size_t)>& body) {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        for (std::size_t i = std::size_t(t); i < n; i += std::size_t(threads)) body(i);
      });
    for (auto& t : pool) t.join();
  };
  const cv::Point moved(4, 2);
  const cv::Mat frames[2] = {bench::frame(), bench::frame(moved)};
  const std::vector<RawPosition> raw[2] = {features({0, 0}), features(moved)};
  cap.update(frames[0], raw[0]);
  constexpr int kBatch = 16;
  for (auto _ : state) {
    for (int k = 0; k < kBatch; ++k) cap.push(frames[(k + 1) % 2], raw[(k + 1) % 2]);
    benchmark::DoNotOptimize(cap.drain(on_threads).data());
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
}
BENCHMARK(BM_FlowCapBatch)->ArgNames({"threads"})->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK(BM_FlowCap)
    ->ArgNames({"dis", "roi_margin"})
    ->Args({0, -1})
    ->Args({0, 64})
    ->Args({1, -1})
    ->Args({1, 64})
    ->Unit(benchmark::kMillisecond);

}  // namespace
