// The world wired to the head's cameras: frame rates on simulated time, the object and the block
// are where the ZCam sees them, and a PNG of the simulated scene for a person to look at.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "sim/render/rasterizer.h"
#include "sim/world/experimenter.h"
#include "sim/world/sensor_rig.h"

namespace grounded::sim {
namespace {

TEST(SensorRig, FramesOnSimulatedTimeShowTheObject) {
  WorldConfig c;
  World w(c);
  Experimenter e(w);
  e.reset(find_object(load_shipped_object_set("ch5"), "red_bucket").spec, find_block(load_shipped_blocks(), "small_block"), 2);
  SensorRig rig(w, SensorRigConfig{.seed = 9});
  rig.run_for(1.0);
  const auto rgbd = rig.drain_rgbd();
  const auto head = rig.drain_head_images();
  ASSERT_EQ(rgbd.size(), 21u);  // t = 0.001 (frame 0), 0.05, ..., 1.0
  EXPECT_EQ(head.size(), 2u * 16u);
  EXPECT_NEAR(rgbd[10].time_s, 0.5, 1e-9);
  EXPECT_EQ(rgbd[0].frame.colour.cols, 640);
  EXPECT_EQ(rgbd[0].frame.depth.cols, 320);
  EXPECT_EQ(head[0].image.rows, 480);
  // The bucket covers the pixel its centre projects to; depth there is the camera distance to it.
  const SceneView scene = w.scene_view();
  Rasterizer r;
  const CameraModel cam = [&] { CameraModel m; m.world_from_camera = rig.zcam_pose(); return m; }();
  const cv::Mat ids = render_body_ids(r, scene, cam);
  const Eigen::Vector3d centre = w.pose(e.object_id()) * Eigen::Vector3d(0, 0, 0.1);
  const Eigen::Vector3d pc = cam.world_from_camera.inverse() * centre;
  const int u = static_cast<int>(cam.fx * pc.x() / pc.z() + cam.cx), v = static_cast<int>(cam.fy * pc.y() / pc.z() + cam.cy);
  ASSERT_TRUE(u >= 0 && u < 640 && v >= 0 && v < 480) << u << " " << v;
  EXPECT_EQ(ids.at<int>(v, u), e.object_id());
  const float d = rgbd.back().frame.depth.at<float>(v / 2, u / 2);
  EXPECT_GT(d, 0.5f * static_cast<float>(pc.z()));
  EXPECT_LT(d, 1.2f * static_cast<float>(pc.z()));
  cv::imwrite(std::string(GROUNDED_BINARY_DIR) + "/sim_world_zcam.png", rgbd.back().frame.colour);
  cv::imwrite(std::string(GROUNDED_BINARY_DIR) + "/sim_world_head_left.png", head.back().image);
}

TEST(SensorRig, MicrophoneHearsTheBlockRattleAndLittleWhenNothingMoves) {
  WorldConfig c;
  c.with_robot = false;
  World w(c);
  const ObjectSpec can = find_object(load_shipped_object_set("ch5"), "metal_trash_can").spec;
  const int obj = w.load_object(can, Placement{0.55, -0.1, 0});
  w.step_for(0.3);
  SensorRig rig(w, SensorRigConfig{.zcam = false, .head_cameras = false, .seed = 4});
  auto rms = [](const std::vector<std::int16_t>& a) {
    double s = 0;
    for (std::int16_t x : a) s += double(x) * x;
    return std::sqrt(s / std::max<std::size_t>(1, a.size()));
  };
  rig.run_for(0.5);
  const double quiet = rms(rig.drain_audio());
  Placement p{0.55, -0.1, 0};
  p.lift = 0.35;
  w.load_block(find_block(load_shipped_blocks(), "small_block"), p);
  rig.run_for(0.3);
  rig.drain_audio();
  // Rattle: shake the can with the block inside.
  w.set_kinematic(obj, true);
  for (int k = 0; k < 500; ++k) {
    w.set_velocity(obj, Eigen::Vector3d(0.6 * std::cos(2 * M_PI * 4 * k * 1e-3), 0, 0), Eigen::Vector3d::Zero());
    rig.step();
  }
  const std::vector<std::int16_t> rattle = rig.drain_audio();
  EXPECT_NEAR(static_cast<double>(rattle.size()), 0.5 * 44100, 2);
  // Energy at least 25 times the room noise's (14 dB) when the block rattles in the can.
  EXPECT_GT(rms(rattle), 5 * quiet) << "quiet " << quiet << " rattle " << rms(rattle);
  EXPECT_FALSE(rig.drain_contact_events().empty());
}

}  // namespace
}  // namespace grounded::sim
