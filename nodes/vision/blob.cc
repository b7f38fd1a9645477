#include "nodes/vision/blob.h"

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

Blob largest_blob(const cv::Mat& mask, int min_area) {
  if (mask.type() != CV_8UC1) throw std::invalid_argument("mask: expected CV_8UC1");
  Blob best;
  if (mask.empty()) return best;
  // Label only the box around the mask's set pixels: a tracked block covers a few hundred of a
  // frame's 307 200 pixels, and labelling the whole frame was most of a tracker's time. The
  // components inside the box are the image's components, so the result is the same.
  const cv::Rect roi = cv::boundingRect(mask);
  if (roi.empty()) return best;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask(roi), labels, stats, centroids, 8, CV_32S);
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

}  // namespace grounded::vision
