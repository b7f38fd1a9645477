#include "nodes/vision/flow_cap.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

namespace grounded::vision {

FlowCap::FlowCap(FlowCapOptions o) : options_(o) {
  auto bad = [](const std::string& m) { throw std::invalid_argument(m); };
  if (!(o.cap_factor > 0) || !std::isfinite(o.cap_factor)) bad("cap_factor: must be finite and > 0");
  if (!(o.still_threshold >= 0) || !std::isfinite(o.still_threshold)) bad("still_threshold: must be finite and >= 0");
  if (!(o.pyr_scale > 0 && o.pyr_scale < 1)) bad("pyr_scale: must be in (0, 1)");
  if (o.levels < 0) bad("levels: must be >= 0");
  if (o.winsize < 1) bad("winsize: must be >= 1");
  if (o.iterations < 1) bad("iterations: must be >= 1");
  if (o.poly_n != 5 && o.poly_n != 7) bad("poly_n: must be 5 or 7");
  if (!(o.poly_sigma > 0)) bad("poly_sigma: must be > 0");
  cv::setNumThreads(0);  // see the header: bit-identical flow on any thread count
}

cv::Mat farneback_flow(const cv::Mat& prev, const cv::Mat& next, const FlowCapOptions& o) {
  cv::Mat flow;
  cv::calcOpticalFlowFarneback(prev, next, flow, o.pyr_scale, o.levels, o.winsize, o.iterations, o.poly_n,
                               o.poly_sigma, 0);
  return flow;
}

cv::Mat dis_flow(const cv::Mat& prev, const cv::Mat& next, DisPreset preset) {
  const int p = preset == DisPreset::ultrafast ? cv::DISOpticalFlow::PRESET_ULTRAFAST
                : preset == DisPreset::fast    ? cv::DISOpticalFlow::PRESET_FAST
                                               : cv::DISOpticalFlow::PRESET_MEDIUM;
  // One instance per call: regions run on several threads, and an instance's buffers are its own.
  // The output starts empty: DIS misreads a flow matrix left over from another size. DIS wants
  // continuous images, and a region of a frame is not.
  auto continuous = [](const cv::Mat& m) { return m.isContinuous() ? m : m.clone(); };
  cv::Mat flow;
  cv::DISOpticalFlow::create(p)->calc(continuous(prev), continuous(next), flow);
  return flow;
}

cv::Mat dense_flow(const cv::Mat& prev, const cv::Mat& next, const FlowCapOptions& o) {
  return o.method == FlowMethod::dis ? dis_flow(prev, next, o.dis_preset) : farneback_flow(prev, next, o);
}

namespace {

// Grows r about its centre to at least `side` px each way, inside `frame` (which is at least that large).
cv::Rect at_least(cv::Rect r, int side, const cv::Rect& frame) {
  if (r.width < side) r.x -= (side - r.width) / 2, r.width = side;
  if (r.height < side) r.y -= (side - r.height) / 2, r.height = side;
  r.x = std::clamp(r.x, frame.x, frame.x + frame.width - r.width);
  r.y = std::clamp(r.y, frame.y, frame.y + frame.height - r.height);
  return r;
}

}  // namespace

double FlowCap::max_flow_in(const cv::Rect& box) const {
  // The field that covers most of the box (a feature's own region, or the whole frame).
  const FlowField* best = nullptr;
  int best_area = 0;
  for (const auto& f : flow_) {
    const int a = (box & f.where).area();
    if (a > best_area) best = &f, best_area = a;
  }
  if (!best) return 0.0;
  const cv::Rect r = (box & best->where) - best->where.tl();
  double hi = 0.0;
  cv::minMaxLoc(best->magnitude(r), nullptr, &hi);
  return hi;
}

void FlowCap::compute_flow(const cv::Mat& gray, const std::vector<RawPosition>& raw, const ParallelFor& parallel) {
  flow_.clear();
  const cv::Rect frame(0, 0, gray.cols, gray.rows);
  std::vector<cv::Rect> regions;
  if (options_.roi_margin < 0) {
    regions.push_back(frame);
  } else {
    const int m = options_.roi_margin;
    for (size_t f = 0; f < raw.size(); ++f) {
      cv::Rect b = raw[f].box.empty() ? prev_raw_[f].box : prev_raw_[f].box.empty() ? raw[f].box : (raw[f].box | prev_raw_[f].box);
      if (b.empty()) continue;
      regions.push_back(cv::Rect(b.x - m, b.y - m, b.width + 2 * m, b.height + 2 * m) & frame);
    }
  }
  if (options_.method == FlowMethod::dis)
    for (cv::Rect& r : regions)
      if (!r.empty()) r = at_least(r, kMinDisSide, frame);
  std::erase_if(regions, [](const cv::Rect& r) { return r.width < 2 || r.height < 2; });
  flow_.assign(regions.size(), {});
  const auto one = [&](std::size_t i) {
    const cv::Mat flow = dense_flow(prev_gray_(regions[i]), gray(regions[i]), options_);
    std::vector<cv::Mat> xy;
    cv::split(flow, xy);
    flow_[i].where = regions[i];
    cv::magnitude(xy[0], xy[1], flow_[i].magnitude);
  };
  parallel(regions.size(), one);
}

void FlowCap::reset() {
  prev_gray_.release();
  flow_.clear();
  prev_raw_.clear();
  prev_out_.clear();
}

std::vector<Eigen::VectorXd> FlowCap::update(const cv::Mat& bgr, const std::vector<RawPosition>& raw,
                                             const ParallelFor& parallel) {
  if (bgr.empty() || bgr.type() != CV_8UC3) throw std::invalid_argument("image: expected a non-empty CV_8UC3 BGR image");
  for (size_t f = 0; f < raw.size(); ++f)
    for (Eigen::Index c = 0; c < raw[f].position.size(); ++c)
      if (!std::isfinite(raw[f].position(c)))
        throw std::invalid_argument("positions: non-finite value for feature " + std::to_string(f) + ", column " +
                                    std::to_string(c));
  if (options_.method == FlowMethod::dis && (bgr.cols < kMinDisSide || bgr.rows < kMinDisSide))
    throw std::invalid_argument("image: DIS flow needs frames of at least " + std::to_string(kMinDisSide) + " x " +
                                std::to_string(kMinDisSide) + " px, got " + std::to_string(bgr.cols) + " x " +
                                std::to_string(bgr.rows));
  cv::Mat gray;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  if (prev_gray_.empty()) {
    prev_gray_ = gray;
    prev_raw_ = raw;
    prev_out_.clear();
    for (const auto& r : raw) prev_out_.push_back(r.position);
    return prev_out_;
  }
  if (gray.size() != prev_gray_.size()) throw std::invalid_argument("image: size changed within an interaction");
  if (raw.size() != prev_raw_.size()) throw std::invalid_argument("positions: feature count changed within an interaction");
  compute_flow(gray, raw, parallel);
  std::vector<Eigen::VectorXd> out(raw.size());
  for (size_t f = 0; f < raw.size(); ++f) {
    const Eigen::VectorXd& prev = prev_out_[f];
    if (raw[f].position.size() != prev.size())
      throw std::invalid_argument("positions: dims of feature " + std::to_string(f) + " changed within an interaction");
    out[f] = raw[f].position;
    const cv::Rect box = !prev_raw_[f].box.empty() ? prev_raw_[f].box : raw[f].box;
    if (box.empty()) {
      out[f].head(2) = prev.head(2);
      continue;
    }
    const double m = max_flow_in(box);
    if (m < options_.still_threshold) {
      out[f].head(2) = prev.head(2);
      continue;
    }
    Eigen::Vector2d d = raw[f].position.head(2) - prev.head(2);
    const double cap = options_.cap_factor * m;
    if (d.norm() > cap) d *= cap / d.norm();
    out[f].head(2) = prev.head(2) + d;
  }
  prev_gray_ = gray;
  prev_raw_ = raw;
  prev_out_ = out;
  return out;
}

}  // namespace grounded::vision
