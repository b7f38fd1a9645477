// Synthetic frames for the vision tests: filled shapes of known colours on a
// grey table, drawn with OpenCV.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "nodes/vision/blob.h"

namespace grounded::vision::testing {

inline const cv::Scalar kRed(0, 0, 220);     // BGR; hue 0
inline const cv::Scalar kBlue(220, 60, 0);   // hue ~ 104
inline const cv::Scalar kGreen(0, 200, 0);   // hue 60
inline const cv::Scalar kTable(128, 128, 128);

inline HsvRange red_range() { return {170, 10, 100, 255, 80, 255}; }  // wraps around 0
inline HsvRange blue_range() { return {95, 115, 100, 255, 80, 255}; }
inline HsvRange green_range() { return {50, 70, 100, 255, 80, 255}; }

inline cv::Mat table(int w = 640, int h = 480) { return cv::Mat(h, w, CV_8UC3, kTable); }

inline void disk(cv::Mat& img, cv::Point c, int r, const cv::Scalar& colour) {
  cv::circle(img, c, r, colour, cv::FILLED, cv::LINE_8);
}

}  // namespace grounded::vision::testing
