// Kinematic and inertial model of the 7-DOF Barrett WAM (issue 5), from libbarrett's
// config/wam7w.conf (DH parameters, link masses, centres of mass and inertias "from inertial
// specifications Sept 2008") and the joint limits of the WAM Arm User's Manual D1001, Table 6
// (the numbers are facts; no libbarrett code is used). See shared/reference/sim-and-wam.md 2.1.
//
// Convention: standard DH, T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i); joint i turns about
// z_{i-1}; link i is rigid with frame i. Departure: the inertia tensors' off-diagonal terms of the
// conf file are dropped (principal axes taken along the link frame).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

namespace grounded::sim {

using Vector7d = Eigen::Matrix<double, 7, 1>;

struct DhRow { double alpha, a, d; };

struct WamModel {
  static constexpr int kJoints = 7;
  static const std::array<DhRow, 7>& dh();
  static const Vector7d& lower_limits();   // rad, D1001 Table 6
  static const Vector7d& upper_limits();
  static const Vector7d& effort_limits();  // N*m, continuous (jhu-lcsr URDF effort)
  static const std::array<double, 7>& link_mass();
  static const std::array<Eigen::Vector3d, 7>& link_com();      // in frame i
  static const std::array<Eigen::Vector3d, 7>& link_inertia();  // principal, about the COM
  static Vector7d ready_pose();  // elbow bent, hand over the table, palm down

  // Frames 0..7 in the base frame: frames[0] = identity, frames[i] = T_1 ... T_i.
  static std::array<Eigen::Isometry3d, 8> forward(const Vector7d& q);
  // Geometric Jacobian (6 x 7: linear over angular) of a point rigid with frame 7, in the base frame.
  static Eigen::Matrix<double, 6, 7> jacobian(const Vector7d& q, const Eigen::Vector3d& point_in_7);
  static Vector7d clamp(const Vector7d& q);
};

// Damped-least-squares inverse kinematics (Wampler 1986; Buss 2004 "Introduction to inverse
// kinematics with Jacobian transpose, pseudoinverse and damped least squares methods"):
// dq = J^T (J J^T + lambda^2 I)^-1 e, iterated from q0, joints clamped to their limits after each
// iteration. The pose error e stacks position and orientation (angle-axis) errors of a tool frame
// rigid with frame 7. Deterministic; no allocation beyond Eigen fixed-size types.
struct IkOptions {
  double lambda = 0.05;          // damping (m): larger = smoother, less exact near singularities
  int max_iterations = 300;
  double position_tolerance = 1e-4;  // m
  double orientation_tolerance = 1e-3;  // rad
  double orientation_weight = 0.3;  // m per rad in the stacked error
};
struct IkResult {
  Vector7d q;
  bool converged = false;
  double position_error = 0, orientation_error = 0;
};
IkResult solve_ik(const Vector7d& q0, const Eigen::Isometry3d& base_from_tool_target,
                  const Eigen::Isometry3d& frame7_from_tool, const IkOptions& options = {});

}  // namespace grounded::sim
