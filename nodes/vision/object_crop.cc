#include "nodes/vision/object_crop.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "nodes/vision/blob.h"

namespace grounded::vision {

std::optional<ObjectCrop> crop_object(const cv::Mat& bgr, const cv::Mat& background, const cv::Mat& depth,
                                      const ObjectCropOptions& o) {
  if (bgr.empty() || bgr.type() != CV_8UC3) throw std::invalid_argument("image: expected a non-empty CV_8UC3 BGR image");
  if (background.type() != CV_8UC3 || background.size() != bgr.size())
    throw std::invalid_argument("background: expected a CV_8UC3 image of the frame's size");
  if (depth.empty() || depth.type() != CV_32FC1) throw std::invalid_argument("depth: expected a non-empty CV_32FC1 image");
  if (o.threshold < 0 || o.threshold > 255) throw std::invalid_argument("threshold: must be in [0, 255]");
  if (o.min_area < 1) throw std::invalid_argument("min_area: must be >= 1");
  if (o.size < 1) throw std::invalid_argument("size: must be >= 1");
  cv::Mat diff;
  cv::absdiff(bgr, background, diff);
  std::vector<cv::Mat> ch;
  cv::split(diff, ch);
  const cv::Mat mask = (ch[0] > o.threshold) | (ch[1] > o.threshold) | (ch[2] > o.threshold);
  const Blob blob = largest_blob(mask, o.min_area);
  if (!blob.found) return std::nullopt;
  ObjectCrop out;
  out.box = blob.box;
  const double sx = double(depth.cols) / bgr.cols, sy = double(depth.rows) / bgr.rows;
  const int u0 = std::clamp(int(std::floor(blob.box.x * sx)), 0, depth.cols - 1);
  const int v0 = std::clamp(int(std::floor(blob.box.y * sy)), 0, depth.rows - 1);
  const int u1 = std::clamp(int(std::ceil((blob.box.x + blob.box.width) * sx)), u0 + 1, depth.cols);
  const int v1 = std::clamp(int(std::ceil((blob.box.y + blob.box.height) * sy)), v0 + 1, depth.rows);
  out.depth_box = cv::Rect(u0, v0, u1 - u0, v1 - v0);
  cv::Mat region = depth(out.depth_box).clone();
  if (o.fill_missing) fill_missing_depth(region);
  if (region.size() == cv::Size(o.size, o.size)) {
    out.depth = region;
  } else {
    cv::resize(region, out.depth, cv::Size(o.size, o.size), 0, 0, cv::INTER_AREA);
  }
  return out;
}

void fill_missing_depth(cv::Mat& depth) {
  if (depth.type() != CV_32FC1) throw std::invalid_argument("depth: expected CV_32FC1");
  cv::Mat known = depth > 0.0f;  // 255 where a pixel holds a reading
  std::vector<cv::Point> missing;
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u)
      if (!known.at<uchar>(v, u)) missing.emplace_back(u, v);
  if (missing.size() == depth.total()) return;  // nothing to fill from
  std::vector<std::pair<cv::Point, float>> filled;
  while (!missing.empty()) {
    filled.clear();
    std::vector<cv::Point> still;
    for (const cv::Point& p : missing) {
      double sum = 0.0;
      int n = 0;
      for (int v = std::max(p.y - 1, 0); v <= std::min(p.y + 1, depth.rows - 1); ++v)
        for (int u = std::max(p.x - 1, 0); u <= std::min(p.x + 1, depth.cols - 1); ++u)
          if (known.at<uchar>(v, u)) sum += depth.at<float>(v, u), ++n;
      if (n > 0) filled.emplace_back(p, float(sum / n));
      else still.push_back(p);
    }
    // written after the pass: a pixel filled in this pass does not feed its neighbours until the next
    for (const auto& [p, value] : filled) {
      depth.at<float>(p) = value;
      known.at<uchar>(p) = 255;
    }
    missing.swap(still);
  }
}

Eigen::RowVectorXd flatten_crop(const cv::Mat& crop) {
  if (crop.type() != CV_32FC1) throw std::invalid_argument("crop: expected CV_32FC1");
  Eigen::RowVectorXd row(crop.rows * crop.cols);
  for (int r = 0; r < crop.rows; ++r)
    for (int c = 0; c < crop.cols; ++c) row(r * crop.cols + c) = crop.at<float>(r, c);
  return row;
}

}  // namespace grounded::vision
