// Speed of the clustering stage at the thesis's sizes (issue 3):
// X-means on 2000 x 2 and 10000 x 33 points, recursive normalised cut on a
// 2000 x 2000 similarity matrix, consensus of 12 labellings of 20 and of 2000
// objects. Inputs are generated from fixed seeds, so runs are comparable.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>

#include "nodes/cluster/consensus.h"
#include "nodes/cluster/ncut.h"
#include "nodes/cluster/xmeans.h"
#include "nodes/eval/rng.h"

namespace {

using grounded::eval::Rng;
using grounded::eval::uniform01;

double gaussian(Rng& rng) {
  // Box-Muller from the portable uniform draw.
  const double u = 1.0 - uniform01(rng), v = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * 3.141592653589793 * v);
}

// n points in d dimensions around `blobs` centres spaced 6 s.d. apart.
Eigen::MatrixXd blobs(int n, int d, int blobs, std::uint64_t seed) {
  Rng rng(seed);
  Eigen::MatrixXd centres(blobs, d);
  for (int b = 0; b < blobs; ++b) {
    for (int j = 0; j < d; ++j) centres(b, j) = 6.0 * gaussian(rng);
  }
  Eigen::MatrixXd p(n, d);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < d; ++j) p(i, j) = centres(i % blobs, j) + gaussian(rng);
  }
  return p;
}

// Times run() and reports the number it returns (k, ANMI) as a counter.
template <typename Run>
void measure(benchmark::State& state, const char* counter, Run run) {
  double value = 0.0;
  for (auto _ : state) value = run();
  state.counters[counter] = value;
}

void BM_XMeans(benchmark::State& state) {
  const Eigen::MatrixXd p = blobs(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), 5, 1);
  measure(state, "k", [&] {
    const auto r = grounded::cluster::xmeans(p, {.k_max = 20, .seed = 7});
    benchmark::DoNotOptimize(r.labels.data());
    return r.k;
  });
}
BENCHMARK(BM_XMeans)->Args({2000, 2})->Args({10000, 33})->Unit(benchmark::kMillisecond);

// Gaussian similarity of n points in 2-D around 5 centres, as an NW-score
// similarity would be after exp(-cost / sigma); W_ii = 1.
Eigen::MatrixXd similarity(int n) {
  const Eigen::MatrixXd p = blobs(n, 2, 5, 3);
  Eigen::MatrixXd W(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) W(i, j) = std::exp(-(p.row(i) - p.row(j)).squaredNorm() / 8.0);
  }
  return W;
}

void BM_RecursiveNcut(benchmark::State& state) {
  const Eigen::MatrixXd W = similarity(static_cast<int>(state.range(0)));
  measure(state, "k", [&] {
    const auto r = grounded::cluster::recursive_ncut(W);
    benchmark::DoNotOptimize(r.labels.data());
    return r.k;
  });
}
BENCHMARK(BM_RecursiveNcut)->Arg(2000)->Unit(benchmark::kMillisecond);

// The eigen-solve alone, Lanczos versus Eigen's dense solver, at n = 2000.
void BM_SecondEigenpair(benchmark::State& state) {
  const int n = 2000;
  Eigen::MatrixXd W = similarity(n);
  W.diagonal().setZero();  // as recursive_ncut does by default
  const int dense_limit = state.range(0) ? n : 0;
  for (auto _ : state) {
    const auto e = grounded::cluster::second_eigenpair(W, {.dense_limit = dense_limit});
    benchmark::DoNotOptimize(e.x.data());
  }
}
BENCHMARK(BM_SecondEigenpair)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

// 12 categorisations of n objects (the thesis's 12 behaviour-modality
// combinations): noisy copies of a 2-class truth with 2..4 clusters each, 5 %
// of labels missing; supra-consensus over p = 2..10 with all three methods.
std::vector<std::vector<int>> twelve_labelings(int n) {
  Rng rng(11);
  std::vector<std::vector<int>> out;
  for (int q = 0; q < 12; ++q) {
    const int k = 2 + q % 3;
    std::vector<int> l(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      int v = (i % 2) * (k - 1) + (i % 2 == 0 && k == 4 && i % 3 == 0 ? 1 : 0);
      if (uniform01(rng) < 0.15) v = static_cast<int>(grounded::eval::uniform_below(rng, static_cast<std::uint64_t>(k)));
      if (uniform01(rng) < 0.05) v = -1;
      l[i] = v;
    }
    out.push_back(l);
  }
  return out;
}

void BM_Consensus(benchmark::State& state) {
  const auto labelings = twelve_labelings(static_cast<int>(state.range(0)));
  measure(state, "anmi", [&] {
    const auto r = grounded::cluster::consensus(labelings);
    benchmark::DoNotOptimize(r.labels.data());
    return r.anmi;
  });
}
BENCHMARK(BM_Consensus)->Arg(20)->Arg(2000)->Unit(benchmark::kMillisecond);

// One method alone at p = 2..10 on 2000 objects, to see where the time goes.
void BM_ConsensusMethod(benchmark::State& state) {
  const auto labelings = twelve_labelings(2000);
  const auto method = static_cast<grounded::cluster::ConsensusMethod>(state.range(0));
  state.SetLabel(grounded::cluster::to_string(method));
  for (auto _ : state) {
    const auto r = grounded::cluster::consensus(labelings, {.methods = {method}});
    benchmark::DoNotOptimize(r.labels.data());
  }
}
BENCHMARK(BM_ConsensusMethod)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace
