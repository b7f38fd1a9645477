#include "hal/session/session_binding.h"

#include <cstdio>
#include <stdexcept>

#include "hal/sim/sim_robot.h"
#include "hal/wam/emulated_wam_robot.h"
#include "hal/wam/wam_robot.h"
#include "sim/render/counter_rng.h"
#include "sim/robot/wam_model.h"

namespace grounded::hal {
namespace {

// The rig's seed and buffers, the same on both simulated bindings (same sensors, same noise).
sim::SensorRigConfig rig_config(const SessionBindingSettings& s) {
  sim::SensorRigConfig c;
  c.add_noise = s.sensor_noise;
  c.seed = sim::mix64(s.seed + 0x9E3779B97F4A7C15ull * 0xC0FFEE);
  c.zcam_pose = s.zcam_pose;
  c.zcam = s.zcam;
  c.head_cameras = s.head_cameras;
  return c;
}
constexpr std::size_t kImageBufferCapacity = 100000;     // the session drains after every behaviour
constexpr std::size_t kSampleBufferCapacity = 10000000;  // never drop a sample

// A WAM's arm is not put back by the experimenter: it goes to the ready pose through the driver,
// and the hand opens, before anything is placed (what the thesis's robot did between trials).
void go_home(Robot& robot) {
  robot.hand().open();
  robot.arm().move_joints(sim::WamModel::ready_pose(), 1.0);
  if (!robot.wait_until_arrived(8.0, 0.01))
    throw std::runtime_error("the WAM did not reach its ready pose within 8 s before the trial's set-up");
  for (int i = 0; i < 1000 && !robot.hand().settled(); ++i) robot.wait(0.002);
}

// "sim" and "wam:emulated": a robot in a simulated world whose experimenter sets trials up.
class SimulatedBinding : public SessionBinding {
 public:
  SimulatedBinding(std::string name, const SessionBindingSettings& s) : SessionBinding(std::move(name)) {
    sim::WorldConfig wc = s.world;
    wc.seed = s.seed;
    wc.grasp_assist = s.grasp_assist;
    world_ = std::make_unique<sim::World>(wc);
    if (this->name() == "sim") {
      SimRobotConfig c;
      c.rig = rig_config(s);
      c.image_buffer_capacity = kImageBufferCapacity;
      c.sample_buffer_capacity = kSampleBufferCapacity;
      auto r = std::make_unique<SimRobot>(*world_, c);
      cameras_ = [p = r.get()](bool on) { p->set_cameras_active(on); };
      robot_ = std::move(r);
    } else {
      wam::EmulatedWamRobotConfig c;
      c.rig = rig_config(s);
      c.image_buffer_capacity = kImageBufferCapacity;
      c.sample_buffer_capacity = kSampleBufferCapacity;
      c.bus_monitor = s.wam_bus_monitor;
      auto r = std::make_unique<wam::EmulatedWamRobot>(*world_, c);
      r->set_cameras_active(true);  // as the sim binding starts: the session switches them per behaviour
      cameras_ = [p = r.get()](bool on) { p->set_cameras_active(on); };
      robot_ = std::move(r);
      home_first_ = true;
    }
    experimenter_ = std::make_unique<sim::Experimenter>(*world_, s.experimenter);
  }

  Robot& robot() override { return *robot_; }
  void set_cameras_active(bool active) override { cameras_(active); }
  void reset_trial(const sim::ObjectSpec& object, const sim::BlockSpec& block, std::uint64_t seed) override {
    if (home_first_) go_home(*robot_);
    experimenter_->reset(object, block, seed);
  }
  void replace_block_if_off_table() override {
    if (experimenter_->block_off_table()) experimenter_->replace_block();
  }
  bool grasp_assist_engaged_this_trial() const override { return experimenter_->grasp_assist_engaged_this_trial(); }
  std::optional<BindingTruth> truth() const override {
    return BindingTruth{world_->block_inside(experimenter_->object_id(), experimenter_->block_id()),
                        experimenter_->block_off_table(), world_->pose(experimenter_->object_id()),
                        world_->pose(experimenter_->block_id()).translation()};
  }
  double simulated_seconds() const override { return world_->time(); }

 private:
  std::unique_ptr<sim::World> world_;  // first: outlives the robot and the experimenter
  std::unique_ptr<Robot> robot_;
  std::unique_ptr<sim::Experimenter> experimenter_;
  std::function<void(bool)> cameras_;
  bool home_first_ = false;
};

// A robot without a world (a real WAM): the operator sets trials up.
class RobotOnlyBinding : public SessionBinding {
 public:
  RobotOnlyBinding(std::string name, std::unique_ptr<Robot> robot, OperatorPrompt prompt, sim::ExperimenterConfig marks)
      : SessionBinding(std::move(name)), robot_(std::move(robot)), prompt_(std::move(prompt)), marks_(marks) {}

  Robot& robot() override { return *robot_; }
  void set_cameras_active(bool) override {}
  void reset_trial(const sim::ObjectSpec& object, const sim::BlockSpec& block, std::uint64_t) override {
    if (!prompt_)
      throw std::runtime_error("binding " + name() +
                               ": setting a trial up (the experimenter's reset: object and block placed at their marks) "
                               "is not supported yet without an operator at a terminal (run with stdin a terminal)");
    go_home(*robot_);
    char text[400];
    std::snprintf(text, sizeof text,
                  "place %s (%s) with its centre at x=%.3f y=%.3f m and block %s at x=%.3f y=%.3f m (robot base frame "
                  "of the sim: table top z=0), then confirm",
                  object.name.c_str(), object.pose == sim::Pose::Upright ? "upright" : "flipped over",
                  marks_.object_mark.x, marks_.object_mark.y, block.name.c_str(), marks_.block_mark.x, marks_.block_mark.y);
    prompt_(text);
  }
  void replace_block_if_off_table() override {
    if (!prompt_)
      throw std::runtime_error("binding " + name() + ": putting a fallen block back is not supported yet without an operator");
    char text[200];
    std::snprintf(text, sizeof text, "if the block fell off the table, put it back at x=%.3f y=%.3f m, then confirm",
                  marks_.block_mark.x, marks_.block_mark.y);
    prompt_(text);
  }
  bool grasp_assist_engaged_this_trial() const override { return false; }
  std::optional<BindingTruth> truth() const override { return std::nullopt; }
  double simulated_seconds() const override { return 0; }
  std::string why_no_sensor() const override {
    return "the WAM's CAN bus carries only the arm's and the hand's pucks (cameras and microphone are not wired to "
           "this binding yet)";
  }

 private:
  std::unique_ptr<Robot> robot_;
  OperatorPrompt prompt_;
  sim::ExperimenterConfig marks_;
};

}  // namespace

std::string valid_session_bindings() {
  return "sim, wam:emulated, wam:<CAN interface> (e.g. wam:can0), wam:udp:127.0.0.1:PORT (a grounded-wam-emulator process)";
}

std::unique_ptr<SessionBinding> make_session_binding(const std::string& name, const SessionBindingSettings& settings) {
  if (name == "sim" || name == "wam:emulated") return std::make_unique<SimulatedBinding>(name, settings);
  if (name.rfind("wam:", 0) == 0 && name.size() > 4)
    return make_robot_only_binding(name, wam::make_wam_robot(name.substr(4), settings.robot_log), settings.operator_prompt,
                                   settings.experimenter);
  if (name.rfind("replay:", 0) == 0)
    throw std::invalid_argument("hal binding '" + name + "': a replay replaces the session by its log; choose it with "
                                "`grounded run GRAPH --hal " + name + "` (session bindings: " + valid_session_bindings() + ")");
  throw std::invalid_argument("hal binding '" + name + "': unknown (valid: " + valid_session_bindings() + ")");
}

std::unique_ptr<SessionBinding> make_robot_only_binding(std::string name, std::unique_ptr<Robot> robot,
                                                        OperatorPrompt operator_prompt, sim::ExperimenterConfig marks) {
  if (!robot) throw std::invalid_argument("make_robot_only_binding: no robot");
  return std::make_unique<RobotOnlyBinding>(std::move(name), std::move(robot), std::move(operator_prompt), marks);
}

}  // namespace grounded::hal
