// Where the ZCam is mounted (Protocol::zcam, issue 7): chapter 4's outcome is the block moving
// with a container, so the camera must see a block lying on the bottom of every container the
// protocol pushes. From the robot's head (51 degrees down, 0.65 m behind the object) the near
// wall hides most of a bucket's bottom; the chapter-4 mount looks down into it. And a session
// takes its frames from the mount its protocol names. Chapter 6 keeps the head's camera (the
// thesis's) and waves the object low enough for it to look into the containers.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "hal/session/behaviour_params.h"
#include "hal/session/protocol.h"
#include "hal/session/session.h"
#include "sim/render/cameras.h"
#include "sim/render/demo_scene.h"
#include "sim/render/rasterizer.h"
#include "sim/robot/robot.h"
#include "sim/world/experimenter.h"
#include "tests/test_dir.h"

namespace grounded::hal {
namespace {

// The share of a block lying on the object's bottom that a camera sees, averaged over the
// bottom's points (a grid of 9 inside the inner wall): its pixels among the rendered body ids
// with the object in place, over its pixels with the object taken away. `raise` lifts the
// object straight up from where it stands first, as a hand holding it would.
double share_of_bottom_seen(sim::World& world, sim::Experimenter& e, const sim::ObjectSpec& object,
                            const sim::BlockSpec& block_spec, const sim::CameraModel& camera, double raise = 0) {
  sim::Rasterizer rasterizer;
  Eigen::Isometry3d object_pose = world.pose(e.object_id());
  object_pose.translation().z() += raise;
  world.set_pose(e.object_id(), object_pose);
  const double half = (block_spec.shape == sim::BlockShape::Sphere ? block_spec.size.x() : block_spec.size.z()) / 2;
  const double reach = std::min(object.bottom.x(), object.profile == sim::Profile::Round ? object.bottom.x() : object.bottom.y()) / 2 -
                       object.wall - half - 0.01;  // the block stays 1 cm clear of the wall
  double seen = 0;
  int points = 0;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j) {
      Eigen::Isometry3d block = Eigen::Isometry3d::Identity();
      block.translation() = object_pose.translation() + Eigen::Vector3d(i * reach / 1.5, j * reach / 1.5, object.base + half);
      world.set_pose(e.block_id(), block);
      const int visible = cv::countNonZero(sim::render_body_ids(rasterizer, world.scene_view(), camera) == e.block_id());
      Eigen::Isometry3d away = object_pose;
      away.translation().x() += 5;
      world.set_pose(e.object_id(), away);
      const int unoccluded = cv::countNonZero(sim::render_body_ids(rasterizer, world.scene_view(), camera) == e.block_id());
      world.set_pose(e.object_id(), object_pose);
      EXPECT_GT(unoccluded, 20) << object.name << ": the block is out of the camera's view";
      seen += unoccluded > 0 ? std::min(1.0, double(visible) / unoccluded) : 0.0;
      ++points;
    }
  object_pose.translation().z() -= raise;
  world.set_pose(e.object_id(), object_pose);
  return seen / points;
}

double share_of_bottom_seen_by_zcam(sim::World& world, sim::Experimenter& e, const sim::ObjectSpec& object,
                                    const sim::BlockSpec& block, const Eigen::Isometry3d& camera_pose) {
  return share_of_bottom_seen(world, e, object, block, sim::ZCam().depth_camera(camera_pose));
}

TEST(ZCamMount, ChapterFourSeesTheBottomOfEveryContainerItPushesAndOfTheNovelOnes) {
  const Protocol ch4 = load_shipped_protocol("ch4");
  ASSERT_TRUE(ch4.zcam.has_value()) << "graphs/protocols/ch4.yaml names the platform's ZCam mount";
  ASSERT_TRUE(load_shipped_protocol("ch4_novel").zcam.has_value()) << "the novel objects are seen by the same camera";
  EXPECT_EQ(load_shipped_protocol("ch4_novel").zcam->eye, ch4.zcam->eye);
  EXPECT_EQ(load_shipped_protocol("ch4_novel").zcam->look_at, ch4.zcam->look_at);
  const Eigen::Isometry3d mount = sim::look_at(ch4.zcam->eye, ch4.zcam->look_at);
  sim::World world(sim::WorldConfig{});
  sim::Experimenter e(world);
  const sim::BlockSpec block = sim::find_block(sim::load_shipped_blocks(), "small_block");
  double head_on_big_red_bucket = 1;
  for (const char* set : {"ch4", "ch4_novel"})
    for (const auto& o : sim::load_shipped_object_set(set)) {
      if (o.spec.pose != sim::Pose::Upright) continue;
      e.reset(o.spec, block, 1);
      const double from_mount = share_of_bottom_seen_by_zcam(world, e, o.spec, block, mount);
      EXPECT_GE(from_mount, 0.75) << set << "/" << o.spec.name;
      if (o.spec.name == "big_red_bucket") head_on_big_red_bucket = share_of_bottom_seen_by_zcam(world, e, o.spec, block, sim::Robot::zcam_pose());
    }
  EXPECT_LT(head_on_big_red_bucket, 0.3) << "the head's view into a tall bucket (why chapter 4 has its own mount)";
}

// Chapter 6 films the whole trial with the head's left camera, and its outcome is the block moving
// with the object it was dropped into while the object is waved: the camera must see into the
// containers as they are waved. The lower the object is held, the more steeply the head looks into
// it. At chapter 5's 15 cm lift a block on a bucket's bottom is 2-6 % in sight; at the 6 cm chapter
// 6's protocol waves at, 13-22 % (the flower pot's 0 % and 0-3 %: its trials' windows come from
// glimpses of the block as the pot swings).
TEST(HeadCamera, ChapterSixWavesTheContainersWhereTheHeadSeesMoreOfTheirBottoms) {
  const Protocol ch6 = load_shipped_protocol("ch6");
  const double wave_lift = behaviour_params(ch6.behaviour_params).grasp_object.lift;
  const double ch5_lift = behaviour_params(load_shipped_protocol("ch5").behaviour_params).grasp_object.lift;
  ASSERT_LT(wave_lift, ch5_lift);
  sim::CameraModel head = sim::ColourCameraOptions{}.camera;  // the rig's head cameras' intrinsics
  head.world_from_camera = sim::Robot::head_camera_pose(0);
  sim::World world(sim::WorldConfig{});
  sim::Experimenter e(world);
  const std::vector<sim::BlockSpec> blocks = sim::load_shipped_blocks();
  for (const auto& o : sim::load_shipped_object_set("ch6")) {
    if (o.spec.pose != sim::Pose::Upright) continue;
    double sum_wave = 0, sum_ch5 = 0;
    for (const std::string& name : ch6.blocks) {
      const sim::BlockSpec& block = sim::find_block(blocks, name);
      e.reset(o.spec, block, 1);
      const double at_wave = share_of_bottom_seen(world, e, o.spec, block, head, wave_lift);
      const double at_ch5 = share_of_bottom_seen(world, e, o.spec, block, head, ch5_lift);
      EXPECT_GE(at_wave, at_ch5) << o.spec.name << " with the " << name;
      if (o.spec.name.find("bucket") != std::string::npos) {
        EXPECT_GE(at_wave, 0.1) << o.spec.name << " with the " << name;
      }
      sum_wave += at_wave, sum_ch5 += at_ch5;
    }
    EXPECT_GE(sum_wave, 1.4 * sum_ch5) << o.spec.name;
  }
}

// A look at the empty table through a mount that looks at a bare patch of table from 1.57 m: the
// depth at the image centre is that distance (from the head it would be about 1 m).
TEST(ZCamMount, ASessionTakesItsFramesFromTheProtocolsMount) {
  const auto path = grounded::testing::test_dir() / "mounted.yaml";
  std::ofstream(path) << "protocol: mounted\nobjects: ch5\nselect: [red_bucket]\ntrials: 1\nlook_first: false\n"
                         "sequence: [{behaviour: look, record: [rgbd]}]\n"
                         "zcam: {eye: [1.0, 0.25, 1.5], look_at: [0.55, 0.25, 0.0]}\n";
  Session session(load_protocol(path.string()), SessionOptions{.seed = 2});
  const cv::Mat& depth = session.background().depth;
  ASSERT_FALSE(depth.empty());
  const double expected = (Eigen::Vector3d(1.0, 0.25, 1.5) - Eigen::Vector3d(0.55, 0.25, 0.0)).norm();
  const float centre = depth.at<float>(depth.rows / 2, depth.cols / 2);
  EXPECT_NEAR(centre, expected, 0.04);  // the look-at point is on the table's top (z = 0)
  RecordedInteraction look;
  ASSERT_TRUE(session.next(look));
  ASSERT_EQ(look.rgbd.size(), 1u);
  // The bucket stands at its mark (0.55, -0.10), off the image centre: the centre still sees the table.
  EXPECT_NEAR(look.rgbd[0].depth.at<float>(depth.rows / 2, depth.cols / 2), expected, 0.04);
}

// A mount built in code is not checked on load: the session refuses a degenerate one, naming the
// protocol and the field, before any binding is made.
TEST(ZCamMount, AMountBuiltInCodeThatLooksStraightDownIsRefusedNamingTheField) {
  Protocol p = load_shipped_protocol("ch4_novel");
  p.file.clear();
  p.zcam = CameraMount{Eigen::Vector3d(0.55, -0.1, 1.2), Eigen::Vector3d(0.55, -0.1, 0.0)};
  try {
    Session s(p, SessionOptions{});
    ADD_FAILURE() << "a camera looking straight down has no image up";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("protocol 'ch4_novel': zcam: look_at:"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace grounded::hal
