// The tracker on frames from the software renderer (sim/render): a yellow
// block slid across the demo table is tracked against its projected true
// position (issue 6, "Done means": within a few pixels in unoccluded frames).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "nodes/vision/color_blob_tracker.h"
#include "sim/render/cameras.h"
#include "sim/render/demo_scene.h"

namespace grounded::vision {
namespace {

TEST(RenderedScene, TrackerFollowsTheProjectedBlock) {
  sim::SceneView scene = sim::demo_tabletop_scene({.wall_segments = 24, .robot = false});
  sim::Primitive* block = nullptr;
  for (auto& p : scene.primitives)
    if (p.body_id == sim::kDemoBlock) block = &p;
  ASSERT_NE(block, nullptr);
  sim::ZCamOptions zo;
  zo.seed = 7;  // with the sensor noise models on
  sim::ZCam zcam(zo);
  const Eigen::Isometry3d pose = sim::demo_head_camera_pose();
  BlobTrackerOptions o;
  // Yellow (RGB 0.9, 0.8, 0.1: OpenCV hue ~26); the wood (~14) and the orange ball (~13) fall outside.
  o.features = {{"block", {22, 32, 150, 255, 60, 255}, 0.0}};
  ColorBlobTracker tracker(o);
  double worst = 0.0;
  const Eigen::Vector3d start = block->world_from_local.translation();
  for (int t = 0; t < 8; ++t) {
    const Eigen::Vector3d centre = start + Eigen::Vector3d(-0.015 * t, 0.02 * t, 0.0);
    block->world_from_local.translation() = centre;
    const sim::RgbdFrame frame = zcam.capture(scene, pose, uint64_t(t));
    const auto& obs = tracker.update(frame.colour, frame.depth);
    const Eigen::Vector3d c = pose.inverse() * centre;  // camera frame
    const auto& cam = zo.colour;
    const double u = cam.fx * c.x() / c.z() + cam.cx, v = cam.fy * c.y() / c.z() + cam.cy;
    worst = std::max(worst, std::hypot(obs[0].x - u, obs[0].y - v));
    ASSERT_TRUE(obs[0].visible) << "frame " << t;
    EXPECT_NEAR(obs[0].x, u, 3.0) << "frame " << t;
    EXPECT_NEAR(obs[0].y, v, 3.0) << "frame " << t;
    // The visible faces are up to half the block (2.5 cm) nearer than its centre.
    EXPECT_NEAR(obs[0].z, c.z(), 0.04) << "frame " << t;
  }
  RecordProperty("worst_centroid_error_px", std::to_string(worst));
  std::printf("worst centroid error vs projected centre: %.2f px\n", worst);
}

}  // namespace
}  // namespace grounded::vision
