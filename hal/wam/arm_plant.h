// What moves the emulated WAM's joints (issue 8). The puck emulator asks an ArmPlant to advance
// by dt under the joint torques its pucks were commanded; the plant owns the joint state.
//
// RigidArmPlant is the default: a torque-driven rigid 7-link model of its own (WamDynamics:
// link inertias of wam7w.conf, the hand as a payload, armature), integrated semi-implicitly with
// viscous joint friction and hard joint stops. It is used instead of the ODE simulation's arm
// because sim::Arm's hinges are velocity-motor servos whose joints the HAL cannot reach (adding
// dJointAddHingeTorque would need sim internals and would fight the motors). CallbackArmPlant
// lets a test drive the joints any way it likes. Deterministic; not thread-safe.
#pragma once
#include <functional>

#include "hal/wam/wam_dynamics.h"

namespace grounded::hal::wam {

class ArmPlant {
 public:
  virtual ~ArmPlant() = default;
  virtual Vector7d q() const = 0;
  virtual Vector7d dq() const = 0;
  // Advances by dt seconds under joint torques tau (N*m). braked: the pucks are idle (the WAM's
  // motors brake): the joints hold still.
  virtual void step(const Vector7d& tau, bool braked, double dt) = 0;
};

struct RigidArmPlantOptions {
  WamDynamicsOptions dynamics;
  Vector7d friction = (Vector7d() << 1.0, 1.0, 0.5, 0.5, 0.05, 0.05, 0.02).finished();  // N*m*s/rad, viscous
  Vector7d q0 = sim::WamModel::ready_pose();
  double max_substep_s = 0.0005;
};

class RigidArmPlant : public ArmPlant {
 public:
  // Throws std::invalid_argument for negative friction, q0 outside the joint limits or a
  // max_substep_s outside (0, 0.002].
  explicit RigidArmPlant(RigidArmPlantOptions options = {});
  Vector7d q() const override { return q_; }
  Vector7d dq() const override { return dq_; }
  void step(const Vector7d& tau, bool braked, double dt) override;
  const WamDynamics& dynamics() const { return dynamics_; }

 private:
  RigidArmPlantOptions options_;
  WamDynamics dynamics_;
  Vector7d q_, dq_;
};

class CallbackArmPlant : public ArmPlant {
 public:
  // Called on every step with the torques; it updates q and dq itself.
  using Callback = std::function<void(const Vector7d& tau, bool braked, double dt, Vector7d& q, Vector7d& dq)>;
  CallbackArmPlant(Vector7d q0, Callback callback) : q_(q0), dq_(Vector7d::Zero()), callback_(std::move(callback)) {}
  Vector7d q() const override { return q_; }
  Vector7d dq() const override { return dq_; }
  void step(const Vector7d& tau, bool braked, double dt) override { callback_(tau, braked, dt, q_, dq_); }

 private:
  Vector7d q_, dq_;
  Callback callback_;
};

}  // namespace grounded::hal::wam
