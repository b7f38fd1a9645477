// Image payload types (registered in data/image_types_node.cc). Plain data,
// no engine code.
//
// "Image": a colour frame, BGR 8-bit (CV_8UC3), as OpenCV and the simulated
// cameras (sim/render/cameras.h) produce it.
// "DepthImage": a depth frame, CV_32F metres along the optical axis, 0 = no
// reading. The ZCam's depth image is 320x240 beside a 640x480 colour image;
// consumers scale pixel coordinates between the two (see vision/).
//
// Ownership: cv::Mat shares its pixels on copy. A packet's payload is
// immutable, so a producer must not write into a Mat after emitting it (clone
// first if it keeps drawing into the same buffer); consumers only read.
#pragma once

#include <opencv2/core.hpp>

namespace grounded::data {

struct Image {
  cv::Mat bgr;  // CV_8UC3, or empty
};

struct DepthImage {
  cv::Mat metres;  // CV_32FC1, 0 = missing, or empty
};

}  // namespace grounded::data
