#include "hal/wam/wam_robot.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "hal/kinematics/wam_kinematics.h"
#include "hal/wam/puck_emulator.h"
#include "hal/wam/sim_world_plant.h"
#include "hal/wam/socket_can_bus.h"

namespace grounded::hal::wam {

namespace {
constexpr double kIkPositionTolerance = 0.005;    // m, as the sim binding
constexpr double kIkOrientationTolerance = 0.05;  // rad
}  // namespace

class WamRobot::WamArm : public Arm {
 public:
  WamArm(WamRobot& robot)
      : Arm(robot.config_.driver.limits), robot_(robot), kinematics_(arm_kinematics(robot.config_, limits())) {}

  JointState joint_state() const override {
    const WamDriver& d = robot_.driver_;
    return JointState{robot_.now_ns(), d.q(), d.dq(), d.commanded_torques()};
  }
  Eigen::Isometry3d grasp_pose() const override { return pose_of(robot_.driver_.q()); }
  bool at_target(double tolerance) const override { return !linear_ && robot_.driver_.at_target(tolerance); }

  // Called before every driver cycle while a straight-line move runs.
  void update_linear(std::int64_t cycle_ns) {
    if (!linear_) return;
    const double x = std::clamp((cycle_ns - linear_start_ns_) * 1e-9 / linear_duration_, 0.0, 1.0);
    const double s = x * x * (3 - 2 * x);  // smoothstep: zero speed at both ends
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = (1 - s) * from_.translation() + s * to_.translation();
    pose.linear() = Eigen::Quaterniond(from_.rotation()).slerp(s, Eigen::Quaterniond(to_.rotation())).toRotationMatrix();
    sim::IkOptions o;
    o.max_iterations = 30;
    // Solved to well under a cycle's motion: with the default tolerances (0.1 mm, 1 mrad) a
    // converged seed comes back unchanged, and the slow ends of the path streamed as a staircase
    // (a step every few cycles), whose steps the driver's feedforward turned into torque spikes.
    o.position_tolerance = 1e-6;
    o.orientation_tolerance = 1e-5;
    const sim::IkResult r = sim::solve_ik(robot_.driver_.target(), base_target(pose), tool(), o);
    robot_.driver_.set_target(r.q);
    if (x >= 1.0) linear_ = false;
  }

 protected:
  std::optional<Eigen::VectorXd> inverse_kinematics(const Eigen::Isometry3d& target) const override {
    // Seeded by the driver's joint target (where the arm is going), within the driver's limits.
    const kinematics::IkSolution s = kinematics_.inverse(base_target(target), robot_.driver_.target());
    if (!s.reached) return std::nullopt;
    return s.q;
  }
  void do_move_joints(const Eigen::VectorXd& q, double max_speed) override {
    linear_ = false;
    robot_.driver_.move_joints(Vector7d(q), max_speed);
  }
  void do_move_linear(const Eigen::Isometry3d& target, double duration_s) override {
    from_ = grasp_pose();
    to_ = target;
    linear_duration_ = duration_s;
    linear_start_ns_ = robot_.driver_.next_cycle_ns();
    linear_ = true;
  }
  void do_command_torques(const Eigen::VectorXd& tau) override {
    linear_ = false;
    robot_.driver_.command_torques(Vector7d(tau));
  }

 private:
  Eigen::Isometry3d tool() const { return Eigen::Isometry3d(Eigen::Translation3d(0, 0, robot_.config_.grasp_offset_m)); }
  Eigen::Isometry3d base_target(const Eigen::Isometry3d& world_target) const {
    return robot_.config_.world_from_base.inverse() * world_target;
  }
  Eigen::Isometry3d pose_of(const Vector7d& q) const {
    return robot_.config_.world_from_base * sim::WamModel::forward(q)[7] * tool();
  }
  // The WAM's chain to the grasp point within the driver's (possibly narrowed) limits.
  static kinematics::ChainKinematics arm_kinematics(const WamRobotConfig& c, const JointLimits& limits) {
    kinematics::IkOptions o;
    o.accept_position = kIkPositionTolerance;
    o.accept_orientation = kIkOrientationTolerance;
    return kinematics::wam_kinematics(Eigen::Isometry3d(Eigen::Translation3d(0, 0, c.grasp_offset_m)), limits.lower,
                                      limits.upper, o);
  }
  WamRobot& robot_;
  kinematics::ChainKinematics kinematics_;
  bool linear_ = false;
  Eigen::Isometry3d from_, to_;
  double linear_duration_ = 1;
  std::int64_t linear_start_ns_ = 0;
};

class WamRobot::WamHand : public Hand {
 public:
  WamHand(WamDriver& driver, double max_force) : Hand(max_force), driver_(driver) {}
  bool settled() const override {
    const HandState& h = driver_.hand();
    for (int k = 0; k < 3; ++k)
      if (h.mode[k] == mode::TRAPEZOIDAL || h.mode[k] == mode::VELOCITY) return false;
    return true;
  }
  // As the sim binding: closing, and at least two inner joints 20 degrees or more short of their
  // 140-degree closed limit (meaningful once settled(), as hal::Hand says).
  bool grasp_succeeded() const override {
    const HandState& h = driver_.hand();
    if (!h.closing) return false;
    int stalled = 0;
    for (int i = 2; i <= 4; ++i) stalled += h.positions[i] < 120.0 * M_PI / 180.0 ? 1 : 0;
    return stalled >= 2;
  }
  Eigen::VectorXd joint_positions() const override { return driver_.hand().positions; }

 protected:
  void do_open() override { driver_.hand_open(); }
  void do_grasp(double force_limit_n) override { driver_.hand_close(force_limit_n); }

 private:
  WamDriver& driver_;
};

WamRobot::WamRobot(CanBus& bus, WamRobotConfig config) : config_(std::move(config)), driver_(bus, config_.driver) {
  if (!std::isfinite(config_.grasp_offset_m) || config_.grasp_offset_m < 0 || config_.grasp_offset_m > 0.5)
    throw std::invalid_argument("WamRobotConfig: grasp_offset_m must be in [0, 0.5]");
  driver_.start();
  t0_ = bus.now_ns();
  arm_ = std::make_unique<WamArm>(*this);
  hand_ = std::make_unique<WamHand>(driver_, config_.hand_max_force_n);
  proprio_ = std::make_unique<BufferedSensor<Proprioception, ProprioSample>>(config_.sample_buffer_capacity,
                                                                              1.0 / config_.driver.period_s);
}

WamRobot::~WamRobot() = default;

Arm& WamRobot::arm() { return *arm_; }
Hand& WamRobot::hand() { return *hand_; }
Proprioception& WamRobot::proprioception() { return *proprio_; }
Camera* WamRobot::camera(int index) {
  if (index < 0 || index > 1) throw std::invalid_argument("WamRobot::camera: index " + std::to_string(index) + " is not 0 or 1");
  return nullptr;
}
std::int64_t WamRobot::now_ns() const { return driver_.now_ns() - t0_; }
std::int64_t WamRobot::tick_ns() const { return std::llround(config_.driver.period_s * 1e9); }

void WamRobot::advance_ns(std::int64_t ns) {
  const std::int64_t end = driver_.now_ns() + ns;
  while (driver_.next_cycle_ns() <= end) {
    arm_->update_linear(driver_.next_cycle_ns());
    driver_.run_cycle();
    proprio_->push(ProprioSample{now_ns(), driver_.q(), driver_.dq(), driver_.commanded_torques(), driver_.hand().positions});
  }
  driver_.run_until(end);
}

bool WamRobot::wait_for_activation(double timeout_s) {
  const std::int64_t end = driver_.now_ns() + std::llround(timeout_s * 1e9);
  while (!driver_.active()) {
    if (driver_.now_ns() >= end) return false;
    advance_ns(tick_ns());
  }
  return true;
}

namespace {
struct EmulatedRig {
  VirtualCanBus bus;
  RigidArmPlant plant;
  PuckEmulator emulator{bus, plant};
};
struct EmulatedWorldRig {
  explicit EmulatedWorldRig(sim::World& world) : plant(world), emulator(bus, plant, {}, &plant) {}
  VirtualCanBus bus;
  SimWorldPlant plant;
  PuckEmulator emulator;
};
// Starts the robot on the rig's bus, presses the emulated pendant's Shift-Activate.
template <typename Rig>
std::unique_ptr<Robot> start_emulated(std::shared_ptr<Rig> rig) {
  auto robot = std::make_unique<WamRobot>(rig->bus);
  robot->keep_alive(rig);
  rig->emulator.shift_activate();
  if (!robot->wait_for_activation(0.1)) throw WamFault("make_wam_robot: the emulated safety module did not activate");
  return robot;
}
}  // namespace

std::unique_ptr<Robot> make_emulated_wam_robot(sim::World& world) {
  return start_emulated(std::make_shared<EmulatedWorldRig>(world));
}

std::unique_ptr<Robot> make_wam_robot(const std::string& spec) {
  if (spec.empty()) throw std::invalid_argument("make_wam_robot: empty spec (want \"emulated\" or a CAN interface such as \"can0\")");
  if (spec == "emulated") return start_emulated(std::make_shared<EmulatedRig>());
  auto bus = std::make_shared<SocketCanBus>(spec);
  auto robot = std::make_unique<WamRobot>(*bus);
  robot->keep_alive(bus);
  return robot;
}

}  // namespace grounded::hal::wam
