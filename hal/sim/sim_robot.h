// The `sim` binding of the HAL (issue 6): hal::Robot over an in-process sim::World, its right arm
// (index 0) and BarrettHand, and a sim::SensorRig (ZCam RGB-D 20 fps, two head cameras 15 fps,
// 44.1 kHz microphone). wait() steps the world (1 ms steps) through the rig; after every step the
// rig's frames and audio and the robot's 500 Hz proprioception are drained into the HAL's
// timestamped buffers (time_ns = the sample's simulated time, rounded to ns).
//
// The World (and the sim::Experimenter that sets trials up in it) belong to the caller and must
// outlive the SimRobot; the caller may read ground truth from the World for evaluation, the HAL
// never does. Sensors switched off in SimRobotConfig::rig are nullptr. Deterministic: same World
// seed, rig seed and call sequence give the same samples. Not thread-safe.
//
// Departures: the sim's fingers close with a fixed torque (1 N*m inner), so Hand::grasp checks the
// force limit but cannot lower the grip; the sim has no torque mode (command_torques throws
// std::logic_error after the HAL's check); IK is hal::kinematics (Orocos KDL) within the HAL's
// joint limits, seeded by the arm's joint targets; a target is unreachable when no in-limit
// solution gets within 5 mm and 0.05 rad. Straight-line moves follow the sim's own path (its
// damped least squares each control tick, sim::Arm::move_grasp_linear); their end is checked by
// the HAL's IK first.
#pragma once
#include <array>
#include <cstddef>
#include <memory>

#include "hal/interfaces/robot.h"
#include "sim/world/sensor_rig.h"
#include "sim/world/world.h"

namespace grounded::hal {

struct SimRobotConfig {
  sim::SensorRigConfig rig;            // which sensors, fps, noise, sensor seed
  std::size_t image_buffer_capacity = 200;    // frames per camera buffer (10 s of ZCam)
  std::size_t sample_buffer_capacity = 100000;  // proprioception samples / audio blocks
  double hand_max_force_n = 20.0;      // about the sim's fixed 1 N*m finger torque at the fingertip
};

// Moves what the rig has rendered since the last call into the HAL's buffers (time_ns = the
// sample's simulated time; audio blocks stamped with their first sample's exact integer time) and
// drops the rig's contact events. Shared by every binding that sees through the sim's sensors.
// nullptr buffers: that sensor is off.
void drain_rig_sensors(sim::SensorRig& rig, BufferedSensor<RgbdCamera, RgbdSample>* rgbd,
                       const std::array<std::unique_ptr<BufferedSensor<Camera, ImageSample>>, 2>& cameras,
                       BufferedSensor<Microphone, AudioBlock>* microphone, int sample_rate_hz);

class SimRobot : public Robot {
 public:
  // Throws std::invalid_argument if the world has no robot.
  explicit SimRobot(sim::World& world, SimRobotConfig config = {});
  ~SimRobot() override;

  Arm& arm() override;
  Hand& hand() override;
  Proprioception& proprioception() override;
  RgbdCamera* rgbd() override;
  Camera* camera(int index) override;
  Microphone* microphone() override;
  std::int64_t now_ns() const override;

  sim::World& world() { return world_; }
  // Cameras render only while active (sim::SensorRig::set_cameras_active); the microphone and
  // proprioception always run.
  void set_cameras_active(bool active) { rig_.set_cameras_active(active); }

 protected:
  void advance_ns(std::int64_t ns) override;
  std::int64_t tick_ns() const override;

 private:
  class SimArm;
  class SimHand;
  void drain_sensors();

  sim::World& world_;
  SimRobotConfig config_;
  sim::SensorRig rig_;
  std::unique_ptr<SimArm> arm_;
  std::unique_ptr<SimHand> hand_;
  std::unique_ptr<BufferedSensor<Proprioception, ProprioSample>> proprio_;
  std::unique_ptr<BufferedSensor<RgbdCamera, RgbdSample>> rgbd_;
  std::array<std::unique_ptr<BufferedSensor<Camera, ImageSample>>, 2> cameras_;
  std::unique_ptr<BufferedSensor<Microphone, AudioBlock>> microphone_;
};

}  // namespace grounded::hal
