#include "nodes/vision/color_blob_tracker.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace grounded::vision {

ColorBlobTracker::ColorBlobTracker(BlobTrackerOptions options) : options_(std::move(options)) {
  if (options_.features.empty()) throw std::invalid_argument("features: at least one tracked feature is needed");
  if (options_.min_area < 1) throw std::invalid_argument("min_area: must be >= 1");
  std::set<std::string> names;
  for (size_t i = 0; i < options_.features.size(); ++i) {
    const auto& f = options_.features[i];
    const std::string what = "features[" + std::to_string(i) + "]";
    if (f.name.empty()) throw std::invalid_argument(what + ".name: empty");
    if (!names.insert(f.name).second) throw std::invalid_argument(what + ".name: duplicate '" + f.name + "'");
    check_hsv_range(f.range, what + " ('" + f.name + "')");
    if (!(f.expected_area >= 0.0) || !std::isfinite(f.expected_area))
      throw std::invalid_argument(what + ".expected_area: must be finite and >= 0");
  }
  state_.assign(options_.features.size(), {});
}

double depth_at(const cv::Mat& depth, cv::Size colour, double x, double y, const cv::Rect& box) {
  if (depth.empty()) return 0.0;
  const double sx = double(depth.cols) / colour.width, sy = double(depth.rows) / colour.height;
  const int u = std::clamp(int(std::lround(x * sx)), 0, depth.cols - 1);
  const int v = std::clamp(int(std::lround(y * sy)), 0, depth.rows - 1);
  const float d = depth.at<float>(v, u);
  if (d > 0.0f && std::isfinite(d)) return d;
  // Fallback: median of the valid readings under the blob's box.
  const int u0 = std::clamp(int(std::floor(box.x * sx)), 0, depth.cols), v0 = std::clamp(int(std::floor(box.y * sy)), 0, depth.rows);
  const int u1 = std::clamp(int(std::ceil((box.x + box.width) * sx)), 0, depth.cols);
  const int v1 = std::clamp(int(std::ceil((box.y + box.height) * sy)), 0, depth.rows);
  std::vector<float> valid;
  for (int r = v0; r < v1; ++r)
    for (int c = u0; c < u1; ++c) {
      const float e = depth.at<float>(r, c);
      if (e > 0.0f && std::isfinite(e)) valid.push_back(e);
    }
  if (valid.empty()) return 0.0;
  std::nth_element(valid.begin(), valid.begin() + valid.size() / 2, valid.end());
  return valid[valid.size() / 2];
}

const std::vector<FeatureObservation>& ColorBlobTracker::update(const cv::Mat& bgr, const cv::Mat& depth) {
  if (bgr.empty() || bgr.type() != CV_8UC3) throw std::invalid_argument("image: expected a non-empty CV_8UC3 BGR image");
  if (!depth.empty() && depth.type() != CV_32FC1) throw std::invalid_argument("depth: expected CV_32FC1 metres");
  const int mode = depth.empty() ? 0 : 1;
  if (depth_mode_ >= 0 && mode != depth_mode_)
    throw std::invalid_argument("depth: frame " + std::to_string(history_.size()) +
                                (mode ? " has a depth image, earlier frames had none" : " has no depth image, earlier frames had one"));
  depth_mode_ = mode;
  current_.assign(options_.features.size(), {});
  const cv::Mat hsv = hsv_image(bgr);  // once for every feature (the conversion costs more than a mask)
  RangeBits bits;                      // the features' masks, 8 at a time in one pass
  for (size_t f = 0; f < options_.features.size(); ++f) {
    const auto& feature = options_.features[f];
    State& s = state_[f];
    FeatureObservation& o = current_[f];
    if (f % 8 == 0) {
      std::vector<HsvRange> ranges;
      for (size_t g = f; g < std::min(f + 8, options_.features.size()); ++g) ranges.push_back(options_.features[g].range);
      bits = hsv_range_bits(hsv, ranges);
    }
    const Blob blob = largest_blob(bits, int(f % 8), options_.min_area);
    if (blob.found) {
      if (!s.seen) s.expected = feature.expected_area > 0 ? feature.expected_area : double(blob.area);
      s.seen = true;
      s.x = blob.x;
      s.y = blob.y;
      const double z = depth_at(depth, bgr.size(), blob.x, blob.y, blob.box);
      if (z > 0) s.z = z;
      o.visible = true;
      o.area = blob.area;
      o.box = blob.box;
      o.confidence = std::min(1.0, blob.area / s.expected);
    }
    o.x = s.x;
    o.y = s.y;
    o.z = s.z;
  }
  history_.push_back(current_);
  return current_;
}

std::vector<FeatureTrack> ColorBlobTracker::finish() {
  const Eigen::Index n = Eigen::Index(history_.size());
  const int dims = depth_mode_ == 1 ? 3 : 2;
  std::vector<FeatureTrack> out(options_.features.size());
  for (size_t f = 0; f < out.size(); ++f) {
    FeatureTrack& t = out[f];
    t.name = options_.features[f].name;
    t.positions = Eigen::MatrixXd::Zero(n, dims);
    t.confidence = Eigen::VectorXd::Zero(n);
    Eigen::Index first = -1;
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto& o = history_[size_t(i)][f];
      if (o.visible && first < 0) first = i;
      t.positions(i, 0) = o.x;
      t.positions(i, 1) = o.y;
      if (dims == 3) t.positions(i, 2) = o.z;
      t.confidence(i) = o.confidence;
    }
    t.seen = first >= 0;
    for (Eigen::Index i = 0; i < first; ++i) t.positions.row(i) = t.positions.row(first);
    // z before the first depth reading: back-fill with the first non-zero z.
    if (dims == 3) {
      Eigen::Index fz = -1;
      for (Eigen::Index i = 0; i < n && fz < 0; ++i)
        if (t.positions(i, 2) > 0) fz = i;
      for (Eigen::Index i = 0; i < fz; ++i) t.positions(i, 2) = t.positions(fz, 2);
    }
  }
  history_.clear();
  state_.assign(options_.features.size(), {});
  depth_mode_ = -1;
  return out;
}

void ColorBlobTracker::set_range(const std::string& name, const HsvRange& range) {
  for (auto& f : options_.features)
    if (f.name == name) {
      check_hsv_range(range, "colour of '" + name + "'");
      f.range = range;
      return;
    }
  throw std::invalid_argument("no tracked feature '" + name + "'");
}

}  // namespace grounded::vision
