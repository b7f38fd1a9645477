#include "hal/sim/sim_robot.h"

#include <cmath>
#include <stdexcept>

#include "hal/kinematics/wam_kinematics.h"
#include "sim/robot/robot.h"
#include "sim/robot/wam_model.h"

namespace grounded::hal {

namespace {
std::int64_t to_ns(double seconds) { return std::llround(seconds * 1e9); }
constexpr double kIkPositionTolerance = 0.005;     // m: "reached" for the HAL's reachability test
constexpr double kIkOrientationTolerance = 0.05;   // rad

// The arm's IK: the WAM's chain to the grasp point, the HAL's joint limits. The grasp point in
// frame 7 comes from the arm's own forward kinematics, so it is the point grasp_pose() reports.
kinematics::ChainKinematics arm_kinematics(const sim::Arm& arm, const JointLimits& limits) {
  const Eigen::Isometry3d base_from_7 = sim::WamModel::forward(arm.joint_positions())[7];
  const Eigen::Isometry3d frame7_from_tool = base_from_7.inverse() * arm.world_from_base().inverse() * arm.grasp_pose();
  kinematics::IkOptions o;
  o.accept_position = kIkPositionTolerance;
  o.accept_orientation = kIkOrientationTolerance;
  return kinematics::wam_kinematics(frame7_from_tool, limits.lower, limits.upper, o);
}
}  // namespace

class SimRobot::SimArm : public Arm {
 public:
  SimArm(sim::Arm& arm, const sim::World& world)
      : Arm(wam_limits()), arm_(arm), world_(world), kinematics_(arm_kinematics(arm, limits())) {}

  JointState joint_state() const override {
    return JointState{to_ns(world_.time()), arm_.joint_positions(), arm_.joint_velocities(), arm_.joint_torques()};
  }
  Eigen::Isometry3d grasp_pose() const override { return arm_.grasp_pose(); }
  bool at_target(double tolerance) const override { return !arm_.moving_linear() && arm_.at_target(tolerance); }

 protected:
  std::optional<Eigen::VectorXd> inverse_kinematics(const Eigen::Isometry3d& target,
                                                    const Eigen::VectorXd* posture) const override {
    // Seeded by the joint targets (where the arm is going), as the sim's own Cartesian moves are.
    const Eigen::VectorXd seed = posture ? *posture : Eigen::VectorXd(arm_.joint_targets());
    const kinematics::IkSolution s = kinematics_.inverse(arm_.world_from_base().inverse() * target, seed);
    if (!s.reached) return std::nullopt;
    return s.q;
  }
  void do_move_joints(const Eigen::VectorXd& q, double max_speed) override {
    arm_.set_max_speed(max_speed);
    arm_.set_joint_targets(sim::Vector7d(q));
  }
  void do_move_linear(const Eigen::Isometry3d& target, double duration_s) override {
    arm_.move_grasp_linear(target, duration_s);
  }
  void do_command_torques(const Eigen::VectorXd&) override {
    throw std::logic_error("Arm::command_torques: the sim binding has no torque mode");
  }

 private:
  sim::Arm& arm_;
  const sim::World& world_;
  kinematics::ChainKinematics kinematics_;
};

class SimRobot::SimHand : public Hand {
 public:
  SimHand(sim::Hand& hand, double max_force) : Hand(max_force), hand_(hand) {}
  bool settled() const override { return hand_.settled(); }
  // Inner (proximal) joints are entries 2..4 of the sim's order (spread F1, F2; inner F1..F3;
  // distal F1..F3). On nothing they close to 140 degrees; a finger that stopped more than
  // 20 degrees short of that is on an object. One still closing short of it is not: an object
  // that slipped out of the fingers leaves them closing on nothing for a second before they
  // reach the stop, and counted by position alone it was reported held (with the grasp assist
  // off, 22 of 60 chapter-5 grasps that lifted nothing). While the grasp assist is engaged the
  // fingers cannot lose what they hold (it is fixed to the palm), so a finger still settling counts.
  bool grasp_succeeded() const override {
    if (!hand_.closing()) return false;
    const Eigen::Matrix<double, 8, 1> q = hand_.joint_positions();
    const double open_limit = 120.0 * M_PI / 180.0;
    const bool assisted = hand_.grasp_assist_engaged();
    int on_object = 0;
    for (int k = 0; k < 3; ++k) on_object += q[2 + k] < open_limit && (assisted || !hand_.finger_closing(k)) ? 1 : 0;
    return on_object >= 2;
  }
  Eigen::VectorXd joint_positions() const override { return hand_.joint_positions(); }

 protected:
  void do_open() override { hand_.open(); }
  void do_grasp(double) override { hand_.close(); }  // fixed finger torque in the sim (see header)

 private:
  sim::Hand& hand_;
};

SimRobot::SimRobot(sim::World& world, SimRobotConfig config)
    : world_(world), config_(config), rig_(world, config.rig) {
  if (!world.has_robot()) throw std::invalid_argument("SimRobot: the world was built without a robot (WorldConfig.with_robot)");
  sim::Arm& a = world.robot().arm(0);
  arm_ = std::make_unique<SimArm>(a, world);
  hand_ = std::make_unique<SimHand>(a.hand(), config.hand_max_force_n);
  proprio_ = std::make_unique<BufferedSensor<Proprioception, ProprioSample>>(config.sample_buffer_capacity, 1.0 / sim::Robot::kControlPeriod);
  if (config.rig.zcam) rgbd_ = std::make_unique<BufferedSensor<RgbdCamera, RgbdSample>>(config.image_buffer_capacity, config.rig.zcam_fps);
  if (config.rig.head_cameras)
    for (auto& c : cameras_) c = std::make_unique<BufferedSensor<Camera, ImageSample>>(config.image_buffer_capacity, config.rig.head_fps);
  if (config.rig.microphone)
    microphone_ = std::make_unique<BufferedSensor<Microphone, AudioBlock>>(config.sample_buffer_capacity,
                                                                          config.rig.microphone_options.sample_rate_hz);
  world.robot().drain_proprioception();  // samples before the HAL took over are not ours
}

SimRobot::~SimRobot() = default;

Arm& SimRobot::arm() { return *arm_; }
Hand& SimRobot::hand() { return *hand_; }
Proprioception& SimRobot::proprioception() { return *proprio_; }
RgbdCamera* SimRobot::rgbd() { return rgbd_.get(); }
Camera* SimRobot::camera(int index) {
  if (index < 0 || index > 1) throw std::invalid_argument("SimRobot::camera: index " + std::to_string(index) + " is not 0 or 1");
  return cameras_[index].get();
}
Microphone* SimRobot::microphone() { return microphone_.get(); }
std::int64_t SimRobot::now_ns() const { return to_ns(world_.time()); }
std::int64_t SimRobot::tick_ns() const { return to_ns(world_.config().dt); }

void SimRobot::advance_ns(std::int64_t ns) {
  const std::int64_t end = now_ns() + ns;
  const std::int64_t half_tick = tick_ns() / 2;
  while (now_ns() + half_tick < end) {  // whole steps, rounded to the nearest count
    rig_.step();
    drain_sensors();
  }
}

void drain_rig_sensors(sim::SensorRig& rig, BufferedSensor<RgbdCamera, RgbdSample>* rgbd,
                       const std::array<std::unique_ptr<BufferedSensor<Camera, ImageSample>>, 2>& cameras,
                       BufferedSensor<Microphone, AudioBlock>* microphone, int sample_rate_hz) {
  if (rgbd)
    for (sim::TimedRgbd& f : rig.drain_rgbd())
      rgbd->push(RgbdSample{to_ns(f.time_s), f.index, std::move(f.frame.colour), std::move(f.frame.depth)});
  for (sim::TimedImage& im : rig.drain_head_images())
    if (cameras[im.camera]) cameras[im.camera]->push(ImageSample{to_ns(im.time_s), im.index, std::move(im.image)});
  if (microphone) {
    std::vector<std::int16_t> audio = rig.drain_audio();
    if (!audio.empty()) {
      const std::int64_t first = rig.audio_samples_rendered() - static_cast<std::int64_t>(audio.size());
      // Exact integer time of sample `first`: first * 1e9 / rate ns.
      microphone->push(AudioBlock{first * 1000000000LL / sample_rate_hz, first, sample_rate_hz, std::move(audio)});
    }
  }
  rig.drain_contact_events();  // the rig keeps them for the microphone; the HAL has no use yet
}

void SimRobot::drain_sensors() {
  for (sim::ProprioSample& s : world_.robot().drain_proprioception())
    proprio_->push(ProprioSample{to_ns(s.time_s), s.q[0], s.dq[0], s.tau[0], s.hand_q[0]});
  drain_rig_sensors(rig_, rgbd_.get(), cameras_, microphone_.get(),
                    static_cast<int>(config_.rig.microphone_options.sample_rate_hz));
}

}  // namespace grounded::hal
