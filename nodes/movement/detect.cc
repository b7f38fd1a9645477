// Movement detection: Griffith 2011 §4.2.2 (δ over two consecutive frames, box
// filter). The thesis gives no formula for "changed by more than δ"; we use the
// Euclidean norm of the position difference (see detect.h).
#include "nodes/movement/detect.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace grounded::movement {
void check_track(const Eigen::MatrixXd& track, const std::string& what) {
  for (Eigen::Index r = 0; r < track.rows(); ++r)
    for (Eigen::Index c = 0; c < track.cols(); ++c)
      if (!std::isfinite(track(r, c)))
        throw std::invalid_argument(what + ": non-finite value at row " + std::to_string(r) + ", column " +
                                    std::to_string(c));
}

Signal raw_movement(const Eigen::MatrixXd& track, double delta) {
  if (!(delta >= 0)) throw std::invalid_argument("detect: delta must be >= 0, got " + std::to_string(delta));
  check_track(track);
  Signal out(static_cast<std::size_t>(track.rows()), 0);
  for (Eigen::Index t = 1; t < track.rows(); ++t)
    out[std::size_t(t)] = (track.row(t) - track.row(t - 1)).norm() > delta ? 1 : 0;
  return out;
}

Signal box_filter(const Signal& signal, int width) {
  if (width < 1 || width % 2 == 0)
    throw std::invalid_argument("detect: width must be odd and >= 1, got " + std::to_string(width));
  const std::ptrdiff_t n = std::ptrdiff_t(signal.size()), half = width / 2;
  // Prefix sums keep the filter O(n) for any width.
  std::vector<int> prefix(std::size_t(n) + 1, 0);
  for (std::ptrdiff_t i = 0; i < n; ++i) prefix[std::size_t(i) + 1] = prefix[std::size_t(i)] + (signal[std::size_t(i)] ? 1 : 0);
  Signal out(signal.size(), 0);
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const std::ptrdiff_t lo = std::max<std::ptrdiff_t>(0, i - half), hi = std::min(n, i + half + 1);
    const int moving = prefix[std::size_t(hi)] - prefix[std::size_t(lo)];
    out[std::size_t(i)] = 2 * moving > hi - lo ? 1 : 0;
  }
  return out;
}

Signal detect_movement(const Eigen::MatrixXd& track, const DetectOptions& options) {
  if (track.cols() < 1 || track.cols() > 3)
    throw std::invalid_argument("track: expected 1 to 3 columns ([x,y] or [x,y,z]), got " + std::to_string(track.cols()));
  if (options.width < 1 || options.width % 2 == 0)
    throw std::invalid_argument("detect: width must be odd and >= 1, got " + std::to_string(options.width));
  return box_filter(raw_movement(track, options.delta), options.width);
}

}  // namespace grounded::movement
