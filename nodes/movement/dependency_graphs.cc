// Movement dependency graphs: Griffith 2011 §6.3.3 (sliding 45-frame window,
// incremental contingency tables), §6.3.4 (G-test, alpha 0.05), §6.4.2 (graph
// → number whose binary digits are the edges → string). The bit order and the
// string alphabet are our choice (the thesis does not give them).
#include "nodes/movement/dependency_graphs.h"

#include <stdexcept>

namespace grounded::movement {
namespace {

constexpr char kAlphabet[] = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz+/";

}  // namespace

std::vector<std::pair<int, int>> feature_pairs(int features) {
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < features; ++i)
    for (int j = i + 1; j < features; ++j) pairs.emplace_back(i, j);
  return pairs;
}

DependencyGraphs dependency_graphs(const Eigen::MatrixXd& movement, const DependencyOptions& options) {
  const Eigen::Index frames = movement.rows();
  const int features = int(movement.cols());
  if (features < 2 || features > 8)
    throw std::invalid_argument("dependency_graphs: movement needs 2 to 8 feature columns, got " +
                                std::to_string(features));
  if (options.window < 2)
    throw std::invalid_argument("dependency_graphs: window must be >= 2, got " + std::to_string(options.window));
  if (!(options.alpha > 0 && options.alpha < 1))
    throw std::invalid_argument("dependency_graphs: alpha must be in (0, 1), got " + std::to_string(options.alpha));
  for (Eigen::Index r = 0; r < frames; ++r)
    for (int c = 0; c < features; ++c)
      if (movement(r, c) != 0.0 && movement(r, c) != 1.0)
        throw std::invalid_argument("movement: value at row " + std::to_string(r) + ", column " + std::to_string(c) +
                                    " is not 0 or 1");

  DependencyGraphs out;
  out.pairs = feature_pairs(features);
  const int npairs = int(out.pairs.size());
  const Eigen::Index windows = frames >= options.window ? frames - options.window + 1 : 0;
  out.edges.setZero(windows, npairs);
  out.p_values.setOnes(windows, npairs);
  out.edge_counts.assign(std::size_t(windows), 0);
  out.codes.assign(std::size_t(windows), 0);

  std::vector<Contingency2x2> tables(static_cast<std::size_t>(npairs));
  auto count = [&](Eigen::Index frame, int delta) {
    for (int k = 0; k < npairs; ++k) {
      const int a = movement(frame, out.pairs[std::size_t(k)].first) != 0.0;
      const int b = movement(frame, out.pairs[std::size_t(k)].second) != 0.0;
      tables[std::size_t(k)].n[a][b] += delta;
    }
  };
  for (Eigen::Index t = 0; t < std::min<Eigen::Index>(frames, options.window - 1); ++t) count(t, +1);
  for (Eigen::Index w = 0; w < windows; ++w) {
    count(w + options.window - 1, +1);  // the window's last frame enters
    std::uint32_t code = 0;
    for (int k = 0; k < npairs; ++k) {
      const GTestResult g = g_test(tables[std::size_t(k)]);
      const bool edge = g.p < options.alpha;
      out.p_values(w, k) = g.p;
      out.edges(w, k) = edge ? 1 : 0;
      out.edge_counts[std::size_t(w)] += edge ? 1 : 0;
      code = (code << 1) | (edge ? 1u : 0u);
    }
    out.codes[std::size_t(w)] = code;
    count(w, -1);  // the window's first frame leaves before the next window
  }
  if (npairs <= 6) {
    out.string.reserve(std::size_t(windows));
    for (std::uint32_t code : out.codes) out.string.push_back(kAlphabet[code]);
  }
  return out;
}

}  // namespace grounded::movement
