// Wires the head's sensors to the world (issue 5, "Sensors"): after each physics step, captures
// every frame that has fallen due on simulated time, from a SceneView built from the world's
// geoms: the ZCam (colour 640x480 + depth 320x240) at 20 fps and the two head colour cameras
// (640x480) at 15 fps; frame k of a stream is taken at the first step ending at or after k / fps.
// The microphone (44.1 kHz, 16-bit mono) is fed the world's contact events every step and
// rendered up to two steps behind the world's time (a new contact's onset may lie up to two
// steps back, and must be pushed before its samples are rendered). The renderer, the noise
// models and the synthesiser are sim/render's and sim/sound's.
//
// The rig drains World::drain_contact_events(); read them from SensorRig::drain_contact_events.
// Determinism: each sensor has its own seed derived from SensorRigConfig::seed; a frame depends
// only on the world's state, that seed and the frame index; audio only on the events and seed.
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "sim/render/cameras.h"
#include "sim/sound/microphone_synth.h"
#include "sim/world/world.h"

namespace grounded::sim {

struct SensorRigConfig {
  bool zcam = true;
  bool head_cameras = true;
  double zcam_fps = 20;
  double head_fps = 15;
  bool microphone = true;
  MicrophoneOptions microphone_options{};  // position and seed are set by the rig
  Eigen::Vector3d microphone_position{-0.06, 0.0, 0.72};  // in the head, between the cameras
  bool add_noise = true;
  std::uint64_t seed = 0;
  // Where the ZCam is mounted (world from camera, OpenCV axes); unset: on the robot's head
  // (Robot::zcam_pose). Chapter 4's platform had its own mount (graphs/protocols/ch4.yaml).
  std::optional<Eigen::Isometry3d> zcam_pose{};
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
  // Audio samples rendered since the last call; sample n of the stream is at n / 44100 s of
  // simulated time (audio_samples_rendered() - size() is the index of the first returned).
  std::vector<std::int16_t> drain_audio();
  std::int64_t audio_samples_rendered() const;
  std::vector<ContactEvent> drain_contact_events();
  // While inactive the cameras render nothing: frames that fall due are skipped (their indices
  // are used up, so frame k is still taken at k / fps when rendering resumes). A session turns
  // the cameras on only while a behaviour is recorded; rendering is most of the rig's cost.
  void set_cameras_active(bool active) { cameras_active_ = active; }
  bool cameras_active() const { return cameras_active_; }
  // Camera poses: the robot's head (the same fixed head pose when the world has no robot), or
  // the ZCam's mount when the config gives one.
  Eigen::Isometry3d zcam_pose() const;
  Eigen::Isometry3d head_camera_pose(int index) const;

 private:
  World& world_;
  SensorRigConfig config_;
  std::shared_ptr<Rasterizer> rasterizer_;  // shared by the three cameras (one set of scratch buffers)
  ZCam zcam_;
  std::vector<ColourCamera> head_;
  std::uint64_t zcam_next_ = 0, head_next_ = 0;
  bool cameras_active_ = true;
  std::vector<TimedRgbd> rgbd_;
  std::vector<TimedImage> images_;
  std::unique_ptr<MicrophoneSynth> microphone_;
  std::vector<std::int16_t> audio_;
  std::vector<ContactEvent> events_;
};

}  // namespace grounded::sim
