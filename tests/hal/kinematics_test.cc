// hal::kinematics on Orocos KDL (issue 6): its forward kinematics is sim::WamModel's, its IK
// round-trips random reachable poses inside the joint limits, stays near the seed (as the sim's
// damped least squares does on the behaviours' targets), refuses targets outside the workspace or
// reachable only outside the limits, and gives the same bits whatever was solved before. Then the
// same refusals through both bindings, worded by hal::Arm with the target.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "hal/interfaces/arm.h"
#include "hal/kinematics/wam_kinematics.h"
#include "hal/sim/sim_robot.h"
#include "hal/wam/wam_robot.h"
#include "sim/robot/wam_model.h"

namespace grounded::hal::kinematics {
namespace {

using sim::Vector7d;
using sim::WamModel;

const Eigen::Isometry3d kGraspTool(Eigen::Translation3d(0, 0, 0.12));
// The sim's right-arm mount (sim::Robot, WamRobotConfig::world_from_base).
const Eigen::Isometry3d kWorldFromBase(Eigen::Translation3d(0.0, -0.22, 0.40));

double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

Vector7d random_inside_limits(std::mt19937_64& rng) {
  Vector7d q;
  for (int i = 0; i < 7; ++i)
    q[i] = WamModel::lower_limits()[i] + (WamModel::upper_limits()[i] - WamModel::lower_limits()[i]) * unit(rng);
  return q;
}

bool inside_limits(const Eigen::VectorXd& q) {
  return (q.array() >= WamModel::lower_limits().array()).all() && (q.array() <= WamModel::upper_limits().array()).all();
}

double rotation_angle(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

// A behaviours' target: the grasp point palm down at world (x, y, z), in the base frame.
Eigen::Isometry3d base_target(double x, double y, double z, double yaw) {
  return kWorldFromBase.inverse() * palm_down_at({x, y, z}, yaw);
}

TEST(Kinematics, KdlForwardIsWamModelsForward) {
  // The grasp tool and a tool with a rotation and an off-axis offset (the chain's last segment).
  Eigen::Isometry3d odd = Eigen::Translation3d(0.03, -0.02, 0.15) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  std::mt19937_64 rng(11);
  for (const Eigen::Isometry3d& tool : {kGraspTool, odd}) {
    const ChainKinematics kin = wam_kinematics(tool);
    double worst = 0;
    for (int k = 0; k < 2000; ++k) {
      Vector7d q;  // the whole circle, not only the limits: FK has no limits
      for (int i = 0; i < 7; ++i) q[i] = (2 * unit(rng) - 1) * M_PI;
      const Eigen::Matrix4d kdl = kin.forward(q).matrix();
      const Eigen::Matrix4d model = (WamModel::forward(q)[7] * tool).matrix();
      worst = std::max(worst, (kdl - model).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(worst, 1e-9);
    std::printf("KDL vs WamModel FK: largest element difference %.2e over 2000 joint vectors\n", worst);
  }
  EXPECT_THROW(wam_kinematics(kGraspTool).forward(Eigen::VectorXd::Zero(6)), std::invalid_argument);
}

struct RoundTrip {
  int n = 0, reached = 0, exact = 0;  // reached: within the accept tolerances; exact: within IkOptions' exact_*
  double worst_position = 0, worst_orientation = 0;
  double moved = 0, needed = 0;  // summed |q - seed| of the solutions and of the poses' own joints
};

RoundTrip round_trip(const ChainKinematics& kin, int n, double seed_spread, bool seed_at_ready) {
  std::mt19937_64 rng(seed_at_ready ? 23 : 29);
  RoundTrip r;
  for (int k = 0; k < n; ++k) {
    const Vector7d q = random_inside_limits(rng);
    Vector7d seed = WamModel::ready_pose();
    if (!seed_at_ready) {
      for (int i = 0; i < 7; ++i) seed[i] = q[i] + seed_spread * (2 * unit(rng) - 1);
      seed = WamModel::clamp(seed);
    }
    const Eigen::Isometry3d target = WamModel::forward(q)[7] * kGraspTool;
    const IkSolution s = kin.inverse(target, seed);
    ++r.n;
    EXPECT_TRUE(inside_limits(s.q)) << "pose " << k;
    if (!s.reached) continue;
    ++r.reached;
    // Measured with the sim's own FK, not KDL's.
    const Eigen::Isometry3d at = WamModel::forward(s.q)[7] * kGraspTool;
    const double position = (at.translation() - target.translation()).norm(), orientation = rotation_angle(at, target);
    EXPECT_LE(position, kin.options().accept_position);
    EXPECT_LE(orientation, kin.options().accept_orientation);
    if (position > kin.options().exact_position || orientation > kin.options().exact_orientation) continue;
    ++r.exact;
    r.worst_position = std::max(r.worst_position, position);
    r.worst_orientation = std::max(r.worst_orientation, orientation);
    r.moved += (s.q - seed).norm();
    r.needed += (q - seed).norm();
  }
  return r;
}

TEST(Kinematics, RoundTripsRandomReachablePosesInsideTheLimits) {
  const ChainKinematics kin = wam_kinematics(kGraspTool);
  // Seeds near the pose's joints (a behaviour's next target from its current joints), and every
  // pose from the ready pose (the whole workspace from one seed).
  const RoundTrip near = round_trip(kin, 400, 0.3, false);
  const RoundTrip far = round_trip(kin, 400, 0, true);
  for (const auto& [name, r] : {std::pair{"seed within 0.3 rad", near}, std::pair{"seed at the ready pose", far}})
    std::printf("IK round trip (%s): %d/%d exact (%.1f%%), %d more within 5 mm / 0.05 rad; worst error of the exact: "
                "%.2e m, %.2e rad; mean |q - seed| %.3f rad vs %.3f rad to the pose's own joints\n",
                name, r.exact, r.n, 100.0 * r.exact / r.n, r.reached - r.exact, r.worst_position, r.worst_orientation,
                r.moved / std::max(1, r.reached), r.needed / std::max(1, r.reached));
  EXPECT_GE(near.exact, 396);  // >= 99 %
  EXPECT_GE(far.exact, 388);   // >= 97 %
  EXPECT_GE(far.reached, 396);
  // Near the seed, the solution is no farther from it than the joints the pose was made from:
  // the redundancy is resolved towards the seed, not to an arbitrary elbow configuration.
  EXPECT_LE(near.moved, near.needed * 1.05);
}

TEST(Kinematics, StaysAsNearTheSeedAsTheSimsDampedLeastSquaresOnBehaviourTargets) {
  const ChainKinematics kin = wam_kinematics(kGraspTool);
  struct Target { const char* name; Eigen::Isometry3d pose; };
  // The behaviours' targets with their default options at the sim's marks (block (0.45, -0.35),
  // object (0.55, -0.10)), each sequence from the ready pose, each target seeded by the last one.
  const std::vector<std::vector<Target>> sequences = {
      {{"block approach", base_target(0.45, -0.35, 0.25, M_PI / 2)},
       {"block grasp", base_target(0.45, -0.35, 0.085, M_PI / 2)},
       {"block lift", base_target(0.45, -0.35, 0.30, M_PI / 2)},
       {"rise to drop height", base_target(0.45, -0.35, 0.42, M_PI / 2)},
       {"drop point far left", base_target(0.75, 0.10, 0.42, M_PI / 2)},
       {"drop point near right", base_target(0.35, -0.30, 0.42, M_PI / 2)},
       {"drop point centre", base_target(0.55, -0.10, 0.42, M_PI / 2)}},
      {{"object approach", base_target(0.55, -0.215, 0.40, -M_PI / 2)},
       {"object grasp", base_target(0.55, -0.215, 0.25, -M_PI / 2)},
       {"object lift", base_target(0.55, -0.215, 0.40, -M_PI / 2)},
       {"move right", base_target(0.55, -0.415, 0.40, -M_PI / 2)}},
      {{"push start", base_target(0.75, -0.10, 0.35, M_PI / 2)},
       {"push down", base_target(0.75, -0.10, 0.10, M_PI / 2)},
       {"push toward self", base_target(0.62, -0.10, 0.10, M_PI / 2)},
       {"push right start", base_target(0.55, 0.10, 0.35, 0)},
       {"push right down", base_target(0.55, 0.10, 0.10, 0)},
       {"push right", base_target(0.55, -0.03, 0.10, 0)}},
  };
  double worst_difference = 0;
  for (const auto& sequence : sequences) {
    Vector7d q_kdl = WamModel::ready_pose(), q_dls = q_kdl;
    for (const Target& t : sequence) {
      const IkSolution s = kin.inverse(t.pose, q_kdl);
      const sim::IkResult d = sim::solve_ik(q_dls, t.pose, kGraspTool);
      ASSERT_TRUE(s.reached) << t.name;
      ASSERT_TRUE(d.converged) << t.name;
      EXPECT_EQ(s.stage, 1) << t.name << ": the LMA answer from the seed is inside the limits";
      const double moved_kdl = (s.q - q_kdl).norm(), moved_dls = (d.q - q_dls).norm();
      EXPECT_LE(moved_kdl, 1.05 * moved_dls + 0.01) << t.name;
      const double difference = (s.q - d.q).cwiseAbs().maxCoeff();
      worst_difference = std::max(worst_difference, difference);
      std::printf("%-22s |dq| KDL %.3f DLS %.3f rad, largest joint difference %.3f rad\n", t.name, moved_kdl, moved_dls,
                  difference);
      q_kdl = s.q;
      q_dls = d.q;
    }
  }
  EXPECT_LT(worst_difference, 0.25);  // the same elbow configuration, not another branch
}

// The wrist centre's distance from the shoulder depends on J4 alone (WamModel's frames 0 and 5):
// folding the elbow past its 3.1 rad limit brings the wrist nearer than any in-limit J4 can.
Vector7d folded_past_the_limit(double* margin) {
  double nearest_inside = 1e9;
  for (double q4 = WamModel::lower_limits()[3]; q4 <= WamModel::upper_limits()[3]; q4 += 1e-3) {
    Vector7d q = Vector7d::Zero();
    q[3] = q4;
    nearest_inside = std::min(nearest_inside, WamModel::forward(q)[5].translation().norm());
  }
  Vector7d q = WamModel::ready_pose();
  q[3] = 3.4;
  *margin = nearest_inside - WamModel::forward(q)[5].translation().norm();
  return q;
}

TEST(Kinematics, RefusesTargetsOutsideTheWorkspaceOrReachableOnlyOutsideTheLimits) {
  const ChainKinematics kin = wam_kinematics(kGraspTool);
  const Vector7d seed = WamModel::ready_pose();
  // 2 m out: beyond the reach bound, refused before iterating.
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(2.0, 0, 0);
  EXPECT_GT(far.translation().norm(), kin.reach());
  IkSolution s = kin.inverse(far, seed);
  EXPECT_FALSE(s.reached);
  EXPECT_EQ(s.stage, 0);
  // Just out of reach (inside the bound, so the solvers run): straight up 1.1 m from the shoulder.
  Eigen::Isometry3d up = Eigen::Isometry3d::Identity();
  up.translation() = Eigen::Vector3d(0, 0, 1.06);
  s = kin.inverse(up, seed);
  EXPECT_FALSE(s.reached) << "position error " << s.position_error;
  EXPECT_TRUE(inside_limits(s.q));
  // Reachable with J4 at 3.4 rad only.
  double margin = 0;
  const Vector7d folded = folded_past_the_limit(&margin);
  ASSERT_GT(margin, 0.02);  // the premise: 2 cm nearer than any in-limit elbow
  s = kin.inverse(WamModel::forward(folded)[7] * kGraspTool, seed);
  EXPECT_FALSE(s.reached) << "position error " << s.position_error;
  EXPECT_TRUE(inside_limits(s.q));
  EXPECT_GT(s.position_error, 0.01);
  // ...and reached once the limit allows it.
  Eigen::VectorXd upper = WamModel::upper_limits();
  upper[3] = 3.5;
  const ChainKinematics wider = wam_kinematics(kGraspTool, WamModel::lower_limits(), upper);
  EXPECT_TRUE(wider.inverse(WamModel::forward(folded)[7] * kGraspTool, seed).reached);
}

TEST(Kinematics, SameBitsWhateverWasSolvedBefore) {
  std::mt19937_64 rng(31);
  std::vector<Eigen::Isometry3d> targets;
  for (int k = 0; k < 40; ++k) targets.push_back(WamModel::forward(random_inside_limits(rng))[7] * kGraspTool);
  double margin = 0;
  targets.push_back(WamModel::forward(folded_past_the_limit(&margin))[7] * kGraspTool);  // every stage runs
  const Vector7d seed = WamModel::ready_pose();
  const ChainKinematics a = wam_kinematics(kGraspTool);
  std::vector<Eigen::VectorXd> first;
  for (const auto& t : targets) first.push_back(a.inverse(t, seed).q);
  // Another instance, the targets in reverse order, each solved twice.
  const ChainKinematics b = wam_kinematics(kGraspTool);
  for (std::size_t k = targets.size(); k-- > 0;) {
    const Eigen::VectorXd q1 = b.inverse(targets[k], seed).q;
    const Eigen::VectorXd q2 = b.inverse(targets[k], seed).q;
    EXPECT_TRUE(q1 == first[k] && q2 == first[k]) << "target " << k;
  }
}

TEST(Kinematics, RejectsInconsistentChainsAndSeeds) {
  const std::vector<DhLink> links = wam_dh_links();
  Eigen::VectorXd lo = WamModel::lower_limits(), hi = WamModel::upper_limits();
  EXPECT_THROW(ChainKinematics({}, kGraspTool, Eigen::VectorXd(), Eigen::VectorXd()), std::invalid_argument);
  EXPECT_THROW(ChainKinematics(links, kGraspTool, lo.head(6), hi), std::invalid_argument);
  Eigen::VectorXd swapped = hi;
  swapped[2] = lo[2] - 1;
  try {
    ChainKinematics(links, kGraspTool, lo, swapped);
    ADD_FAILURE() << "not refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("joint 3 limits"), std::string::npos) << e.what();
  }
  IkOptions o;
  o.accept_position = 1e-9;  // below exact_position
  EXPECT_THROW(ChainKinematics(links, kGraspTool, lo, hi, o), std::invalid_argument);
  const ChainKinematics kin(links, kGraspTool, lo, hi);
  EXPECT_THROW(kin.inverse(kGraspTool, Eigen::VectorXd::Zero(6)), std::invalid_argument);
  EXPECT_THROW(kin.inverse(kGraspTool, Eigen::VectorXd::Constant(7, NAN)), std::invalid_argument);
}

// Both bindings: the refusal comes from hal::Arm, naming the target.
void expect_refused_naming_the_target(Arm& arm, const Eigen::Isometry3d& world_target) {
  const Eigen::Vector3d p = world_target.translation();
  char expected[96];
  std::snprintf(expected, sizeof expected, "target (%g, %g, %g) m is unreachable", p.x(), p.y(), p.z());
  for (int linear = 0; linear < 2; ++linear) {
    try {
      if (linear)
        arm.move_linear(world_target, 2.0);
      else
        arm.move_cartesian(world_target);
      ADD_FAILURE() << "not refused";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what() << " / " << expected;
    }
  }
}

TEST(Kinematics, BindingsRefuseTargetsReachableOnlyOutsideTheLimits) {
  double margin = 0;
  const Eigen::Isometry3d folded = kWorldFromBase * WamModel::forward(folded_past_the_limit(&margin))[7] * kGraspTool;
  sim::World world;
  SimRobotConfig config;
  config.rig.zcam = config.rig.head_cameras = config.rig.microphone = false;
  SimRobot sim_robot(world, config);
  expect_refused_naming_the_target(sim_robot.arm(), folded);
  std::unique_ptr<Robot> wam_robot = wam::make_wam_robot("emulated");
  expect_refused_naming_the_target(wam_robot->arm(), folded);
  // A behaviour's target is taken, and the arm gets there.
  const Eigen::Isometry3d approach = palm_down_at({0.45, -0.35, 0.25}, M_PI / 2);
  for (Robot* robot : {static_cast<Robot*>(&sim_robot), wam_robot.get()}) {
    robot->arm().move_cartesian(approach);
    ASSERT_TRUE(robot->wait_until_arrived(5.0));
    EXPECT_LT((robot->arm().grasp_pose().translation() - approach.translation()).norm(), 0.01);
  }
}

}  // namespace
}  // namespace grounded::hal::kinematics
