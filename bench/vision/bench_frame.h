// The frame the vision benchmarks run on: a table-coloured 640x480 frame with a red block, a blue
// bucket and a yellow hand, and some texture so that masks are not trivially empty rows and the
// flow has something to follow. Drawn from fixed shapes, so runs are comparable; `shift` moves
// the hand, the block and the bucket (a frame pair with the scene moved a few px for the flow).
#pragma once

#include <opencv2/imgproc.hpp>

namespace grounded::vision::bench {

inline cv::Mat frame(cv::Point shift = {0, 0}) {
  cv::Mat img(480, 640, CV_8UC3, cv::Scalar(90, 120, 150));
  for (int y = 0; y < img.rows; y += 8) cv::line(img, {0, y}, {img.cols - 1, y}, cv::Scalar(80, 110, 140));
  cv::rectangle(img, cv::Rect(cv::Point(260, 200) + shift, cv::Size(140, 120)), cv::Scalar(200, 60, 20), cv::FILLED);  // object (blue)
  cv::circle(img, cv::Point(330, 230) + shift, 14, cv::Scalar(20, 20, 210), cv::FILLED);                               // block (red)
  cv::rectangle(img, cv::Rect(cv::Point(300, 60) + shift, cv::Size(70, 90)), cv::Scalar(40, 200, 230), cv::FILLED);    // hand (yellow)
  return img;
}

}  // namespace grounded::vision::bench
