// The `wam:emulated` binding inside a simulated world (issue 8): graph -> HAL wam -> CAN frames ->
// puck emulator -> the simulated arm. The arm, the hand and the proprioception are a WamRobot (the
// real driver, over a VirtualCanBus, to a PuckEmulator whose plant is the world's right arm,
// SimWorldPlant); the cameras and the microphone are the simulation's sensor rig
// (sim::SensorRig: ZCam, head cameras, microphone), as on the thesis robot, whose cameras and
// microphone were not on the WAM's bus.
//
// One stepping, one clock. The world is stepped only by the emulator's physics (one 1 ms world
// step at every whole ms of bus time), and each of those steps goes through the rig, so frames
// and audio are made and stamped at the step that made them. now_ns() = bus time + the world's
// time when the bus started at 0: at every whole ms the world's time equals it (between, the
// world lags by less than one step). Proprioception is the driver's, one sample per 2 ms cycle,
// stamped on that clock. The world's own 500 Hz proprioception is discarded (it is the sim
// servo's, not the WAM's).
//
// The constructor runs the driver's start-up (enumeration and puck wake-up: about 1.3 s of bus
// time, the cameras off) and presses the emulated pendant's Shift-Activate; the world advances by
// that time. Faults surface as WamFault from wait() and later commands (WamRobot). The world must
// outlive the robot; nothing else of it is shared (the caller's experimenter resets objects in
// it and may read ground truth, the HAL never does). Deterministic; not thread-safe.
#pragma once
#include <array>
#include <memory>

#include "hal/interfaces/robot.h"
#include "hal/wam/puck_emulator.h"
#include "hal/wam/sim_world_plant.h"
#include "hal/wam/virtual_can_bus.h"
#include "hal/wam/wam_robot.h"
#include "sim/world/sensor_rig.h"
#include "sim/world/world.h"

namespace grounded::hal::wam {

struct EmulatedWamRobotConfig {
  sim::SensorRigConfig rig;                     // which sensors, fps, noise, sensor seed
  std::size_t image_buffer_capacity = 200;      // frames per camera buffer
  std::size_t sample_buffer_capacity = 100000;  // proprioception samples / audio blocks
  WamRobotConfig wam;                           // driver options, base pose, grasp offset
  PuckEmulatorOptions emulator;
  // Sees every frame on the emulated bus from the first (tests assert over the host's frames).
  VirtualCanBus::Monitor bus_monitor;
  double activation_timeout_s = 0.1;            // after Shift-Activate
};

class EmulatedWamRobot : public Robot {
 public:
  // Throws std::invalid_argument if the world has no robot, WamFault if the emulated WAM does not
  // start or activate.
  explicit EmulatedWamRobot(sim::World& world, EmulatedWamRobotConfig config = {});
  ~EmulatedWamRobot() override;

  Arm& arm() override { return wam_->arm(); }
  Hand& hand() override { return wam_->hand(); }
  Proprioception& proprioception() override { return *proprio_; }
  RgbdCamera* rgbd() override { return rgbd_.get(); }
  Camera* camera(int index) override;
  Microphone* microphone() override { return microphone_.get(); }
  std::int64_t now_ns() const override;

  // Cameras render only while active (sim::SensorRig::set_cameras_active); off after start-up.
  void set_cameras_active(bool active) { rig_.set_cameras_active(active); }
  WamRobot& wam() { return *wam_; }
  WamDriver& driver() { return wam_->driver(); }
  PuckEmulator& emulator() { return *emulator_; }
  VirtualCanBus& bus() { return bus_; }

 protected:
  void advance_ns(std::int64_t ns) override;
  std::int64_t tick_ns() const override;

 private:
  void step_world();  // the plant's world stepper: one rig step, its frames into the buffers
  void move_proprioception();

  sim::World& world_;
  EmulatedWamRobotConfig config_;
  std::int64_t world_ns_at_bus_zero_ = 0;
  sim::SensorRig rig_;
  std::unique_ptr<BufferedSensor<Proprioception, ProprioSample>> proprio_;
  std::unique_ptr<BufferedSensor<RgbdCamera, RgbdSample>> rgbd_;
  std::array<std::unique_ptr<BufferedSensor<Camera, ImageSample>>, 2> cameras_;
  std::unique_ptr<BufferedSensor<Microphone, AudioBlock>> microphone_;
  VirtualCanBus bus_;
  SimWorldPlant plant_;
  std::unique_ptr<PuckEmulator> emulator_;
  std::unique_ptr<WamRobot> wam_;  // last: destroyed first, before what its bus reaches
};

}  // namespace grounded::hal::wam
