// hal::Arm — one robot arm as the behaviours see it (issue 6): joint state, joint moves, Cartesian
// moves of the grasp point, torque commands. Every command goes through the HAL's LimitChecker in
// this base class before the binding's do_* hook is called; a refused command throws
// std::invalid_argument naming the joint and value (or the unreachable target) and sends nothing.
//
// Frames and units: world frame of the binding (x forward, y left, z up, metres), radians, rad/s,
// N*m. Times are int64 nanoseconds on the robot's session clock. Commands return at once; the
// motion happens while the Robot's clock advances (Robot::wait). Not thread-safe.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>

#include "hal/interfaces/limits.h"

namespace grounded::hal {

struct JointState {
  std::int64_t time_ns = 0;
  Eigen::VectorXd q, dq, tau;  // rad, rad/s, N*m
};

// A palm-down orientation (palm normal = world -z) with the fingers' closing direction (palm y,
// the F3 side) along yaw.
Eigen::Matrix3d palm_down(double yaw);
// The grasp-point pose at `p` (world, m) with palm_down(yaw): the target of a palm-down move.
Eigen::Isometry3d palm_down_at(const Eigen::Vector3d& p, double yaw);

class Arm {
 public:
  explicit Arm(JointLimits limits);
  virtual ~Arm() = default;
  Arm(const Arm&) = delete;
  Arm& operator=(const Arm&) = delete;

  const JointLimits& limits() const { return checker_.limits(); }
  int dof() const { return limits().dof(); }

  virtual JointState joint_state() const = 0;
  // The grasp point (between the fingertips) in the world, from the measured joints.
  virtual Eigen::Isometry3d grasp_pose() const = 0;
  // Whether the grasp point can be put at `target`: inverse kinematics finds joints within the
  // position limits. Commands nothing.
  bool reachable(const Eigen::Isometry3d& target) const;
  // As reachable(target), with the inverse kinematics started from `posture` (joint positions,
  // within the limits) instead of from where the arm is going: of a redundant arm's solutions,
  // the one found nearest `posture`.
  bool reachable(const Eigen::Isometry3d& target, const Eigen::VectorXd& posture) const;
  // The joint positions reachable(target, posture) found (within the limits), or none. Commands
  // nothing: a behaviour plans a path of poses with it, each solved from the one before.
  std::optional<Eigen::VectorXd> solve(const Eigen::Isometry3d& target, const Eigen::VectorXd& posture) const;
  // Whether the last joint or Cartesian move has arrived (every joint within `tolerance` rad).
  virtual bool at_target(double tolerance = 0.01) const = 0;

  // Joint move to q (checked against position limits) at most `max_speed` rad/s per joint
  // (checked against every joint's velocity limit).
  void move_joints(const Eigen::VectorXd& q, double max_speed = 1.0);
  // Cartesian move of the grasp point: inverse kinematics to the target (unreachable: throws
  // std::invalid_argument naming the target), then move_joints to the solution.
  void move_cartesian(const Eigen::Isometry3d& target, double max_speed = 1.0);
  // As move_cartesian, with the inverse kinematics started from `posture` (joint positions within
  // the limits; else std::invalid_argument): the 7-DOF arm reaches most poses with a family of
  // elbow and wrist configurations, and which one the arm is in decides what the next motions can
  // do (a turn that one configuration makes smoothly runs another into a joint limit). A behaviour
  // that needs one configuration asks for it here, whatever the arm did before.
  void move_cartesian(const Eigen::Isometry3d& target, double max_speed, const Eigen::VectorXd& posture);
  // Straight-line Cartesian move of the grasp point over duration_s. The end configuration is
  // solved and checked as move_cartesian, and so is the mean joint speed |q_end - q_now| / duration.
  void move_linear(const Eigen::Isometry3d& target, double duration_s);
  // Torque mode: joint torques (checked against the torque limits). A binding without torque
  // mode throws std::logic_error after the check.
  void command_torques(const Eigen::VectorXd& tau);

 protected:
  // Binding hooks: called only with checked commands. The IK starts from `posture` when given
  // (checked against the limits), else from the joint target (where the arm is going).
  virtual std::optional<Eigen::VectorXd> inverse_kinematics(const Eigen::Isometry3d& target,
                                                            const Eigen::VectorXd* posture) const = 0;
  virtual void do_move_joints(const Eigen::VectorXd& q, double max_speed) = 0;
  virtual void do_move_linear(const Eigen::Isometry3d& target, double duration_s) = 0;
  virtual void do_command_torques(const Eigen::VectorXd& tau) = 0;

 private:
  Eigen::VectorXd solve_checked(const Eigen::Isometry3d& target, const std::string& what,
                                const Eigen::VectorXd* posture = nullptr) const;
  // The binding's IK answer if the target is finite and the answer within the limits; else none.
  std::optional<Eigen::VectorXd> solve_within_limits(const Eigen::Isometry3d& target,
                                                     const Eigen::VectorXd* posture) const;
  LimitChecker checker_;
};

}  // namespace grounded::hal
