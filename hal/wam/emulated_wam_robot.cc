#include "hal/wam/emulated_wam_robot.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "hal/sim/sim_robot.h"
#include "sim/robot/robot.h"

namespace grounded::hal::wam {

namespace {
std::int64_t to_ns(double seconds) { return std::llround(seconds * 1e9); }

sim::World& with_robot(sim::World& world) {
  if (!world.has_robot()) throw std::invalid_argument("EmulatedWamRobot: the world was built without a robot (WorldConfig.with_robot)");
  return world;
}
}  // namespace

EmulatedWamRobot::EmulatedWamRobot(sim::World& world, EmulatedWamRobotConfig config)
    : world_(with_robot(world)),
      config_(std::move(config)),
      world_ns_at_bus_zero_(to_ns(world.time())),
      rig_(world, config_.rig),
      plant_(world) {
  proprio_ = std::make_unique<BufferedSensor<Proprioception, ProprioSample>>(config_.sample_buffer_capacity,
                                                                              1.0 / config_.wam.driver.period_s);
  if (config_.rig.zcam) rgbd_ = std::make_unique<BufferedSensor<RgbdCamera, RgbdSample>>(config_.image_buffer_capacity, config_.rig.zcam_fps);
  if (config_.rig.head_cameras)
    for (auto& c : cameras_) c = std::make_unique<BufferedSensor<Camera, ImageSample>>(config_.image_buffer_capacity, config_.rig.head_fps);
  if (config_.rig.microphone)
    microphone_ = std::make_unique<BufferedSensor<Microphone, AudioBlock>>(config_.sample_buffer_capacity,
                                                                          config_.rig.microphone_options.sample_rate_hz);
  world.robot().drain_proprioception();  // samples before the binding took over are not ours
  rig_.set_cameras_active(false);        // nothing to see during start-up; rendering is the rig's cost
  plant_.set_world_stepper([this] { step_world(); });
  if (config_.bus_monitor) bus_.set_monitor(config_.bus_monitor);
  emulator_ = std::make_unique<PuckEmulator>(bus_, plant_, config_.emulator, &plant_);
  wam_ = std::make_unique<WamRobot>(bus_, config_.wam);
  emulator_->shift_activate();
  if (!wam_->wait_for_activation(config_.activation_timeout_s))
    throw WamFault("EmulatedWamRobot: the emulated safety module did not activate within " +
                   std::to_string(config_.activation_timeout_s) + " s of Shift-Activate");
  move_proprioception();
}

EmulatedWamRobot::~EmulatedWamRobot() = default;

Camera* EmulatedWamRobot::camera(int index) {
  if (index < 0 || index > 1) throw std::invalid_argument("EmulatedWamRobot::camera: index " + std::to_string(index) + " is not 0 or 1");
  return cameras_[index].get();
}

std::int64_t EmulatedWamRobot::now_ns() const { return bus_.now_ns() + world_ns_at_bus_zero_; }
std::int64_t EmulatedWamRobot::tick_ns() const { return std::llround(config_.wam.driver.period_s * 1e9); }

void EmulatedWamRobot::advance_ns(std::int64_t ns) {
  wam_->run_for_ns(ns);
  move_proprioception();
}

// The driver's samples are stamped on WamRobot's clock (bus time - the end of its start-up).
void EmulatedWamRobot::move_proprioception() {
  const std::int64_t to_session = (wam_->driver().now_ns() - wam_->now_ns()) + world_ns_at_bus_zero_;
  for (ProprioSample& s : wam_->proprioception().drain()) {
    s.time_ns += to_session;
    proprio_->push(std::move(s));
  }
}

void EmulatedWamRobot::step_world() {
  rig_.step();
  world_.robot().drain_proprioception();  // the sim servo's samples (see the header)
  drain_rig_sensors(rig_, rgbd_.get(), cameras_, microphone_.get(),
                    static_cast<int>(config_.rig.microphone_options.sample_rate_hz));
}

}  // namespace grounded::hal::wam
