#include "sim/world/sensor_rig.h"

#include <cmath>
#include <stdexcept>

#include "sim/render/counter_rng.h"
#include "sim/robot/robot.h"

namespace grounded::sim {
namespace {

// Independent seeds for each sensor from one seed: output `stream` of a SplitMix64 generator
// started at `seed` (mix64 adds the increment once more before mixing).
std::uint64_t derive(std::uint64_t seed, std::uint64_t stream) { return mix64(seed + 0x9E3779B97F4A7C15ull * stream); }

ZCamOptions zcam_options(const SensorRigConfig& c) {
  ZCamOptions o;
  o.add_noise = c.add_noise;
  o.seed = derive(c.seed, 0);
  return o;
}

}  // namespace

SensorRig::SensorRig(World& world, SensorRigConfig config)
    : world_(world),
      config_(config),
      rasterizer_(std::make_shared<Rasterizer>()),
      zcam_(zcam_options(config), rasterizer_) {
  if (!(config_.zcam_fps > 0) || !(config_.head_fps > 0))
    throw std::invalid_argument("SensorRigConfig: zcam_fps and head_fps must be positive");
  // Frame k of a stream belongs at k / fps: a rig started mid-episode begins with the next one.
  zcam_next_ = static_cast<std::uint64_t>(std::ceil(world_.time() * config_.zcam_fps - 1e-9));
  head_next_ = static_cast<std::uint64_t>(std::ceil(world_.time() * config_.head_fps - 1e-9));
  for (int i = 0; i < 2; ++i) {
    ColourCameraOptions o;
    o.add_noise = config_.add_noise;
    o.seed = derive(config_.seed, 1 + i);
    head_.emplace_back(o, rasterizer_);
  }
  if (config_.microphone) {
    MicrophoneOptions m = config_.microphone_options;
    m.position_world = config_.microphone_position;
    m.step_s = world_.config().dt;
    m.seed = derive(config_.seed, 3);
    microphone_ = std::make_unique<MicrophoneSynth>(m);
    // Start the stream at the world's present time (silence is not rendered for the past).
    std::vector<std::int16_t> discard;
    microphone_->render_until(world_.time(), discard);
  }
}

Eigen::Isometry3d SensorRig::zcam_pose() const { return config_.zcam_pose.value_or(Robot::zcam_pose()); }

Eigen::Isometry3d SensorRig::head_camera_pose(int index) const { return Robot::head_camera_pose(index); }

void SensorRig::step() {
  world_.step();
  std::vector<ContactEvent> events = world_.drain_contact_events();
  if (microphone_) {
    microphone_->push(events);
    microphone_->render_until(world_.time() - 2 * world_.config().dt, audio_);
  }
  events_.insert(events_.end(), events.begin(), events.end());
  const double t = world_.time() + 1e-9;
  const bool zcam_due = config_.zcam && t >= static_cast<double>(zcam_next_) / config_.zcam_fps;
  const bool head_due = config_.head_cameras && t >= static_cast<double>(head_next_) / config_.head_fps;
  if (!zcam_due && !head_due) return;
  if (!cameras_active_) {
    zcam_next_ += zcam_due ? 1 : 0;
    head_next_ += head_due ? 1 : 0;
    return;
  }
  const SceneView scene = world_.scene_view();
  if (zcam_due) {
    rgbd_.push_back({world_.time(), zcam_next_, zcam_.capture(scene, zcam_pose(), zcam_next_)});
    ++zcam_next_;
  }
  if (head_due) {
    for (int i = 0; i < 2; ++i)
      images_.push_back({world_.time(), i, head_next_, head_[i].capture(scene, head_camera_pose(i), head_next_)});
    ++head_next_;
  }
}

void SensorRig::run_for(double seconds) {
  const auto n = static_cast<long long>(seconds / world_.config().dt + 0.5);
  for (long long i = 0; i < n; ++i) step();
}

std::vector<TimedRgbd> SensorRig::drain_rgbd() {
  std::vector<TimedRgbd> out;
  out.swap(rgbd_);
  return out;
}

std::vector<std::int16_t> SensorRig::drain_audio() {
  std::vector<std::int16_t> out;
  out.swap(audio_);
  return out;
}

std::int64_t SensorRig::audio_samples_rendered() const { return microphone_ ? microphone_->samples_rendered() : 0; }

std::vector<ContactEvent> SensorRig::drain_contact_events() {
  std::vector<ContactEvent> out;
  out.swap(events_);
  return out;
}

std::vector<TimedImage> SensorRig::drain_head_images() {
  std::vector<TimedImage> out;
  out.swap(images_);
  return out;
}

}  // namespace grounded::sim
