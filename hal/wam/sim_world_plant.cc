#include "hal/wam/sim_world_plant.h"

#include <cmath>
#include <stdexcept>

#include "sim/robot/robot.h"

namespace grounded::hal::wam {

namespace {
RigidArmPlantOptions starting_at(RigidArmPlantOptions o, sim::World& world) {
  if (!world.has_robot()) throw std::invalid_argument("SimWorldPlant: the world was built without a robot");
  o.q0 = world.robot().arm(0).joint_positions();
  return o;
}
constexpr double kServoSpeed = 3.0;      // rad/s: the sim servo's reference may move this fast (the HAL's limit)
constexpr double kHandSettleS = 0.05;    // the sim hand's stall counter needs this long after a command
constexpr double kStalledShortOf = 120.0 * M_PI / 180;  // inner angle: stopped on something
}  // namespace

SimWorldPlant::SimWorldPlant(sim::World& world, RigidArmPlantOptions options)
    : world_(world), model_(starting_at(std::move(options), world)) {}

void SimWorldPlant::step(const Vector7d& tau, bool braked, double dt) {
  model_.step(tau, braked, dt);
  sim::Arm& arm = world_.robot().arm(0);
  arm.set_max_speed(kServoSpeed);
  arm.set_joint_targets(model_.q());
  pending_s_ += dt;
  const double h = world_.config().dt;
  while (pending_s_ >= h - 1e-12) {
    if (step_world_) {
      step_world_();
    } else {
      world_.step();
      world_.robot().drain_proprioception();  // the sim servo's samples: not the WAM's (unbounded otherwise)
    }
    pending_s_ -= h;
  }
}

void SimWorldPlant::close() {
  world_.robot().arm(0).hand().close();
  command_time_s_ = world_.time();
}

void SimWorldPlant::open() {
  world_.robot().arm(0).hand().open();
  command_time_s_ = world_.time();
}

Eigen::Vector4d SimWorldPlant::angles() const {
  const Eigen::Matrix<double, 8, 1> q = world_.robot().arm(0).hand().joint_positions();
  return Eigen::Vector4d(q[2], q[3], q[4], q[0]);
}

bool SimWorldPlant::moving() const {
  const bool recent = command_time_s_ >= 0 && world_.time() - command_time_s_ < kHandSettleS;
  return recent || !world_.robot().arm(0).hand().settled();
}

bool SimWorldPlant::stalled(int finger) const {
  if (finger < 0 || finger > 2) throw std::invalid_argument("SimWorldPlant::stalled: finger " + std::to_string(finger));
  const sim::Hand& h = world_.robot().arm(0).hand();
  return h.closing() && h.joint_positions()[2 + finger] < kStalledShortOf;
}

}  // namespace grounded::hal::wam
