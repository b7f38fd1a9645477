// The simulated cameras of the robot's head (thesis chapter 3): the ZCam RGB-D camera (colour
// 640x480 + depth 320x240, ~20 fps) and the colour cameras (640x480, ~15 fps).
//
// A camera = pose + intrinsics (CameraModel) + the Rasterizer + the noise models of
// sensor_noise.h. The ZCam's depth image is registered with its colour image (the thesis reads z
// "at the corresponding [x, y] position in the depth image"): same pose, and when the colour
// size is k times the depth size (640x480 / 320x240: k = 2) depth pixel (u, v) sees exactly the
// ray of colour pixel (k u, k v) and both come from one rendering pass (depth intrinsics fx / k,
// cx / k); otherwise a second pass renders depth with the intrinsics scaled to its size.
// depth_camera() returns the depth image's pinhole model either way. Depth is metres along the
// optical axis, 0 = missing.
//
// Determinism: a frame depends only on (scene, pose, options, seed, frame_index); frames may be
// captured in any order. Give every camera its own seed. Thread-safety: a camera draws with a
// Rasterizer (scratch buffers); use one camera object per thread. Cameras used from one thread
// may share one Rasterizer (the constructors' `shared`): the frames are the same, and one set
// of scratch buffers stays in cache instead of one per camera; the shared rasteriser's
// tessellation options then apply instead of the camera options' own.
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>

#include "sim/render/rasterizer.h"
#include "sim/render/scene.h"
#include "sim/render/sensor_noise.h"

namespace grounded::sim {

struct ColourCameraOptions {
  CameraModel camera;  // 640x480, fx = fy = 525 by default; its pose is the default capture pose
  ColourNoiseOptions noise;
  bool add_noise = true;  // false: the noise-free rendering (tests, ground truth)
  std::uint64_t seed = 0;
  TessellationOptions tessellation;
};

class ColourCamera {
 public:
  explicit ColourCamera(const ColourCameraOptions& options = {}, std::shared_ptr<Rasterizer> shared = nullptr);
  // CV_8UC3 BGR image of `scene` from options.camera.world_from_camera (or the given pose).
  cv::Mat capture(const SceneView& scene, std::uint64_t frame_index);
  cv::Mat capture(const SceneView& scene, const Eigen::Isometry3d& world_from_camera, std::uint64_t frame_index);
  const ColourCameraOptions& options() const { return options_; }

 private:
  ColourCameraOptions options_;
  std::shared_ptr<Rasterizer> rasterizer_;
  ColourNoise noise_;
};

struct ZCamOptions {
  CameraModel colour;  // colour sensor: 640x480 by default; its pose is the default capture pose
  int depth_width = 320, depth_height = 240;
  ColourNoiseOptions colour_noise;
  DepthNoiseOptions depth_noise;
  bool add_noise = true;  // false: noise-free colour and depth
  std::uint64_t seed = 0;
  TessellationOptions tessellation;
};

struct RgbdFrame {
  cv::Mat colour;  // CV_8UC3 BGR, colour.width x colour.height
  cv::Mat depth;   // CV_32F metres, depth_width x depth_height, 0 = missing
};

class ZCam {
 public:
  explicit ZCam(const ZCamOptions& options = {}, std::shared_ptr<Rasterizer> shared = nullptr);
  RgbdFrame capture(const SceneView& scene, std::uint64_t frame_index);
  RgbdFrame capture(const SceneView& scene, const Eigen::Isometry3d& world_from_camera, std::uint64_t frame_index);
  // The depth sensor's pinhole model at `world_from_camera` (for back-projecting depth pixels).
  CameraModel depth_camera(const Eigen::Isometry3d& world_from_camera) const;
  const ZCamOptions& options() const { return options_; }

 private:
  int depth_stride() const;  // k when colour size = k * depth size, else 0
  ZCamOptions options_;
  std::shared_ptr<Rasterizer> rasterizer_;
  ColourNoise colour_noise_;
  DepthNoise depth_noise_;
  cv::Mat edges_;  // scratch: the depth model's edge mask
};

// The Primitive::body_id of every pixel (CV_32S, -1 = background) from a camera: ground truth
// for tests and evaluation only, never a robot sensor.
cv::Mat render_body_ids(Rasterizer& rasterizer, const SceneView& scene, const CameraModel& camera);

}  // namespace grounded::sim
