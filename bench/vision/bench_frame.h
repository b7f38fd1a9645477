// The frame the vision benchmarks run on: a table-coloured 640x480 frame with a red block, a blue
// bucket and a yellow hand, and some texture so that masks are not trivially empty rows and the
// flow has something to follow. Drawn from fixed shapes, so runs are comparable; `shift` moves
// the hand, the block and the bucket (a frame pair with the scene moved a few px for the flow).
#pragma once

#include <opencv2/imgproc.hpp>

namespace grounded::vision::bench {

// Where the shapes are in the unshifted frame (boxes; the block is the circle inside its box).
inline const cv::Rect kHandBox(300, 60, 70, 90);
inline const cv::Rect kBlockBox(316, 216, 29, 29);
inline const cv::Rect kObjectBox(260, 200, 140, 120);

inline cv::Mat frame(cv::Point shift = {0, 0}) {
  cv::Mat img(480, 640, CV_8UC3, cv::Scalar(90, 120, 150));
  for (int y = 0; y < img.rows; y += 8) cv::line(img, {0, y}, {img.cols - 1, y}, cv::Scalar(80, 110, 140));
  const cv::Rect block = kBlockBox + shift;
  cv::rectangle(img, kObjectBox + shift, cv::Scalar(200, 60, 20), cv::FILLED);  // object (blue)
  cv::circle(img, (block.tl() + block.br()) / 2, block.width / 2, cv::Scalar(20, 20, 210), cv::FILLED);  // block (red)
  cv::rectangle(img, kHandBox + shift, cv::Scalar(40, 200, 230), cv::FILLED);  // hand (yellow)
  return img;
}

}  // namespace grounded::vision::bench
