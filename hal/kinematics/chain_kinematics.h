// Forward and inverse kinematics of a serial arm of revolute joints given by standard DH rows and a
// tool frame, with joint position limits, on the Orocos Kinematics and Dynamics Library (KDL,
// Debian liborocos-kdl-dev) — issue 6, "inverse kinematics with a well-kept library".
//
// IK resolves a redundant arm's self-motion by staying near the seed (the caller's current joint
// target), so that successive Cartesian moves of a behaviour do not jump between elbow
// configurations:
//   1. KDL::ChainIkSolverPos_LMA (Levenberg–Marquardt with adaptive damping; Nocedal & Wright,
//      "Numerical Optimization", 1999) from the seed clamped into the limits. Each step is a damped
//      least-squares step, the smallest joint change that reduces the weighted pose error, so the
//      answer is the solution the seed slides to. It ignores joint limits: an answer inside them
//      is taken as it is.
//   2. Otherwise KDL::ChainIkSolverPos_NR_JL (Newton–Raphson whose joints are clamped to the
//      limits after every step, with KDL's SVD velocity solver ChainIkSolverVel_wdls), continued
//      from the seed's own tool pose to the target along a straight line (slerp for the
//      rotation) in steps of at most continuation_position / continuation_orientation, each
//      waypoint solved from the last answer. Small steps keep Newton's corrections small, so a
//      joint that meets its limit is held there while the others make up for it, and the arm
//      moves no further from the seed than the motion needs (NR_JL straight to a distant target
//      takes undamped full steps and, clamped, often stalls or lands far away).
//   3. Otherwise `restarts` seeds spread uniformly inside the limits from a fixed counter-based
//      generator (restart k draws the same joints on every call), each LMA, then NR_JL from its
//      clamped answer and from the restart seed;
//      of the exact solutions found, the one nearest the seed (Euclidean, joint space) wins.
// A solution is exact within exact_position / exact_orientation. Without one, the best in-limit
// pose found (least weighted error) is returned, reached only if within accept_position /
// accept_orientation. Targets beyond a reach bound (the sum of the links' lengths from joint 1 to
// the wrist, plus the tool) are refused before any iteration.
//
// Deterministic: the same target, seed and options give the same bits on every call, whatever was
// solved before (KDL's solvers keep no state between calls that changes their answer). Units:
// metres, radians; poses in the chain's base frame. Not thread-safe (the KDL solvers are reused
// scratch space); one instance per arm.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <vector>

namespace grounded::hal::kinematics {

// One revolute joint in standard DH form: T_i = Rz(q_i) Tz(d) Tx(a) Rx(alpha).
struct DhLink { double alpha, a, d; };

struct IkOptions {
  // Task-space weights (KDL LMA's L): position in m, orientation scaled by this many m per rad
  // (as sim::IkOptions::orientation_weight), so a radian counts like 0.3 m of position error.
  double orientation_weight = 0.3;
  int lma_max_iterations = 150;    // LMA converges in ~10-20 where it converges at all; restarts do better
  double lma_eps = 1e-10;          // LMA stops below this weighted error (KDL's _eps)
  int nr_max_iterations = 200;     // NR_JL iterations per try
  double nr_eps = 1e-9;            // NR_JL stops when every twist component is below this
  double continuation_position = 0.05;    // m per stage-2 waypoint
  double continuation_orientation = 0.2;  // rad per stage-2 waypoint
  int continuation_iterations = 10;       // NR_JL iterations per waypoint (it need not be exact there)
  double continuation_eps = 1e-5;
  double exact_position = 1e-6;    // m: a solution within this (and exact_orientation) ends the search
  // rad. Not tighter: KDL's rotation difference (Rotation::GetRotAngle, KDL::epsilon = 1e-6)
  // reads angles below about 1e-6 rad as zero, so its solvers stop up to there.
  double exact_orientation = 1e-5;
  double accept_position = 0.005;  // m: an inexact best pose still counts as reaching the target
  double accept_orientation = 0.05;  // rad
  int restarts = 8;                // stage 3 seeds
  std::uint64_t restart_seed = 0x6b646c2d696b0001ULL;  // the restart generator's fixed seed
};

struct IkSolution {
  Eigen::VectorXd q;                // inside the limits (the clamped seed when nothing better was found)
  double position_error = 0;        // m, |p_target - p(q)|
  double orientation_error = 0;     // rad, angle of R_target^T R(q)
  bool reached = false;             // within accept_position and accept_orientation
  int stage = 0;                    // 1, 2 or 3 as in the header comment; 0: the clamped seed itself
                                    // (beyond the reach bound, or nothing nearer the target found)
};

class ChainKinematics {
 public:
  // Throws std::invalid_argument on no links, limits of another size, lower > upper, a
  // non-finite number, or inconsistent tolerances.
  ChainKinematics(const std::vector<DhLink>& links, const Eigen::Isometry3d& last_from_tool,
                  const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, IkOptions options = {});
  ~ChainKinematics();
  ChainKinematics(ChainKinematics&&) noexcept;
  ChainKinematics& operator=(ChainKinematics&&) noexcept;

  int dof() const;
  const Eigen::VectorXd& lower() const;
  const Eigen::VectorXd& upper() const;
  const IkOptions& options() const;
  // An upper bound on the distance from the base origin to the tool point, over all joints.
  double reach() const;

  // The tool in the base frame at joints q (KDL::ChainFkSolverPos_recursive). Throws
  // std::invalid_argument if q has the wrong size.
  Eigen::Isometry3d forward(const Eigen::VectorXd& q) const;
  // Joints inside the limits whose tool is at `base_from_tool`, near `seed` (see the header
  // comment). Throws std::invalid_argument if seed has the wrong size or is not finite.
  IkSolution inverse(const Eigen::Isometry3d& base_from_tool, const Eigen::VectorXd& seed) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace grounded::hal::kinematics
