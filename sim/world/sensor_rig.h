// Wires the head's cameras to the world (issue 5, "Sensors"): after each physics step, captures
// every frame that has fallen due on simulated time, from a SceneView built from the world's
// geoms: the ZCam (colour 640x480 + depth 320x240) at 20 fps and the two head colour cameras
// (640x480) at 15 fps. Frame k of a stream is taken at the first step ending at or after k / fps.
// The renderer and its noise models are sim/render's (ColourCamera, ZCam).
//
// Determinism: each camera has its own seed derived from SensorRigConfig::seed; a frame depends
// only on the world's state, that seed and the frame index. The microphone is driven from
// World::drain_contact_events (see sim/README.md); it is not part of this rig yet.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "sim/render/cameras.h"
#include "sim/world/world.h"

namespace grounded::sim {

struct SensorRigConfig {
  bool zcam = true;
  bool head_cameras = true;
  double zcam_fps = 20;
  double head_fps = 15;
  bool add_noise = true;
  std::uint64_t seed = 0;
};

struct TimedRgbd {
  double time_s = 0;
  std::uint64_t index = 0;
  RgbdFrame frame;
};

struct TimedImage {
  double time_s = 0;
  int camera = 0;  // 0 = left, 1 = right head camera
  std::uint64_t index = 0;
  cv::Mat image;   // CV_8UC3 BGR
};

class SensorRig {
 public:
  SensorRig(World& world, SensorRigConfig config = {});
  // world.step(), then the frames due at the new time.
  void step();
  void run_for(double seconds);
  std::vector<TimedRgbd> drain_rgbd();
  std::vector<TimedImage> drain_head_images();
  // Camera poses (the robot's head; the same fixed head pose when the world has no robot).
  Eigen::Isometry3d zcam_pose() const;
  Eigen::Isometry3d head_camera_pose(int index) const;

 private:
  World& world_;
  SensorRigConfig config_;
  ZCam zcam_;
  std::vector<ColourCamera> head_;
  std::uint64_t zcam_next_ = 0, head_next_ = 0;
  std::vector<TimedRgbd> rgbd_;
  std::vector<TimedImage> images_;
};

}  // namespace grounded::sim
