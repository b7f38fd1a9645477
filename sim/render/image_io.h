// Writing rendered images to PNG so a person can look at them (issue 5, "Done means").
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace grounded::sim {

// Writes a CV_8UC3 (BGR) or CV_8UC1 image as PNG. Throws std::invalid_argument for another type
// or an empty image, std::runtime_error when the file cannot be written (message names the path).
void write_png(const std::string& path, const cv::Mat& image);

// A viewable rendering of a CV_32F depth image (metres, 0 = missing): near = bright, far = dark,
// linear between min_m and max_m; missing pixels are drawn magenta so they stand out. CV_8UC3.
cv::Mat depth_to_bgr(const cv::Mat& depth_m, double min_m, double max_m);

// Writes a CV_32F depth image as a 16-bit PNG in millimetres (0 = missing), the usual RGB-D
// data-set format (lossless at 1 mm; clamped to 65.535 m).
void write_depth_png_mm(const std::string& path, const cv::Mat& depth_m);

}  // namespace grounded::sim
