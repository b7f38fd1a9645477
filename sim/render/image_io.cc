#include "sim/render/image_io.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <vector>

namespace grounded::sim {
namespace {

void write(const std::string& path, const cv::Mat& image) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, image, std::vector<int>{cv::IMWRITE_PNG_COMPRESSION, 3});
  } catch (const cv::Exception& e) {
    throw std::runtime_error("write_png: cannot write '" + path + "': " + e.what());
  }
  if (!ok) throw std::runtime_error("write_png: cannot write '" + path + "'");
}

void check_depth(const cv::Mat& depth) {
  if (depth.empty() || depth.type() != CV_32F) throw std::invalid_argument("depth image: must be a non-empty CV_32F");
}

}  // namespace

void write_png(const std::string& path, const cv::Mat& image) {
  if (image.empty()) throw std::invalid_argument("write_png: image is empty");
  if (image.type() != CV_8UC3 && image.type() != CV_8UC1)
    throw std::invalid_argument("write_png: image must be CV_8UC3 (BGR) or CV_8UC1");
  write(path, image);
}

cv::Mat depth_to_bgr(const cv::Mat& depth, double min_m, double max_m) {
  check_depth(depth);
  if (!(std::isfinite(min_m) && std::isfinite(max_m) && max_m > min_m))
    throw std::invalid_argument("depth_to_bgr: max_m must be > min_m");
  cv::Mat out(depth.size(), CV_8UC3);
  for (int r = 0; r < depth.rows; ++r) {
    const float* d = depth.ptr<float>(r);
    cv::Vec3b* o = out.ptr<cv::Vec3b>(r);
    for (int c = 0; c < depth.cols; ++c) {
      if (d[c] <= 0) {
        o[c] = cv::Vec3b(255, 0, 255);
        continue;
      }
      const double t = std::clamp((max_m - d[c]) / (max_m - min_m), 0.0, 1.0);
      const auto g = static_cast<std::uint8_t>(std::lround(40 + 215 * t));
      o[c] = cv::Vec3b(g, g, g);
    }
  }
  return out;
}

void write_depth_png_mm(const std::string& path, const cv::Mat& depth) {
  check_depth(depth);
  cv::Mat mm(depth.size(), CV_16U);
  for (int r = 0; r < depth.rows; ++r) {
    const float* d = depth.ptr<float>(r);
    auto* o = mm.ptr<std::uint16_t>(r);
    for (int c = 0; c < depth.cols; ++c)
      o[c] = std::isfinite(d[c]) ? static_cast<std::uint16_t>(std::clamp(std::lround(d[c] * 1000.0), 0L, 65535L)) : 0;
  }
  write(path, mm);
}

}  // namespace grounded::sim
