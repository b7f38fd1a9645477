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

double FlowCap::max_flow_in(const std::vector<FlowField>& fields, const cv::Rect& box) {
  // The field that covers most of the box (a feature's own region, or the whole frame).
  const FlowField* best = nullptr;
  int best_area = 0;
  for (const auto& f : fields) {
    const int a = (box & f.where).area();
    if (a > best_area) best = &f, best_area = a;
  }
  if (!best) return 0.0;
  const cv::Rect r = (box & best->where) - best->where.tl();
  double hi = 0.0;
  cv::minMaxLoc(best->magnitude(r), nullptr, &hi);
  return hi;
}

double FlowCap::max_flow_in(const cv::Rect& box) const { return max_flow_in(flow_, box); }

std::vector<cv::Rect> FlowCap::flow_regions(const cv::Rect& frame, const std::vector<RawPosition>& prev,
                                            const std::vector<RawPosition>& raw) const {
  std::vector<cv::Rect> regions;
  if (options_.roi_margin < 0) {
    regions.push_back(frame);
  } else {
    const int m = options_.roi_margin;
    for (size_t f = 0; f < raw.size(); ++f) {
      cv::Rect b = raw[f].box.empty() ? prev[f].box : prev[f].box.empty() ? raw[f].box : (raw[f].box | prev[f].box);
      if (b.empty()) continue;
      regions.push_back(cv::Rect(b.x - m, b.y - m, b.width + 2 * m, b.height + 2 * m) & frame);
    }
  }
  if (options_.method == FlowMethod::dis)
    for (cv::Rect& r : regions)
      if (!r.empty()) r = at_least(r, kMinDisSide, frame);
  std::erase_if(regions, [](const cv::Rect& r) { return r.width < 2 || r.height < 2; });
  return regions;
}

void FlowCap::reset() {
  prev_gray_.release();
  flow_.clear();
  prev_raw_.clear();
  prev_out_.clear();
  queue_bgr_.clear();
  queue_raw_.clear();
}

void FlowCap::check_frame(const cv::Mat& bgr, const std::vector<RawPosition>& raw, const cv::Size* before_size,
                          const std::vector<RawPosition>* before_raw) const {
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
  if (!before_raw) return;
  if (bgr.size() != *before_size) throw std::invalid_argument("image: size changed within an interaction");
  if (raw.size() != before_raw->size())
    throw std::invalid_argument("positions: feature count changed within an interaction");
  for (size_t f = 0; f < raw.size(); ++f)
    if (raw[f].position.size() != (*before_raw)[f].position.size())
      throw std::invalid_argument("positions: dims of feature " + std::to_string(f) + " changed within an interaction");
}

std::vector<Eigen::VectorXd> FlowCap::cap(const std::vector<FlowField>& fields, const std::vector<RawPosition>& raw) {
  std::vector<Eigen::VectorXd> out(raw.size());
  for (size_t f = 0; f < raw.size(); ++f) {
    const Eigen::VectorXd& prev = prev_out_[f];
    out[f] = raw[f].position;
    const cv::Rect box = !prev_raw_[f].box.empty() ? prev_raw_[f].box : raw[f].box;
    if (box.empty()) {
      out[f].head(2) = prev.head(2);
      continue;
    }
    const double m = max_flow_in(fields, box);
    if (m < options_.still_threshold) {
      out[f].head(2) = prev.head(2);
      continue;
    }
    Eigen::Vector2d d = raw[f].position.head(2) - prev.head(2);
    const double cap = options_.cap_factor * m;
    if (d.norm() > cap) d *= cap / d.norm();
    out[f].head(2) = prev.head(2) + d;
  }
  prev_raw_ = raw;
  prev_out_ = out;
  return out;
}

std::vector<Eigen::VectorXd> FlowCap::update(const cv::Mat& bgr, const std::vector<RawPosition>& raw,
                                             const ParallelFor& parallel) {
  // Frames pushed earlier would be drained here too and their outputs lost to the caller.
  if (!queue_bgr_.empty()) throw std::logic_error("FlowCap::update: frames are queued; drain() them first");
  push(bgr, raw);
  return drain(parallel).back();
}

void FlowCap::push(const cv::Mat& bgr, const std::vector<RawPosition>& raw) {
  // The frame before this one: the last queued, or the last drained (none after reset()).
  if (!queue_bgr_.empty()) {
    const cv::Size before = queue_bgr_.back().size();
    check_frame(bgr, raw, &before, &queue_raw_.back());
  } else if (!prev_gray_.empty()) {
    const cv::Size before = prev_gray_.size();
    check_frame(bgr, raw, &before, &prev_raw_);
  } else {
    check_frame(bgr, raw, nullptr, nullptr);
  }
  queue_bgr_.push_back(bgr);
  queue_raw_.push_back(raw);
}

std::vector<std::vector<Eigen::VectorXd>> FlowCap::drain(const ParallelFor& parallel) {
  const std::vector<cv::Mat> bgr = std::move(queue_bgr_);
  const std::vector<std::vector<RawPosition>> raw = std::move(queue_raw_);
  queue_bgr_.clear();
  queue_raw_.clear();
  const std::size_t n = bgr.size();
  std::vector<cv::Mat> gray(n);
  const auto to_gray = [&](std::size_t i) { cv::cvtColor(bgr[i], gray[i], cv::COLOR_BGR2GRAY); };
  if (n > 1) parallel(n, to_gray);
  else if (n == 1) to_gray(0);
  // The flow fields of every frame that has one before it, all regions side by side.
  std::vector<std::vector<FlowField>> fields(n);
  std::vector<std::pair<std::size_t, std::size_t>> tasks;  // (frame, region)
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 0 && prev_gray_.empty()) continue;
    const std::vector<cv::Rect> regions =
        flow_regions(cv::Rect(0, 0, gray[i].cols, gray[i].rows), i == 0 ? prev_raw_ : raw[i - 1], raw[i]);
    fields[i].resize(regions.size());
    for (std::size_t r = 0; r < regions.size(); ++r) {
      fields[i][r].where = regions[r];
      tasks.emplace_back(i, r);
    }
  }
  if (!tasks.empty()) parallel(tasks.size(), [&](std::size_t t) {
    const auto [i, r] = tasks[t];
    FlowField& field = fields[i][r];
    const cv::Mat& before = i == 0 ? prev_gray_ : gray[i - 1];
    const cv::Mat flow = dense_flow(before(field.where), gray[i](field.where), options_);
    std::vector<cv::Mat> xy;
    cv::split(flow, xy);
    cv::magnitude(xy[0], xy[1], field.magnitude);
  });
  // The cap, frame by frame.
  std::vector<std::vector<Eigen::VectorXd>> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 0 && prev_gray_.empty()) {
      prev_raw_ = raw[i];
      prev_out_.clear();
      for (const auto& r : raw[i]) prev_out_.push_back(r.position);
      out[i] = prev_out_;
    } else {
      out[i] = cap(fields[i], raw[i]);
      flow_ = std::move(fields[i]);
    }
  }
  if (n > 0) prev_gray_ = gray[n - 1];
  return out;
}

}  // namespace grounded::vision
