#include "nodes/eval/shuffle_baseline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "nodes/eval/contingency.h"
#include "nodes/eval/information.h"
#include "nodes/eval/rng.h"

namespace grounded::eval {

MeanSd mean_sd(std::span<const double> values) {
  MeanSd out;
  if (values.empty()) return out;
  double sum = 0.0;
  for (double v : values) sum += v;
  out.mean = sum / static_cast<double>(values.size());
  if (values.size() > 1) {
    double ss = 0.0;
    for (double v : values) ss += (v - out.mean) * (v - out.mean);
    out.sd = std::sqrt(ss / static_cast<double>(values.size() - 1));
  }
  return out;
}

ShuffleBaseline shuffle_baseline(std::span<const int> truth, std::span<const int> clusters,
                                 const ShuffleBaselineOptions& options) {
  if (options.shuffles < 1) {
    throw std::invalid_argument("shuffles: must be at least 1, got " +
                                std::to_string(options.shuffles));
  }
  const Contingency c = contingency(truth, clusters, "truth", "clusters");
  std::vector<int> y, k;
  for (int i : c.items) {
    y.push_back(truth[i]);
    k.push_back(clusters[i]);
  }
  ShuffleBaseline out;
  out.expected = expected_mutual_information(c);
  Rng rng(options.seed);
  out.values.reserve(static_cast<std::size_t>(options.shuffles));
  for (int r = 0; r < options.shuffles; ++r) {
    shuffle(std::span<int>(y), rng);
    out.values.push_back(information_gain(y, k));
  }
  const MeanSd ms = mean_sd(out.values);
  out.mean = ms.mean;
  out.sd = ms.sd;
  std::vector<double> sorted = out.values;
  std::sort(sorted.begin(), sorted.end());
  const double pos = 0.95 * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  out.p95 = sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
  return out;
}

}  // namespace grounded::eval
