// Joint limits enforced by the HAL itself, whatever the binding (issue 6, "Commands are checked
// against joint position, velocity and torque limits in the HAL"). The interface base classes
// (hal::Arm, hal::Hand) run every command through a LimitChecker before the binding sees it, so a
// binding can never receive an out-of-limit command.
//
// Units: radians, rad/s, N*m. A refused command throws std::invalid_argument naming the joint
// (1-based, as the WAM manual numbers them, plus its name) and the offending value; nothing is
// sent. Thread-safety: const methods only; safe to share.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

namespace grounded::hal {

struct JointLimits {
  std::vector<std::string> names;  // one per joint, e.g. "j1" .. "j7"
  Eigen::VectorXd lower, upper;    // rad
  Eigen::VectorXd max_velocity;    // rad/s, > 0
  Eigen::VectorXd max_torque;      // N*m, > 0
  int dof() const { return static_cast<int>(lower.size()); }
  // q with every joint moved inside [lower, upper]: a measured position can lie a hair past a
  // limit the arm is held at, and a posture for the IK must not.
  Eigen::VectorXd clamped(const Eigen::VectorXd& q) const { return q.cwiseMax(lower).cwiseMin(upper); }
};

// The WAM's limits: positions of the WAM manual (sim::WamModel), torques = the effort limits
// 60/60/45/30/10/10/10 N*m, velocities 3 rad/s per joint (a HAL safety choice: the fastest motion
// of the thesis's behaviours, the shake, needs about 2 rad/s; the manual gives no per-joint figure).
JointLimits wam_limits();

class LimitChecker {
 public:
  // Throws std::invalid_argument if the limits are inconsistent (sizes, lower > upper, <= 0 maxima).
  explicit LimitChecker(JointLimits limits);
  const JointLimits& limits() const { return limits_; }
  // Each throws std::invalid_argument("<what>: joint 3 (j3) position 3.2 rad outside [-2.8, 2.8]")
  // on a wrong size, a non-finite value or a value beyond the limit. `what` names the command.
  void check_positions(const Eigen::VectorXd& q, const std::string& what) const;
  // The same test as check_positions, answered instead of thrown.
  bool within_positions(const Eigen::VectorXd& q) const;
  void check_velocities(const Eigen::VectorXd& dq, const std::string& what) const;
  void check_torques(const Eigen::VectorXd& tau, const std::string& what) const;
  // A scalar speed applied to every joint (a joint move's speed cap).
  void check_speed(double rad_per_s, const std::string& what) const;

 private:
  void check_size(const Eigen::VectorXd& v, const std::string& what) const;
  // The first joint whose position is not finite or outside its limits; -1 if none (q sized).
  Eigen::Index first_position_outside(const Eigen::VectorXd& q) const;
  JointLimits limits_;
};

}  // namespace grounded::hal
