#include "nodes/vision/blob.h"

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

namespace grounded::vision {

void check_hsv_range(const HsvRange& r, const std::string& what) {
  auto in = [&](int v, int hi, const char* name) {
    if (v < 0 || v > hi)
      throw std::invalid_argument(what + ": " + name + " = " + std::to_string(v) + " outside [0, " +
                                  std::to_string(hi) + "]");
  };
  in(r.h_min, 179, "h_min");
  in(r.h_max, 179, "h_max");
  in(r.s_min, 255, "s_min");
  in(r.s_max, 255, "s_max");
  in(r.v_min, 255, "v_min");
  in(r.v_max, 255, "v_max");
  if (r.s_min > r.s_max) throw std::invalid_argument(what + ": s_min > s_max");
  if (r.v_min > r.v_max) throw std::invalid_argument(what + ": v_min > v_max");
}

cv::Mat hsv_image(const cv::Mat& bgr) {
  if (bgr.empty() || bgr.type() != CV_8UC3) throw std::invalid_argument("colour image: expected a non-empty CV_8UC3 BGR image");
  cv::Mat hsv;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  return hsv;
}

cv::Mat hsv_mask(const cv::Mat& hsv, const HsvRange& r) {
  if (hsv.empty() || hsv.type() != CV_8UC3) throw std::invalid_argument("HSV image: expected a non-empty CV_8UC3 image");
  cv::Mat mask;
  if (r.h_min <= r.h_max) {
    cv::inRange(hsv, cv::Scalar(r.h_min, r.s_min, r.v_min), cv::Scalar(r.h_max, r.s_max, r.v_max), mask);
  } else {  // wraps around H = 0 (reds)
    cv::Mat a, b;
    cv::inRange(hsv, cv::Scalar(r.h_min, r.s_min, r.v_min), cv::Scalar(179, r.s_max, r.v_max), a);
    cv::inRange(hsv, cv::Scalar(0, r.s_min, r.v_min), cv::Scalar(r.h_max, r.s_max, r.v_max), b);
    mask = a | b;
  }
  return mask;
}

cv::Mat colour_mask(const cv::Mat& bgr, const HsvRange& r) { return hsv_mask(hsv_image(bgr), r); }

namespace {

// The largest blob among the components of `mask_in_roi`, a view of a mask whose every set
// pixel lies in `roi` (so its components are the whole mask's).
Blob largest_blob_in(const cv::Mat& mask_in_roi, const cv::Rect& roi, int min_area) {
  Blob best;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask_in_roi, labels, stats, centroids, 8, CV_32S);
  int best_label = -1;
  for (int l = 1; l < n; ++l) {
    const int area = stats.at<int>(l, cv::CC_STAT_AREA);
    if (area < min_area) continue;
    const int top = stats.at<int>(l, cv::CC_STAT_TOP), left = stats.at<int>(l, cv::CC_STAT_LEFT);
    if (best_label >= 0) {
      const int btop = stats.at<int>(best_label, cv::CC_STAT_TOP);
      const int bleft = stats.at<int>(best_label, cv::CC_STAT_LEFT);
      const int barea = stats.at<int>(best_label, cv::CC_STAT_AREA);
      if (area < barea || (area == barea && (top > btop || (top == btop && left >= bleft)))) continue;
    }
    best_label = l;
  }
  if (best_label < 0) return best;
  best.found = true;
  best.area = stats.at<int>(best_label, cv::CC_STAT_AREA);
  const cv::Rect local(stats.at<int>(best_label, cv::CC_STAT_LEFT), stats.at<int>(best_label, cv::CC_STAT_TOP),
                       stats.at<int>(best_label, cv::CC_STAT_WIDTH), stats.at<int>(best_label, cv::CC_STAT_HEIGHT));
  best.box = local + roi.tl();
  // Exact integer sums (not OpenCV's centroids, whose summation order may vary), over the
  // blob's own pixels inside its box.
  int64_t sx = 0, sy = 0;
  for (int y = local.y; y < local.y + local.height; ++y) {
    const int* row = labels.ptr<int>(y);
    for (int x = local.x; x < local.x + local.width; ++x)
      if (row[x] == best_label) sx += x + roi.x, sy += y + roi.y;
  }
  best.x = double(sx) / best.area;
  best.y = double(sy) / best.area;
  return best;
}

}  // namespace

Blob largest_blob(const cv::Mat& mask, int min_area) {
  if (mask.type() != CV_8UC1) throw std::invalid_argument("mask: expected CV_8UC1");
  if (mask.empty()) return {};
  // Label only the box around the mask's set pixels: a tracked block covers a few hundred of a
  // frame's 307 200 pixels, and labelling the whole frame was most of a tracker's time. The
  // components inside the box are the image's components, so the result is the same.
  const cv::Rect roi = cv::boundingRect(mask);
  if (roi.empty()) return {};
  return largest_blob_in(mask(roi), roi, min_area);
}

RangeBits hsv_range_bits(const cv::Mat& hsv, const std::vector<HsvRange>& ranges) {
  if (hsv.empty() || hsv.type() != CV_8UC3) throw std::invalid_argument("HSV image: expected a non-empty CV_8UC3 image");
  if (ranges.size() > 8) throw std::invalid_argument("hsv_range_bits: at most 8 ranges, got " + std::to_string(ranges.size()));
  // A pixel is in range f when its H, S and V each are (inRange's test, hue wrapping as
  // hsv_mask's): one table per channel, bit f of an entry saying whether that value passes.
  std::array<uint8_t, 256> by_h{}, by_s{}, by_v{};
  for (size_t f = 0; f < ranges.size(); ++f) {
    const HsvRange& r = ranges[f];
    const auto bit = uint8_t(1u << f);
    for (int v = 0; v < 256; ++v) {
      const bool h_in = r.h_min <= r.h_max ? (v >= r.h_min && v <= r.h_max) : (v >= r.h_min || v <= r.h_max);
      if (h_in && v <= 179) by_h[size_t(v)] |= bit;  // H > 179 never occurs; inRange's wrap stops at 179
      if (v >= r.s_min && v <= r.s_max) by_s[size_t(v)] |= bit;
      if (v >= r.v_min && v <= r.v_max) by_v[size_t(v)] |= bit;
    }
  }
  RangeBits out;
  out.bits.create(hsv.size(), CV_8UC1);
  // Which ranges occur in each row and each column: their boxes, without another pass.
  std::vector<uint8_t> in_row(size_t(hsv.rows), 0), in_col(size_t(hsv.cols), 0);
  for (int y = 0; y < hsv.rows; ++y) {
    const uint8_t* p = hsv.ptr<uint8_t>(y);
    uint8_t* b = out.bits.ptr<uint8_t>(y);
    uint8_t row_any = 0;
    for (int x = 0; x < hsv.cols; ++x, p += 3) {
      const uint8_t m = by_h[p[0]] & by_s[p[1]] & by_v[p[2]];
      b[x] = m;
      if (m) {  // most pixels are in no range (table, background)
        row_any |= m;
        in_col[size_t(x)] |= m;
      }
    }
    in_row[size_t(y)] = row_any;
  }
  out.boxes.resize(ranges.size());
  for (size_t f = 0; f < ranges.size(); ++f) {
    const auto bit = uint8_t(1u << f);
    int y0 = -1, y1 = -1, x0 = -1, x1 = -1;
    for (int y = 0; y < hsv.rows; ++y)
      if (in_row[size_t(y)] & bit) {
        if (y0 < 0) y0 = y;
        y1 = y;
      }
    for (int x = 0; x < hsv.cols; ++x)
      if (in_col[size_t(x)] & bit) {
        if (x0 < 0) x0 = x;
        x1 = x;
      }
    if (y0 >= 0) out.boxes[f] = cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
  }
  return out;
}

Blob largest_blob(const RangeBits& bits, int f, int min_area) {
  if (f < 0 || size_t(f) >= bits.boxes.size())
    throw std::invalid_argument("largest_blob: range " + std::to_string(f) + " of " + std::to_string(bits.boxes.size()));
  const cv::Rect roi = bits.boxes[size_t(f)];
  if (roi.empty()) return {};
  cv::Mat mask;
  cv::bitwise_and(bits.bits(roi), cv::Scalar(double(1u << f)), mask);  // set (non-zero) where range f holds
  return largest_blob_in(mask, roi, min_area);
}

}  // namespace grounded::vision
