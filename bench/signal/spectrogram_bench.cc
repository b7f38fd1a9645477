// Spectrogram real-time factor: seconds of 44.1 kHz audio processed per
// second of wall time (counter "realtime_factor"), thesis parameters.
#include "nodes/audio/spectrogram.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace {

std::vector<float> noise_and_tones(double seconds, double rate) {
  std::vector<float> x(std::size_t(seconds * rate));
  std::uint32_t s = 1;
  for (std::size_t i = 0; i < x.size(); ++i) {
    s = s * 1664525u + 1013904223u;
    x[i] = 0.1f * (float(s >> 8) / float(1 << 24) - 0.5f) + 0.3f * float(std::sin(0.05 * double(i)));
  }
  return x;
}

void BM_Spectrogram(benchmark::State& state) {
  using namespace grounded::audio;
  const double rate = 44100.0, seconds = 10.0;
  const std::vector<float> x = noise_and_tones(seconds, rate);
  SpectrogramOptions opt;
  opt.mode = state.range(0) == 0 ? Mode::kFold64 : Mode::kBands;
  Spectrogram s(rate, opt);
  for (auto _ : state) benchmark::DoNotOptimize(s.compute(x));
  state.SetLabel(state.range(0) == 0 ? "fold64" : "bands");
  state.counters["realtime_factor"] =
      benchmark::Counter(seconds * double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Spectrogram)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
