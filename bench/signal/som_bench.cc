// SOM training on 100 000 × 33 columns (default options: 5% sample = 5 000
// columns, 10 epochs) and mapping all 100 000 columns, on 6×6 and 10×10 maps.
#include "nodes/sequence/som.h"

#include <benchmark/benchmark.h>

#include <random>

namespace {

const Eigen::MatrixXd& columns() {
  static const Eigen::MatrixXd x = [] {
    std::mt19937_64 rng(1);
    std::normal_distribution<double> g(0.0, 1.0);
    Eigen::MatrixXd m(33, 100000);
    for (Eigen::Index c = 0; c < m.cols(); ++c)  // log-spectrum-like: smooth level + noise
      for (Eigen::Index r = 0; r < m.rows(); ++r) m(r, c) = 10.0 - 0.1 * double(r) + double(c % 7) + 0.5 * g(rng);
    return m;
  }();
  return x;
}

void BM_SomTrain(benchmark::State& state) {
  grounded::sequence::SomOptions opt;
  opt.rows = opt.cols = int(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(grounded::sequence::train_som(columns(), opt));
  state.SetItemsProcessed(state.iterations() * columns().cols());
}
BENCHMARK(BM_SomTrain)->Arg(6)->Arg(10)->Unit(benchmark::kMillisecond);

void BM_SomMap(benchmark::State& state) {
  grounded::sequence::SomOptions opt;
  opt.rows = opt.cols = int(state.range(0));
  const auto model = grounded::sequence::train_som(columns(), opt);
  for (auto _ : state) benchmark::DoNotOptimize(grounded::sequence::map_columns(model, columns()));
  state.SetItemsProcessed(state.iterations() * columns().cols());
}
BENCHMARK(BM_SomMap)->Arg(6)->Arg(10)->Unit(benchmark::kMillisecond);

}  // namespace
