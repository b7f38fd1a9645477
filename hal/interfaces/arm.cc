#include "hal/interfaces/arm.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace grounded::hal {

Eigen::Matrix3d palm_down(double yaw) {
  // The palm frame's convention (as sim::Arm::palm_down): palm z = world -z, palm y (the F3 side,
  // the fingers' closing direction) along the horizontal direction `yaw`.
  const Eigen::Vector3d y(std::cos(yaw), std::sin(yaw), 0);
  const Eigen::Vector3d z(0, 0, -1);
  Eigen::Matrix3d r;
  r.col(0) = y.cross(z);
  r.col(1) = y;
  r.col(2) = z;
  return r;
}

Eigen::Isometry3d palm_down_at(const Eigen::Vector3d& p, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = palm_down(yaw);
  t.translation() = p;
  return t;
}

Arm::Arm(JointLimits limits) : checker_(std::move(limits)) {}

void Arm::move_joints(const Eigen::VectorXd& q, double max_speed) {
  checker_.check_positions(q, "Arm::move_joints");
  checker_.check_speed(max_speed, "Arm::move_joints");
  do_move_joints(q, max_speed);
}

Eigen::VectorXd Arm::solve_checked(const Eigen::Isometry3d& target, const std::string& what,
                                   const Eigen::VectorXd* posture) const {
  const Eigen::Vector3d p = target.translation();
  if (!p.allFinite() || !target.linear().allFinite())
    throw std::invalid_argument(what + ": target is not finite");
  if (posture) checker_.check_positions(*posture, what + " posture");
  const std::optional<Eigen::VectorXd> q = inverse_kinematics(target, posture);
  if (!q) {
    std::ostringstream s;
    s << what << ": target (" << p.x() << ", " << p.y() << ", " << p.z() << ") m is unreachable";
    throw std::invalid_argument(s.str());
  }
  checker_.check_positions(*q, what);
  return *q;
}

std::optional<Eigen::VectorXd> Arm::solve_within_limits(const Eigen::Isometry3d& target,
                                                        const Eigen::VectorXd* posture) const {
  if (!target.translation().allFinite() || !target.linear().allFinite()) return std::nullopt;
  std::optional<Eigen::VectorXd> q = inverse_kinematics(target, posture);
  if (q && !checker_.within_positions(*q)) q.reset();
  return q;
}

bool Arm::reachable(const Eigen::Isometry3d& target) const { return solve_within_limits(target, nullptr).has_value(); }

bool Arm::reachable(const Eigen::Isometry3d& target, const Eigen::VectorXd& posture) const {
  return solve(target, posture).has_value();
}

std::optional<Eigen::VectorXd> Arm::solve(const Eigen::Isometry3d& target, const Eigen::VectorXd& posture) const {
  checker_.check_positions(posture, "Arm::solve posture");  // reachable(target, posture) too
  return solve_within_limits(target, &posture);
}

void Arm::move_cartesian(const Eigen::Isometry3d& target, double max_speed) {
  checker_.check_speed(max_speed, "Arm::move_cartesian");
  do_move_joints(solve_checked(target, "Arm::move_cartesian"), max_speed);
}

void Arm::move_cartesian(const Eigen::Isometry3d& target, double max_speed, const Eigen::VectorXd& posture) {
  checker_.check_speed(max_speed, "Arm::move_cartesian");
  do_move_joints(solve_checked(target, "Arm::move_cartesian", &posture), max_speed);
}

void Arm::move_linear(const Eigen::Isometry3d& target, double duration_s) {
  if (!std::isfinite(duration_s) || duration_s <= 0)
    throw std::invalid_argument("Arm::move_linear: duration_s " + std::to_string(duration_s) + " must be > 0");
  const Eigen::VectorXd q_end = solve_checked(target, "Arm::move_linear");
  checker_.check_velocities((q_end - joint_state().q) / duration_s, "Arm::move_linear");
  do_move_linear(target, duration_s);
}

void Arm::command_torques(const Eigen::VectorXd& tau) {
  checker_.check_torques(tau, "Arm::command_torques");
  do_command_torques(tau);
}

}  // namespace grounded::hal
