// Rigid-body dynamics of the 7-DOF WAM (issue 8), shared by the driver (gravity compensation) and
// the puck emulator's arm (a torque-driven joint model). Link masses, centres of mass and
// principal inertias are sim::WamModel's (libbarrett wam7w.conf, "Sept 2008"), the kinematics its
// standard DH chain. Recursive Newton-Euler (Luh, Walker & Paul 1980) in the base frame; the mass
// matrix column by column from it (Walker & Orin 1982, method 1).
//
// Departures: the hand is a single rigid payload on link 7 (default: the BH8-280's ~1.1 kg with
// its fingers open); reflected motor inertia is a diagonal joint-space armature (the same estimate
// the sim uses, not a measured value). Units: rad, rad/s, rad/s^2, N*m, kg, m. Pure, thread-safe.
#pragma once
#include <Eigen/Core>
#include <array>

#include "sim/robot/wam_model.h"

namespace grounded::hal::wam {

using sim::Vector7d;
using Matrix7d = Eigen::Matrix<double, 7, 7>;

struct Payload {
  double mass = 1.1;                                  // kg: palm 0.51 + fingers (jhu-lcsr URDF)
  Eigen::Vector3d com_in_7 = Eigen::Vector3d(0, 0, 0.06);      // m, frame 7
  Eigen::Vector3d inertia = Eigen::Vector3d(2.5e-3, 2.5e-3, 1.5e-3);  // kg m^2, principal about the COM
};

struct WamDynamicsOptions {
  Payload payload;
  Eigen::Vector3d gravity_in_base = Eigen::Vector3d(0, 0, -9.81);  // m/s^2 (base upright)
  // kg m^2 per joint: rotor inertia x gear ratio^2, the sim's estimate (sim/robot/robot.cc).
  Vector7d armature = (Vector7d() << 0.10, 0.10, 0.05, 0.05, 0.01, 0.01, 0.005).finished();
};

class WamDynamics {
 public:
  // Throws std::invalid_argument for a negative or non-finite payload mass, inertia or armature.
  explicit WamDynamics(WamDynamicsOptions options = {});
  const WamDynamicsOptions& options() const { return options_; }
  // tau = M(q) ddq + C(q, dq) dq + g(q) (with_gravity) including the armature.
  Vector7d inverse_dynamics(const Vector7d& q, const Vector7d& dq, const Vector7d& ddq, bool with_gravity = true) const;
  Vector7d gravity_torques(const Vector7d& q) const;
  Matrix7d mass_matrix(const Vector7d& q) const;
  // ddq = M^-1 (tau - C dq - g).
  Vector7d forward_dynamics(const Vector7d& q, const Vector7d& dq, const Vector7d& tau) const;

 private:
  WamDynamicsOptions options_;
  std::array<double, 7> mass_;
  std::array<Eigen::Vector3d, 7> com_;     // in frame i
  std::array<Eigen::Matrix3d, 7> inertia_; // about the COM, in frame i
};

// Motor <-> joint transmission and puck units (sim-and-wam.md 2.1, 3.3): motor angles
// m = j2mp q, counts = m * CTS / 2 pi; puck torques pt = IPNM (.) (m2jp^T tau), m2jp = j2mp^-1.
struct Transmission {
  Matrix7d j2mp;   // wam7w.conf: -42; [28.25 -16.8155; -28.25 -16.8155]; -18; [9.7 -9.7; 9.7 9.7]; -14.93
  Matrix7d m2jp;
  Vector7d cts;    // encoder counts per motor revolution (4096)
  Vector7d ipnm;   // puck torque units per motor N*m (wiki start-up log; puck 7 assumed = puck 6)

  static Transmission wam7();
  // Recomputes m2jp from j2mp; throws std::invalid_argument if j2mp is singular or cts/ipnm <= 0.
  void validate();
  Vector7d motor_counts(const Vector7d& q) const;         // unrounded
  Vector7d joints_from_counts(const Vector7d& counts) const;
  Vector7d puck_torques(const Vector7d& tau) const;       // unrounded puck units
  Vector7d joint_torques(const Vector7d& puck) const;     // inverse of puck_torques
};

}  // namespace grounded::hal::wam
