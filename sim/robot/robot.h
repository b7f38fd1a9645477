// The simulated robot (issue 5): an upper torso with one or two 7-DOF WAMs (the thesis's
// behaviours use the right arm, index 0), each with a 3-finger BarrettHand BH8-280.
//
// Control: joint position control at 500 Hz (every 2 ms of simulated time). Each joint is an ODE
// hinge whose implicit velocity motor (dParamVel, dParamFMax = the joint's effort limit) is
// commanded v = v_ref + kv (q_ref - q), where q_ref moves towards the target at a bounded speed.
// Implicit motors stay stable for the light wrist and finger links where explicit PD torques blow
// up (sim-and-wam.md 1.2). Joint limits are ODE stops and targets are clamped to them.
//
// Hand: each finger's inner (proximal) joint closes with a torque-limited motor; its distal joint
// follows at 1/3 of the inner angle (the 125:1 / 375:1 gearing) until the inner link stalls on
// contact (the TorqueSwitch breakaway), after which the distal joint closes on its own. F1 and F2
// spread about the palm normal; F3 is fixed. An optional grasp assist (WorldConfig.grasp_assist)
// adds a fixed joint palm-object once at least two opposing fingers have touched the same object
// for 50 ms of simulated time while closing; it is released when the hand opens. Whether it ever
// engaged is reported per trial (Hand::grasp_assist_engaged), so experiments can be run without it.
//
// Proprioception: one sample every 2 ms: time, joint positions, velocities and torques (the
// motor's constraint torque about each axis, from ODE joint feedback) of every arm, plus the hand.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <vector>

#include "sim/render/scene.h"
#include "sim/robot/wam_model.h"
#include "sim/world/ode_handles.h"

namespace grounded::sim {

class World;

struct ProprioSample {
  double time_s = 0;
  std::vector<Vector7d> q, dq, tau;  // per arm
  std::vector<Eigen::Matrix<double, 8, 1>> hand_q;  // per arm: spread F1, F2; inner F1..F3; distal F1..F3
};

class Hand {
 public:
  void close();
  void open();
  void set_spread(double radians);  // 0 = F1, F2 opposite F3; pi = beside it
  bool closing() const { return closing_; }
  // True once every finger has stopped (stalled on an object or at its limit).
  bool settled() const;
  // Whether finger k (0 = F1, 1 = F2, 2 = F3) is closing: its inner joint turned more than
  // 0.05 rad towards the palm over the last 100 ms (a finger closing on nothing moves 0.15 rad in
  // that time; one pressing on an object jitters by about 0.01).
  bool finger_closing(int k) const;
  Eigen::Matrix<double, 8, 1> joint_positions() const;
  bool grasp_assist_engaged() const { return assist_joint_ != nullptr; }
  bool grasp_assist_ever_engaged() const { return assist_ever_; }
  void clear_assist_log() { assist_ever_ = false; }
  int palm_body() const { return palm_body_; }
  const std::vector<int>& finger_bodies() const { return finger_bodies_; }

 private:
  friend class Robot;
  struct Finger {
    dJointID spread = nullptr;
    dJointID inner = nullptr, distal = nullptr;
    bool broken_away = false;
    int stall_ticks = 0;
    std::vector<int> bodies;
    // The inner joint's angle at each of the last kInnerHistory controller ticks (a ring).
    static constexpr int kInnerHistory = 50;  // 100 ms at 500 Hz
    std::array<double, kInnerHistory> inner_history{};
    int history_next = 0;
  };
  void tick(World& world, bool assist_enabled);
  void update_assist(World& world);
  std::vector<JointPtr> joints_;
  Finger fingers_[3];
  std::vector<int> finger_bodies_;
  int palm_body_ = -1;
  bool closing_ = false;
  double spread_target_ = 0;
  JointPtr assist_joint_;
  int assist_object_ = -1, assist_ticks_ = 0;
  bool assist_ever_ = false;
};

class Arm {
 public:
  // Targets are clamped to the joint limits; the reference moves there at max_speed (rad/s).
  void set_joint_targets(const Vector7d& q);
  Vector7d joint_targets() const { return target_; }
  void set_max_speed(double rad_per_s) { max_speed_ = rad_per_s; }
  bool at_target(double tolerance = 0.01) const;
  Vector7d joint_positions() const;
  Vector7d joint_velocities() const;
  Vector7d joint_torques() const;  // N*m, last step's motor torques

  // Palm frame (origin at the palm base, z out of the palm towards the fingers) in the world,
  // by forward kinematics of the measured joints, and the grasp point 0.12 m out along palm z.
  Eigen::Isometry3d palm_pose() const;
  Eigen::Isometry3d grasp_pose() const;
  Eigen::Isometry3d world_from_base() const { return world_from_base_; }
  // DLS IK for the grasp point at `target` (world), then set_joint_targets. Returns the IK result.
  IkResult move_grasp_to(const Eigen::Isometry3d& target, const IkOptions& options = {});
  // Moves the grasp point along a straight line (orientation by slerp) to `target` over
  // `duration_s` of simulated time, re-solving the IK (warm-started DLS) at every control tick.
  // A later set_joint_targets or move_grasp_to cancels it.
  void move_grasp_linear(const Eigen::Isometry3d& target, double duration_s);
  bool moving_linear() const { return linear_active_; }
  // A palm-down orientation (palm z = world -z) with the fingers' closing direction along `yaw`.
  static Eigen::Matrix3d palm_down(double yaw);

  Hand& hand() { return hand_; }
  const Hand& hand() const { return hand_; }
  const std::vector<int>& link_bodies() const { return link_bodies_; }

 private:
  friend class Robot;
  void tick(double dt_control);
  Eigen::Isometry3d world_from_base_;
  std::vector<JointPtr> joints_;
  std::vector<dJointFeedback> feedback_ = std::vector<dJointFeedback>(7);
  std::vector<int> link_bodies_;
  Vector7d target_ = Vector7d::Zero(), reference_ = Vector7d::Zero(), reference_velocity_ = Vector7d::Zero();
  double max_speed_ = 1.0;
  double kv_ = 25.0;  // 1/s, position-error gain of the velocity servo
  bool linear_active_ = false;
  Eigen::Isometry3d linear_from_, linear_to_;
  double linear_duration_ = 0, linear_elapsed_ = 0;
  Hand hand_;
};

class Robot {
 public:
  explicit Robot(World& world);
  ~Robot();
  Arm& arm(int i);
  const Arm& arm(int i) const;
  int arm_count() const { return static_cast<int>(arms_.size()); }
  // Proprioception samples since the last call (500 Hz).
  std::vector<ProprioSample> drain_proprioception();
  bool grasp_assist_engaged() const;
  // Puts every link back where it was built (the ready pose, hand open), at rest; releases the
  // grasp assist and clears its per-trial flag. Used by the experimenter between trials.
  void reset();
  // Torso, head and arm mounts: static visuals for the renderer.
  const std::vector<Primitive>& static_visuals() const { return static_visuals_; }
  // Where the head's cameras are (world frame; camera x right, y down, z forward). The head does
  // not move in this model, so these do not depend on the robot's state.
  static Eigen::Isometry3d zcam_pose();
  static Eigen::Isometry3d head_camera_pose(int index);  // 0 = left, 1 = right

  static constexpr double kControlPeriod = 0.002;  // 500 Hz

  // Called by World::step.
  void before_step(double time_s);
  void after_step(double time_s);

 private:
  void build_arm(int index, const Eigen::Isometry3d& world_from_base);
  void build_hand(Arm& arm, int link7_body, const Eigen::Isometry3d& world_from_palm);
  World& world_;
  std::vector<std::unique_ptr<Arm>> arms_;
  std::vector<ProprioSample> samples_;
  std::vector<Primitive> static_visuals_;
  std::vector<std::pair<int, Eigen::Isometry3d>> build_poses_;  // body id, frame pose as built
  double next_tick_ = 0;
};

}  // namespace grounded::sim
