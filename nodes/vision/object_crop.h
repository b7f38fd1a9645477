// The visual model's input (Griffith 2011 §5.2.4, Fig. 5.13; §4.2.4, Fig.
// 4.4): "The objects were located using background subtraction and a
// boundary box was placed around them. The corresponding locations in the
// depth image were cropped and scaled to 30x30 pixels."
//
// Fixed here (the thesis gives no details):
//  * foreground = pixels whose colour differs from the background frame by
//    more than `threshold` in any of B, G, R (0..255);
//  * the object = the largest 8-connected foreground component with at least
//    `min_area` pixels (specks of sensor noise do not stretch the box);
//  * the box is mapped to the depth image by the size ratio (a 640x480
//    colour box [x0, x1) maps to [x0 * dw / cw, x1 * dw / cw), floor/ceil),
//    cropped, and resized to size x size with cv::INTER_AREA (pixel-area
//    averaging; a crop already size x size is copied exactly);
//  * missing depth (0: the ZCam's silhouette edges, as sim/render/sensor_noise.h
//    models them) is filled before the scaling (fill_missing), each missing
//    pixel taking the mean of its 8-neighbours that have a reading, pass by
//    pass outward from the readings. A missing reading is not a surface at
//    0 m: left in, the outlines are the largest values of every crop (1 m
//    against the 0.1-0.3 m that separate an open top from a closed one) and
//    the principal components follow the outlines; filled, the first
//    component holds about half of the variance and 5-6 hold 90%, as the
//    thesis's did (43%, 5). Off, a 0 is averaged in as a plain resize would.
// Output values are metres, row-major (row 0 first) when flattened.
//
// Determinism: per-pixel operations and a label-order-independent choice of
// component (blob.h): identical on any OpenCV thread count. Pure, thread-safe.
#pragma once

#include <optional>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace grounded::vision {

struct ObjectCropOptions {
  int threshold = 30;  // per-channel colour difference counted as foreground
  int min_area = 50;   // px
  int size = 30;       // output side (the thesis: 30 x 30)
  bool fill_missing = true;  // fill missing depth (0) from the neighbouring readings before scaling
};

struct ObjectCrop {
  cv::Rect box;        // foreground box in the colour image
  cv::Rect depth_box;  // the same in the depth image
  cv::Mat depth;       // CV_32FC1 size x size, metres
};

// Throws std::invalid_argument naming the offending argument: images of the
// wrong type, background and frame of different sizes, an empty depth image,
// threshold outside [0, 255], min_area < 1, size < 1. Returns nullopt when no
// foreground component is large enough.
std::optional<ObjectCrop> crop_object(const cv::Mat& bgr, const cv::Mat& background_bgr, const cv::Mat& depth,
                                      const ObjectCropOptions& options = {});

// Fills the missing readings (0) of a CV_32FC1 depth image in place: each
// pass gives every missing pixel with at least one 8-neighbour holding a
// reading (one that had it before the pass) the mean of those neighbours,
// until none is missing. An image with no reading at all stays 0. The order
// of the sum is fixed: bit-identical on every machine and thread count.
void fill_missing_depth(cv::Mat& depth);

// The crop's values as one row (1 x size^2, row-major).
Eigen::RowVectorXd flatten_crop(const cv::Mat& crop);

}  // namespace grounded::vision
