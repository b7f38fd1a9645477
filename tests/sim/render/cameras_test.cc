// The ZCam and colour-camera sensor models: noise statistics, missing depth at silhouette
// edges, determinism by seed and frame, and the PNG files a person can look at.
#include "sim/render/cameras.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "sim/render/demo_scene.h"
#include "sim/render/image_io.h"

namespace grounded::sim {
namespace {

bool identical(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

SceneView box_scene() {
  // A 0.4 m box 1.5 m in front of a wall 3 m away: one depth discontinuity around the box.
  SceneView scene;
  Primitive wall;
  wall.half_extents = {3, 3, 0.05};
  wall.world_from_local.translation() = Eigen::Vector3d(0, 0, 3.05);
  wall.body_id = 0;
  Primitive box;
  box.half_extents = {0.2, 0.2, 0.2};
  box.world_from_local.translation() = Eigen::Vector3d(0, 0, 1.7);
  box.body_id = 1;
  scene.primitives = {wall, box};
  scene.lights = {{Eigen::Vector3d(0.2, 0.3, 1), 0.7f}};
  return scene;
}

ZCamOptions zcam_options(bool noise, std::uint64_t seed) {
  ZCamOptions o;
  o.add_noise = noise;
  o.seed = seed;
  return o;
}

TEST(ZCam, NoiseFreeDepthIsRegisteredAtHalfResolution) {
  ZCam cam(zcam_options(false, 0));
  const RgbdFrame f = cam.capture(box_scene(), 0);
  ASSERT_EQ(f.colour.size(), cv::Size(640, 480));
  ASSERT_EQ(f.depth.size(), cv::Size(320, 240));
  ASSERT_EQ(f.depth.type(), CV_32F);
  EXPECT_NEAR(f.depth.at<float>(120, 160), 1.5f, 1e-5f);
  EXPECT_NEAR(f.depth.at<float>(10, 10), 3.0f, 1e-5f);
  // The box's front face spans 525 * 0.4 / 1.5 = 140 colour pixels, 70 depth pixels.
  // Depth pixel (u, v) sees the ray of colour pixel (2u, 2v).
  const CameraModel d = cam.depth_camera(Eigen::Isometry3d::Identity());
  EXPECT_DOUBLE_EQ(d.fx, 262.5);
  EXPECT_DOUBLE_EQ(d.cx, 159.75);
  EXPECT_DOUBLE_EQ(d.cy, 119.75);
  const int near_px = cv::countNonZero(f.depth < 2.0f);
  EXPECT_NEAR(near_px, 70 * 70, 2 * 70 + 1);
}

TEST(ZCam, OtherDepthSizesUseASecondPassWithScaledIntrinsics) {
  ZCamOptions o = zcam_options(false, 0);
  o.depth_width = 200;
  o.depth_height = 150;
  ZCam cam(o);
  const CameraModel d = cam.depth_camera(Eigen::Isometry3d::Identity());
  EXPECT_DOUBLE_EQ(d.fx, 525 * 200 / 640.0);
  EXPECT_DOUBLE_EQ(d.cx, 99.5);  // the image centre stays the centre
  const RgbdFrame f = cam.capture(box_scene(), 0);
  ASSERT_EQ(f.depth.size(), cv::Size(200, 150));
  EXPECT_NEAR(f.depth.at<float>(75, 100), 1.5f, 1e-5f);
  EXPECT_NEAR(f.depth.at<float>(3, 3), 3.0f, 1e-5f);
}

TEST(ZCam, DepthNoiseIsWithinTwoCentimetresAndZeroMean) {
  const SceneView scene = box_scene();
  const RgbdFrame clean = ZCam(zcam_options(false, 0)).capture(scene, 0);
  const RgbdFrame noisy = ZCam(zcam_options(true, 42)).capture(scene, 0);
  const cv::Mat edges = depth_edges(clean.depth, DepthNoiseOptions{});
  double sum = 0, sum2 = 0, max_abs = 0;
  int n = 0;
  for (int r = 0; r < 240; ++r)
    for (int c = 0; c < 320; ++c) {
      const float d = noisy.depth.at<float>(r, c);
      if (edges.at<std::uint8_t>(r, c)) continue;
      ASSERT_GT(d, 0) << "interior pixel missing at " << r << "," << c;
      const double e = d - clean.depth.at<float>(r, c);
      sum += e, sum2 += e * e, max_abs = std::max(max_abs, std::fabs(e));
      ++n;
    }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_LT(std::fabs(mean), 0.0005);
  EXPECT_NEAR(sd, 0.006, 0.0006);
  EXPECT_LE(max_abs, 0.02 + 1e-6);
  EXPECT_GT(max_abs, 0.015);  // the noise really reaches the +-1-2 cm of the ZCam
}

TEST(ZCam, DepthIsMissingAtSilhouetteEdgesOnlyWithNoise) {
  const SceneView scene = box_scene();
  const RgbdFrame clean = ZCam(zcam_options(false, 0)).capture(scene, 0);
  const RgbdFrame noisy = ZCam(zcam_options(true, 7)).capture(scene, 0);
  EXPECT_EQ(cv::countNonZero(clean.depth == 0), 0);  // wall everywhere behind: nothing missing
  const cv::Mat missing = noisy.depth == 0;
  const cv::Mat edges = depth_edges(clean.depth, DepthNoiseOptions{});
  // Edge band: both sides of the box outline, one pixel each: about 2 * 4 * 70 pixels.
  const int n_edges = cv::countNonZero(edges);
  EXPECT_NEAR(n_edges, 8 * 70, 16);
  const int n_missing = cv::countNonZero(missing);
  EXPECT_NEAR(n_missing, 0.9 * n_edges, 0.06 * n_edges);  // edge_dropout = 0.9
  cv::Mat outside_edges;
  cv::bitwise_and(missing, ~edges, outside_edges);
  EXPECT_EQ(cv::countNonZero(outside_edges), 0);
  // The outline of the box: depth row 120 crosses it at columns 125 and 194 (70 px wide face).
  EXPECT_EQ(missing.at<std::uint8_t>(120, 60), 0);
}

TEST(ZCam, DeterministicBySeedAndFrame) {
  const SceneView scene = demo_tabletop_scene();
  ZCamOptions o = zcam_options(true, 1234);
  o.colour.world_from_camera = demo_head_camera_pose();
  ZCam a(o), b(o);
  const RgbdFrame a5 = a.capture(scene, 5);
  a.capture(scene, 6);
  const RgbdFrame a5_again = a.capture(scene, 5);
  const RgbdFrame b5 = b.capture(scene, 5);
  EXPECT_TRUE(identical(a5.colour, b5.colour));
  EXPECT_TRUE(identical(a5.depth, b5.depth));
  EXPECT_TRUE(identical(a5.colour, a5_again.colour));
  EXPECT_TRUE(identical(a5.depth, a5_again.depth));
  const RgbdFrame a6 = a.capture(scene, 6);
  EXPECT_FALSE(identical(a5.colour, a6.colour));
  EXPECT_FALSE(identical(a5.depth, a6.depth));
  o.seed = 1235;
  const RgbdFrame c5 = ZCam(o).capture(scene, 5);
  EXPECT_FALSE(identical(a5.colour, c5.colour));
  EXPECT_FALSE(identical(a5.depth, c5.depth));
}

TEST(ColourCamera, PixelNoiseAndLightingJitterAreSmallAndSeeded) {
  const SceneView scene = box_scene();
  ColourCameraOptions o;
  o.add_noise = false;
  const cv::Mat clean = ColourCamera(o).capture(scene, 0);
  o.add_noise = true;
  o.noise.light_jitter = 0;  // pixel noise alone first
  o.seed = 9;
  const cv::Mat noisy = ColourCamera(o).capture(scene, 0);
  cv::Mat diff;
  cv::subtract(noisy, clean, diff, cv::noArray(), CV_32FC3);
  cv::Scalar mean, sd;
  cv::meanStdDev(diff.reshape(1), mean, sd);
  EXPECT_LT(std::fabs(mean[0]), 0.1);
  EXPECT_NEAR(sd[0], 2.0, 0.2);  // pixel_sigma = 2 levels
  // Lighting jitter: a frame's lit faces get brighter or darker as a whole.
  o.noise.pixel_sigma = 0;
  o.noise.light_jitter = 0.05;
  ColourCamera jittered(o);
  int changed = 0;
  for (std::uint64_t frame = 0; frame < 4; ++frame) {
    const LightingGains g = lighting_jitter(o.noise, o.seed ^ 0x636f6c6f7572ULL, frame);
    EXPECT_GT(g.light, 0.8f);
    EXPECT_LT(g.light, 1.2f);
    changed += !identical(jittered.capture(scene, frame), clean);
  }
  EXPECT_EQ(changed, 4);
}

TEST(Cameras, WriteDemoScenePngsForAPersonToLookAt) {
  const std::filesystem::path dir = std::filesystem::path(GROUNDED_BINARY_DIR) / "sim_sensors";
  std::filesystem::create_directories(dir);
  ZCamOptions o = zcam_options(true, 3);
  o.colour.world_from_camera = demo_head_camera_pose();
  ZCam zcam(o);
  const SceneView scene = demo_tabletop_scene();
  const RgbdFrame f = zcam.capture(scene, 0);
  const std::string colour = (dir / "zcam_colour.png").string(), depth = (dir / "zcam_depth.png").string();
  write_png(colour, f.colour);
  write_png(depth, depth_to_bgr(f.depth, 0.5, 1.6));
  write_depth_png_mm((dir / "zcam_depth_mm.png").string(), f.depth);
  const cv::Mat back = cv::imread(colour, cv::IMREAD_COLOR);
  ASSERT_FALSE(back.empty());
  EXPECT_TRUE(identical(back, f.colour));  // PNG is lossless
  const cv::Mat mm = cv::imread((dir / "zcam_depth_mm.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(mm.type(), CV_16U);
  EXPECT_NEAR(mm.at<std::uint16_t>(120, 160), std::lround(f.depth.at<float>(120, 160) * 1000), 1);
  EXPECT_THROW(write_png((dir / "no_such_dir" / "x.png").string(), f.colour), std::runtime_error);
  EXPECT_THROW(write_png(colour, f.depth), std::invalid_argument);
}

}  // namespace
}  // namespace grounded::sim
