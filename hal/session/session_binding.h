// What a hal::Session runs on (issues 6 and 8): the robot of one HAL binding and, where the
// binding has one, the simulated world with its experimenter.
//
//   "sim"           sim::World + sim::Experimenter + SimRobot (the simulation in-process).
//   "wam:emulated"  sim::World + sim::Experimenter + wam::EmulatedWamRobot: the WAM driver over
//                   the virtual CAN bus to the puck emulator, whose joints are the world's arm;
//                   cameras and microphone from the simulation's sensor rig.
//   "wam:IF"        a real WAM + BarrettHand on SocketCAN interface IF (e.g. wam:can0): no world,
//                   no experimenter, no cameras and no microphone (they are not on the WAM's
//                   bus), no ground truth. Setting a trial up is the operator's job: the binding
//                   asks through an OperatorPrompt (place the object and the block at their
//                   marks, then confirm); without one it refuses with a "not supported yet" error.
//   "wam:udp:127.0.0.1:PORT"  the same over CAN-over-UDP to a grounded-wam-emulator process (the
//                   emulated WAM in a second process, wall clock): a robot without a world, as wam:IF.
//
// Before the experimenter sets a trial up on a wam binding, the arm goes to its ready pose
// through the driver and the hand opens (a WAM cannot be put back by hand as the sim's
// experimenter puts back its arm); the sim binding keeps the experimenter's reset of its arm.
// Not thread-safe.
#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "hal/interfaces/robot.h"
#include "sim/objects/object_spec.h"
#include "sim/world/experimenter.h"
#include "sim/world/sensor_rig.h"
#include "sim/world/world.h"
#include "hal/wam/virtual_can_bus.h"

namespace grounded::hal {

// Ground truth at the end of a behaviour (evaluation only; nullopt where the binding has none).
struct BindingTruth {
  bool block_inside = false;
  bool block_off_table = false;
  Eigen::Isometry3d object_pose = Eigen::Isometry3d::Identity();  // world frame
  Eigen::Vector3d block_position = Eigen::Vector3d::Zero();
};

// Shows the operator of a real robot what to do and returns once they confirm; throws (e.g.
// std::runtime_error) if they decline. The text names the object, the block and the marks.
using OperatorPrompt = std::function<void(const std::string& instruction)>;

struct SessionBindingSettings {
  std::uint64_t seed = 1;
  bool sensor_noise = true;
  bool grasp_assist = true;                // the sim's grasp assist (Protocol::grasp_assist)
  sim::WorldConfig world;                  // base physics settings; seed and grasp_assist set from above
  sim::ExperimenterConfig experimenter;    // the marks (known on every binding) and randomisation
  std::optional<Eigen::Isometry3d> zcam_pose;  // simulated rigs: the ZCam's mount (Protocol::zcam); unset: the head
  // Simulated rigs: which cameras exist. A session builds only those its protocol records (a
  // chapter-5 trial rendered the unrecorded head cameras beside the ZCam, ~half the rendering);
  // each camera's frames depend only on its own seed and index, so the others' are unchanged.
  bool zcam = true, head_cameras = true;
  OperatorPrompt operator_prompt;          // wam:IF only; empty: trial set-up is not supported
  RobotLog robot_log;                      // wam:IF, wam:udp: the driver's lines; empty: stderr
  wam::VirtualCanBus::Monitor wam_bus_monitor;  // wam:emulated only: every frame on its bus (tests)
};

class SessionBinding {
 public:
  virtual ~SessionBinding() = default;
  const std::string& name() const { return name_; }
  virtual Robot& robot() = 0;
  // Cameras render only while active (simulated rigs; a no-op elsewhere).
  virtual void set_cameras_active(bool active) = 0;
  // Sets a trial up: the robot ready, the object and the block at their marks (seeded noise in
  // the simulation).
  virtual void reset_trial(const sim::ObjectSpec& object, const sim::BlockSpec& block, std::uint64_t seed) = 0;
  // Chapter 4's experimenter puts a block that fell off the table back at its mark.
  virtual void replace_block_if_off_table() = 0;
  virtual bool grasp_assist_engaged_this_trial() const = 0;
  virtual std::optional<BindingTruth> truth() const = 0;
  // Seconds the binding simulated so far (0 on a real robot).
  virtual double simulated_seconds() const = 0;
  // What the binding says of a sensor it lacks, for errors ("the WAM's CAN bus carries ...").
  virtual std::string why_no_sensor() const { return "the binding has none"; }

 protected:
  explicit SessionBinding(std::string name) : name_(std::move(name)) {}

 private:
  std::string name_;
};

// The bindings a session accepts, for messages: "sim, wam:emulated, wam:<CAN interface> (e.g. wam:can0), wam:udp:...".
std::string valid_session_bindings();
// Throws std::invalid_argument naming `name` and the valid ones for an unknown binding (also for
// "replay:LOG", which replaces the session node by a log and is chosen with `--hal replay:LOG`);
// wam::CanBusError / wam::WamFault if the WAM cannot be reached or does not start.
std::unique_ptr<SessionBinding> make_session_binding(const std::string& name, const SessionBindingSettings& settings);
// A binding over a robot without a world (the wam:IF binding's kind), for any Robot: tests drive
// it with make_wam_robot("emulated"), the emulated WAM alone.
std::unique_ptr<SessionBinding> make_robot_only_binding(std::string name, std::unique_ptr<Robot> robot,
                                                        OperatorPrompt operator_prompt,
                                                        sim::ExperimenterConfig marks = {});

}  // namespace grounded::hal
