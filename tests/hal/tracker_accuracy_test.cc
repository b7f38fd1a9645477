// The colour-blob tracker on the simulation's own ZCam frames (issue 6): with the colours a
// session gives it (from the object-set files), the centroids it reports agree with the true
// positions projected into the camera, in unoccluded frames. Ground truth (the world's poses)
// is read here, in a test, and nowhere in the pipeline.
#include <gtest/gtest.h>

#include "hal/session/protocol.h"
#include "nodes/vision/color_blob_tracker.h"
#include "sim/world/experimenter.h"
#include "sim/world/sensor_rig.h"

namespace grounded::hal {
namespace {

Eigen::Vector2d project(const sim::CameraModel& cam, const Eigen::Isometry3d& world_from_camera, const Eigen::Vector3d& p) {
  const Eigen::Vector3d c = world_from_camera.inverse() * p;
  return {cam.fx * c.x() / c.z() + cam.cx, cam.fy * c.y() / c.z() + cam.cy};
}

vision::HsvRange range(const ColourRange& c) { return {c.h_min, c.h_max, c.s_min, c.s_max, c.v_min, c.v_max}; }

struct Error { double block_px, object_px; };

// One still frame of `object` and the small block at their marks, tracked.
Error track_still(const std::string& set, const std::string& object, std::uint64_t seed) {
  sim::World world(sim::WorldConfig{.seed = seed});
  sim::Experimenter experimenter(world);
  const sim::LabelledObject lo = sim::find_object(sim::load_shipped_object_set(set), object);
  const sim::BlockSpec block = sim::find_block(sim::load_shipped_blocks(), "small_block");
  experimenter.reset(lo.spec, block, seed);
  sim::SensorRigConfig rc;
  rc.head_cameras = false;
  rc.microphone = false;
  rc.seed = seed;
  sim::SensorRig rig(world, rc);
  rig.run_for(0.5);  // settle; frames at 20 fps
  const auto frames = rig.drain_rgbd();
  EXPECT_FALSE(frames.empty());
  const double jitter = sim::DomainRandomisation{}.colour_jitter;
  const ColourRange bc = colour_range_for(block.rgb[0], block.rgb[1], block.rgb[2], jitter);
  const ColourRange oc = colour_range_for(lo.spec.rgb[0], lo.spec.rgb[1], lo.spec.rgb[2], jitter);
  vision::BlobTrackerOptions o;
  o.features = {{"block", range(bc), 0.0}, {"object", range(oc), 0.0}};
  vision::ColorBlobTracker tracker(o);
  const auto& obs = tracker.update(frames.back().frame.colour, frames.back().frame.depth);
  EXPECT_TRUE(obs[0].visible && obs[1].visible) << object;
  const sim::CameraModel cam = sim::ZCamOptions{}.colour;
  const Eigen::Isometry3d pose = rig.zcam_pose();
  // The block: its centre. The object: the centre of its upper edge's circle, the middle of
  // what the camera sees of it (outer wall and, upright, the inside).
  const Eigen::Vector3d b = world.pose(experimenter.block_id()).translation();
  const Eigen::Vector3d c = world.pose(experimenter.object_id()).translation();
  const Eigen::Vector2d pb = project(cam, pose, b), po = project(cam, pose, c + Eigen::Vector3d(0, 0, 0.5 * lo.spec.height));
  return {(Eigen::Vector2d(obs[0].x, obs[0].y) - pb).norm(), (Eigen::Vector2d(obs[1].x, obs[1].y) - po).norm()};
}

TEST(TrackerOnSim, CentroidsAgreeWithProjectedTruePositions) {
  double worst_block = 0, worst_object = 0;
  for (const char* name : {"red_bucket", "red_bucket/flipped", "green_bucket", "purple_bucket/flipped", "flower_pot"}) {
    const Error e = track_still("ch5", name, 11);
    worst_block = std::max(worst_block, e.block_px);
    worst_object = std::max(worst_object, e.object_px);
    EXPECT_LT(e.block_px, 4.0) << name << ": block centroid " << e.block_px << " px from its projected centre";
    EXPECT_LT(e.object_px, 12.0) << name << ": object centroid " << e.object_px << " px from its projected middle";
  }
  std::cout << "worst block error " << worst_block << " px, worst object error " << worst_object << " px\n";
}

}  // namespace
}  // namespace grounded::hal
