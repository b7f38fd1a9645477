// depth_edges (the vectorised edge finder of the ZCam model) against the rule written out pixel
// by pixel: a pixel is an edge when it or a 4-neighbour is missing and the other is not, or their
// depths differ by more than edge_jump_m. Random images of every width 1..13 cover the SIMD tails.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "sim/render/counter_rng.h"
#include "sim/render/sensor_noise.h"

namespace grounded::sim {
namespace {

cv::Mat reference_edges(const cv::Mat& d, float jump) {
  cv::Mat e(d.size(), CV_8U, cv::Scalar(0));
  const auto differs = [&](int r0, int c0, int r1, int c1) {
    const float a = d.at<float>(r0, c0), b = d.at<float>(r1, c1);
    return (a == 0) != (b == 0) || std::fabs(a - b) > jump;
  };
  for (int r = 0; r < d.rows; ++r)
    for (int c = 0; c < d.cols; ++c) {
      const bool edge = (c > 0 && differs(r, c, r, c - 1)) || (c + 1 < d.cols && differs(r, c, r, c + 1)) ||
                        (r > 0 && differs(r, c, r - 1, c)) || (r + 1 < d.rows && differs(r, c, r + 1, c));
      e.at<std::uint8_t>(r, c) = edge ? 255 : 0;
    }
  return e;
}

TEST(DepthEdges, MatchTheRulePixelByPixel) {
  SplitMix64 rng(17);
  DepthNoiseOptions o;
  for (int width = 1; width <= 13; ++width) {
    cv::Mat depth(7, width, CV_32F);
    for (int r = 0; r < depth.rows; ++r)
      for (int c = 0; c < width; ++c) {
        // Patches of similar depth, some jumps just above and below the threshold, some missing.
        const double u = rng.uniform_pm1();
        const float base = 1.0f + 0.02f * static_cast<float>(r / 3) + (c > width / 2 ? 0.05f : 0.f);
        depth.at<float>(r, c) = u < -0.8 ? 0.f : base + static_cast<float>(0.01 * u);
      }
    const cv::Mat got = depth_edges(depth, o), want = reference_edges(depth, static_cast<float>(o.edge_jump_m));
    EXPECT_EQ(cv::countNonZero(got != want), 0) << "width " << width;
    EXPECT_GT(cv::countNonZero(want), 0) << "width " << width;  // the images do have edges
  }
}

}  // namespace
}  // namespace grounded::sim
