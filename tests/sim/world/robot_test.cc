// The simulated WAM and BarrettHand: forward kinematics agrees with the ODE bodies, joint control
// tracks targets without blowing up, limits hold, and the hand holds a block by friction while the
// arm moves it.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/objects/object_spec.h"
#include "sim/robot/robot.h"
#include "sim/world/world.h"

namespace grounded::sim {
namespace {

TEST(WamModel, ZeroPoseIsStraightUpWithLibbarrettLengths) {
  const auto f = WamModel::forward(Vector7d::Zero());
  // Upper arm 0.55, forearm 0.3, tool plate 0.0609: the wrist flange 0.9109 above the shoulder.
  EXPECT_NEAR(f[7].translation().z(), 0.55 + 0.3 + 0.0609, 1e-9);
  EXPECT_NEAR(f[7].translation().head<2>().norm(), 0.0, 1e-9);
  EXPECT_NEAR(f[3].translation().x(), 0.045, 1e-9);  // the elbow offset a3
}

TEST(WamModel, JacobianMatchesFiniteDifferences) {
  Vector7d q;
  q << 0.3, 0.5, -0.2, 1.4, 0.4, 0.6, -0.3;
  const Eigen::Vector3d tool(0, 0, 0.12);
  const auto j = WamModel::jacobian(q, tool);
  for (int i = 0; i < 7; ++i) {
    Vector7d dq = Vector7d::Zero();
    dq[i] = 1e-6;
    const Eigen::Vector3d d = (WamModel::forward(q + dq)[7] * tool - WamModel::forward(q - dq)[7] * tool) / 2e-6;
    EXPECT_LT((d - j.block<3, 1>(0, i)).norm(), 1e-6) << "joint " << i;
  }
}

TEST(WamModel, DampedLeastSquaresReachesAPalmDownPose) {
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.linear() = Arm::palm_down(0.0);
  target.translation() = Eigen::Vector3d(0.5, 0.1, -0.2);  // base frame
  const IkResult r = solve_ik(WamModel::ready_pose(), target, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.12)));
  EXPECT_TRUE(r.converged) << r.position_error << " " << r.orientation_error;
  EXPECT_LT(r.position_error, 1e-3);
}

WorldConfig robot_world(bool assist = false) {
  WorldConfig c;
  c.seed = 3;
  c.grasp_assist = assist;
  return c;
}

TEST(Robot, ForwardKinematicsAgreesWithTheSimulatedPalm) {
  World w(robot_world());
  Arm& arm = w.robot().arm(0);
  w.step_for(0.5);
  const int palm = arm.link_bodies().back();
  const Eigen::Isometry3d fk = arm.palm_pose(), body = w.pose(palm);
  EXPECT_LT((fk.translation() - body.translation()).norm(), 2e-3);
  EXPECT_LT(Eigen::AngleAxisd(fk.rotation().transpose() * body.rotation()).angle(), 5e-3);
}

TEST(Robot, TracksJointTargetsWithoutBlowingUp) {
  World w(robot_world());
  Arm& arm = w.robot().arm(0);
  Vector7d target = WamModel::ready_pose();
  target += (Vector7d() << 0.4, -0.3, 0.5, -0.4, 0.6, 0.3, 0.8).finished();
  arm.set_joint_targets(target);
  double worst_speed = 0;
  for (int k = 0; k < 3000; ++k) {
    w.step();
    worst_speed = std::max(worst_speed, arm.joint_velocities().cwiseAbs().maxCoeff());
  }
  const Vector7d err = arm.joint_positions() - target;
  EXPECT_LT(err.cwiseAbs().maxCoeff(), 0.01) << err.transpose();
  EXPECT_LT(worst_speed, 2.0);  // rate-limited at 1 rad/s plus the servo transient; no blow-up
  EXPECT_LT(arm.joint_velocities().cwiseAbs().maxCoeff(), 0.05);
  // Holding the arm against gravity takes torque at the shoulder, within its limit.
  const Vector7d tau = arm.joint_torques();
  EXPECT_GT(std::abs(tau[1]), 1.0);
  EXPECT_LE(std::abs(tau[1]), WamModel::effort_limits()[1] + 1e-6);
  // 500 Hz proprioception: 3 s -> 1500 samples.
  EXPECT_NEAR(static_cast<double>(w.robot().drain_proprioception().size()), 1500, 1);
}

TEST(Robot, JointLimitsAreEnforced) {
  World w(robot_world());
  Arm& arm = w.robot().arm(0);
  Vector7d target = WamModel::ready_pose();
  target[3] = 10.0;   // elbow far past +3.1
  target[5] = -10.0;  // wrist pitch far past -1.6
  arm.set_joint_targets(target);
  EXPECT_DOUBLE_EQ(arm.joint_targets()[3], WamModel::upper_limits()[3]);
  w.step_for(4.0);
  const Vector7d q = arm.joint_positions();
  EXPECT_LE(q[3], WamModel::upper_limits()[3] + 0.02);
  EXPECT_GE(q[5], WamModel::lower_limits()[5] - 0.02);
  EXPECT_TRUE(q.allFinite());
}

// Grasp the small block from the table, lift it 20 cm and carry it 20 cm sideways.
struct GraspOutcome { double lift = 0, offset = 0; bool assisted = false; };
// ... then shake it and turn the wrist over.
GraspOutcome grasp_and_carry(bool assist) {
  World w(robot_world(assist));
  Arm& arm = w.robot().arm(0);
  const BlockSpec block = find_block(load_shipped_blocks(), "small_block");
  const int blk = w.load_block(block, Placement{0.45, -0.30, 0.0});
  auto go = [&](const Eigen::Vector3d& p, double seconds) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = Arm::palm_down(0.0);
    t.translation() = p;
    arm.move_grasp_to(t);
    w.step_for(seconds);
  };
  const double grasp_z = 0.085;  // grasp point above the table: the open fingertips just clear it
  go(Eigen::Vector3d(0.45, -0.30, 0.25), 2.5);
  go(Eigen::Vector3d(0.45, -0.30, grasp_z), 1.5);
  arm.hand().close();
  w.step_for(1.0);
  const Eigen::Vector3d start = w.pose(blk).translation();
  go(Eigen::Vector3d(0.45, -0.30, grasp_z + 0.20), 2.0);
  go(Eigen::Vector3d(0.45, -0.10, grasp_z + 0.20), 2.0);
  // Shake (shoulder yaw and wrist pitch at 2 Hz) and turn the wrist over.
  arm.set_max_speed(3.0);
  const Vector7d held = arm.joint_targets();
  for (int k = 0; k < 1000; ++k) {
    if (k % 10 == 0) {
      Vector7d q = held;
      const double s = std::sin(2 * M_PI * 2.0 * k * 1e-3);
      q[0] += 0.12 * s;
      q[5] += 0.25 * s;
      arm.set_joint_targets(q);
    }
    w.step();
  }
  Vector7d flipped = held;
  flipped[6] += M_PI / 2;   // twist the wrist
  flipped[5] -= 1.2;        // and pitch it over, fingers sideways
  arm.set_joint_targets(flipped);
  w.step_for(2.0);
  GraspOutcome out;
  const Eigen::Vector3d end = w.pose(blk).translation();
  out.lift = end.z() - start.z();
  out.offset = (end - arm.grasp_pose().translation()).norm();
  out.assisted = arm.hand().grasp_assist_ever_engaged();
  return out;
}

TEST(Robot, HandHoldsTheBlockByFrictionThroughMoveShakeAndFlip) {
  const GraspOutcome g = grasp_and_carry(false);
  EXPECT_FALSE(g.assisted);
  EXPECT_GT(g.lift, 0.10) << "the block was not lifted with the hand";
  EXPECT_LT(g.offset, 0.09) << "the block is not in the hand";  // held near the fingertips
}

}  // namespace
}  // namespace grounded::sim

namespace grounded::sim {
namespace {

// Rim grasp of a bucket: straight-line descent (the hand does not touch the rim on the way),
// close, lift. Friction alone does not hold a 0.3 kg bucket by its 8 mm rim in this model (it
// pivots out of the pinch), so this is the case the grasp assist is for; it must engage.
TEST(Robot, StraightLineDescentAndAssistedRimGraspLiftsABucket) {
  WorldConfig c;
  c.grasp_assist = true;
  World w(c);
  Arm& arm = w.robot().arm(0);
  const ObjectSpec o = find_object(load_shipped_object_set("ch5"), "red_bucket").spec;
  const int obj = w.load_object(o, Placement{0.55, -0.1, 0});
  const double rim_y = -0.1 - (0.5 * o.top.x() - 0.5 * o.wall);
  const double z = o.height + 0.035;  // open fingertips 5 cm below the rim
  Eigen::Isometry3d t(Eigen::Translation3d(0.55, rim_y, z + 0.15));
  t.linear() = Arm::palm_down(-M_PI / 2);  // F3 outside the wall, F1 and F2 inside
  arm.move_grasp_to(t);
  w.step_for(2.5);
  t.translation().z() = z;
  arm.move_grasp_linear(t, 1.5);
  double max_path_error = 0;
  for (int k = 0; k < 2000; ++k) {
    w.step();
    const Eigen::Vector3d g = arm.grasp_pose().translation();
    max_path_error = std::max(max_path_error, (g.head<2>() - Eigen::Vector2d(0.55, rim_y)).norm());
  }
  EXPECT_FALSE(arm.moving_linear());
  EXPECT_LT(max_path_error, 0.01);  // a straight vertical line
  EXPECT_LT((w.pose(obj).translation() - Eigen::Vector3d(0.55, -0.1, 0)).norm(), 0.005);  // untouched
  arm.hand().close();
  w.step_for(1.0);
  EXPECT_TRUE(arm.hand().grasp_assist_engaged());
  t.translation().z() = z + 0.15;
  arm.move_grasp_linear(t, 1.5);
  w.step_for(2.0);
  EXPECT_NEAR(w.pose(obj).translation().z(), 0.15, 0.02);
}

}  // namespace
}  // namespace grounded::sim

namespace grounded::sim {
namespace {

TEST(Robot, TwoArmsOnTheTorsoGiveTwentyEightProprioceptiveValues) {
  WorldConfig c;
  c.arms = 2;
  World w(c);
  ASSERT_EQ(w.robot().arm_count(), 2);
  Vector7d q = WamModel::ready_pose();
  q[0] -= 0.3;
  w.robot().arm(1).set_joint_targets(q);
  w.step_for(1.0);
  EXPECT_LT((w.robot().arm(1).joint_positions() - q).cwiseAbs().maxCoeff(), 0.01);
  EXPECT_LT((w.robot().arm(0).joint_positions() - WamModel::ready_pose()).cwiseAbs().maxCoeff(), 0.01);
  // The left arm is the right arm mirrored across the torso (y = +0.22 vs -0.22).
  EXPECT_NEAR(w.robot().arm(1).world_from_base().translation().y(), 0.22, 1e-12);
  const auto samples = w.robot().drain_proprioception();
  ASSERT_FALSE(samples.empty());
  std::size_t values = 0;
  for (std::size_t a = 0; a < samples.back().q.size(); ++a) values += samples.back().q[a].size() + samples.back().tau[a].size();
  EXPECT_EQ(values, 28u);  // thesis chapter 3: position and torque of 7 joints of 2 arms
}

}  // namespace
}  // namespace grounded::sim

namespace grounded::sim {
namespace {

// Hand::finger_closing compares each inner joint with its angle 100 ms ago. Robot::reset puts the
// fingers back open, and the next trial must not compare with the last one's closed fingers: a
// hand closing on nothing right after a reset is seen closing within that window.
TEST(Robot, FingersClosingAfterAResetAreSeenClosing) {
  World w;
  Hand& hand = w.robot().arm(0).hand();
  hand.close();
  w.step_for(3.0);  // closed on nothing, at the stops
  for (int k = 0; k < 3; ++k) EXPECT_FALSE(hand.finger_closing(k)) << "finger " << k << " at its stop";
  w.robot().reset();
  hand.close();
  w.step_for(0.08);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(hand.finger_closing(k)) << "finger " << k << " closing after the reset";
}

}  // namespace
}  // namespace grounded::sim
