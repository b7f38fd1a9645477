// Colour segmentation and the largest blob of a mask: the measuring step of
// the colour tracker (Griffith 2011 §4.2.2: "the color images were segmented
// based on the object's color and the coordinates of the largest blobs were
// calculated").
//
// Determinism: the result does not depend on OpenCV's thread count. The
// connected-component labels of OpenCV's parallel labelling may be numbered
// differently, so the largest blob is chosen by (area, then topmost, then
// leftmost bounding box), never by label, and its centroid is an exact
// integer sum divided once. Pure functions, thread-safe.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace grounded::vision {

// An HSV box in OpenCV's 8-bit HSV (H in [0, 180), S and V in [0, 255]).
// h_min > h_max wraps around red: H >= h_min or H <= h_max.
struct HsvRange {
  int h_min = 0, h_max = 179;
  int s_min = 0, s_max = 255;
  int v_min = 0, v_max = 255;
};

// Throws std::invalid_argument naming `what` and the bound when a bound is
// outside its range or a min exceeds its max (S, V).
void check_hsv_range(const HsvRange& range, const std::string& what);

// CV_8UC1 mask (255 inside the range) of a CV_8UC3 BGR image.
cv::Mat colour_mask(const cv::Mat& bgr, const HsvRange& range);
// The same in two steps, for several ranges on one image: convert once, mask per range.
cv::Mat hsv_image(const cv::Mat& bgr);                        // CV_8UC3 OpenCV HSV
cv::Mat hsv_mask(const cv::Mat& hsv, const HsvRange& range);  // what colour_mask(bgr, range) gives

struct Blob {
  bool found = false;
  double x = 0.0, y = 0.0;  // centroid, pixels (column, row) of the pixel centres
  int area = 0;             // pixels
  cv::Rect box;             // bounding box
};

// The largest 8-connected component of `mask` with at least `min_area`
// pixels; found = false when there is none. Throws std::invalid_argument for
// a mask that is not CV_8UC1.
Blob largest_blob(const cv::Mat& mask, int min_area = 1);

// Up to 8 HSV ranges tested in one pass over an HSV image, for a tracker's features: one mask
// per range costs a pass (two for a range that wraps around red) and an image each, and the
// blob search then scans each whole mask again for its box.
struct RangeBits {
  cv::Mat bits;                // CV_8UC1: bit f set where range f holds
  std::vector<cv::Rect> boxes; // per range, the box around its pixels (empty when none)
};
// Throws std::invalid_argument for a non-CV_8UC3 image or more than 8 ranges.
RangeBits hsv_range_bits(const cv::Mat& hsv, const std::vector<HsvRange>& ranges);
// Exactly largest_blob(hsv_mask(hsv, ranges[f]), min_area), from the bits of that pass.
Blob largest_blob(const RangeBits& bits, int f, int min_area = 1);

}  // namespace grounded::vision
