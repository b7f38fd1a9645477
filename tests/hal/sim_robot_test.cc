// The sim binding: the session clock steps the world, sensor data arrives timestamped in the
// HAL's buffers, the HAL's limits hold on the real arm, and the block behaviours do what they say
// (checked from the world's ground truth, here in the test only).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hal/behaviours/block_behaviours.h"
#include "hal/sim/sim_robot.h"
#include "sim/robot/robot.h"
#include "sim/world/experimenter.h"
#include "tests/hal/sim_trial.h"

namespace grounded::hal {
namespace {

using testing_sim::physics_only;

TEST(SimRobot, ClockStepsTheWorldAndSensorsArriveTimestamped) {
  sim::World world;
  SimRobotConfig c = physics_only();
  c.rig.zcam = true;
  c.rig.microphone = true;
  SimRobot robot(world, c);
  EXPECT_EQ(robot.camera(0), nullptr);
  ASSERT_NE(robot.rgbd(), nullptr);
  ASSERT_NE(robot.microphone(), nullptr);
  EXPECT_EQ(robot.rgbd()->rate_hz(), 20.0);
  robot.wait(0.25);
  EXPECT_EQ(robot.now_ns(), 250'000'000);
  EXPECT_EQ(world.step_count(), 250u);
  const std::vector<ProprioSample> p = robot.proprioception().drain();
  ASSERT_EQ(p.size(), 125u);  // 500 Hz
  for (std::size_t i = 1; i < p.size(); ++i) EXPECT_EQ(p[i].time_ns - p[i - 1].time_ns, 2'000'000);
  EXPECT_EQ(p[0].q.size(), 7);
  EXPECT_EQ(p[0].hand.size(), 8);
  EXPECT_TRUE(robot.proprioception().drain().empty());  // drained
  const std::vector<RgbdSample> f = robot.rgbd()->drain();
  ASSERT_EQ(f.size(), 6u);  // frames due at 0, 50, ..., 250 ms (the last step ends at 250 ms)
  for (std::size_t i = 0; i < f.size(); ++i) {
    EXPECT_EQ(f[i].index, i);
    EXPECT_NEAR(f[i].time_ns, static_cast<std::int64_t>(i) * 50'000'000, 1'000'000);
    EXPECT_EQ(f[i].colour.type(), CV_8UC3);
    EXPECT_EQ(f[i].depth.type(), CV_32F);
  }
  std::int64_t next = 0;
  for (const AudioBlock& b : robot.microphone()->drain()) {
    EXPECT_EQ(b.first_index, next);  // contiguous
    EXPECT_EQ(b.time_ns, b.first_index * 1'000'000'000 / 44100);
    next += static_cast<std::int64_t>(b.samples.size());
  }
  EXPECT_NEAR(static_cast<double>(next), 0.25 * 44100, 2 * 44.1 + 1);  // rendered two steps behind
  EXPECT_THROW(robot.wait(-1), std::invalid_argument);
}

// The 7-DOF arm holds one palm-down grasp pose in two configurations, A and B, that the object
// behaviours' moves end in by turns (docs/reproducing.md, the flip). A Cartesian move from a
// posture reaches the pose in that posture's configuration, whatever the arm did before.
TEST(SimRobot, ACartesianMoveFromAPostureEndsInThatPosturesConfiguration) {
  sim::World world;
  SimRobot robot(world, physics_only());
  Eigen::VectorXd a(7), b(7);
  a << -0.80, 0.78, 0.78, 1.87, -0.74, 0.83, -2.72;  // J1 and J3 as the probe's posture A
  b << -0.01, 0.82, -0.66, 1.91, -2.36, -0.68, -1.11;  // and B
  robot.arm().move_joints(a, 1.0);
  robot.wait(5.0);
  ASSERT_TRUE(robot.arm().at_target(0.01));
  const Eigen::Isometry3d target = robot.arm().grasp_pose();
  for (const Eigen::VectorXd* posture : {&b, &a}) {
    robot.arm().move_cartesian(target, 1.0, *posture);
    robot.wait(6.0);
    const Eigen::VectorXd q = robot.arm().joint_state().q;
    EXPECT_LT((q - *posture).norm(), (q - (posture == &a ? b : a)).norm()) << "ended nearer the other posture";
    EXPECT_NEAR(q[0], (*posture)[0], 0.3);
    EXPECT_LT((robot.arm().grasp_pose().translation() - target.translation()).norm(), 0.01);
    EXPECT_GT((robot.arm().grasp_pose().linear().col(2)).dot(target.linear().col(2)), std::cos(0.05));
  }
  // Without a posture the IK starts from where the arm is going: it stays in A.
  robot.arm().move_cartesian(target, 1.0);
  robot.wait(1.0);
  EXPECT_NEAR(robot.arm().joint_state().q[0], a[0], 0.05);
}

TEST(SimRobot, OutOfLimitCommandsAreRefusedAndTheArmStaysPut) {
  sim::World world;
  SimRobot robot(world, physics_only());
  const Eigen::VectorXd ready = robot.arm().joint_state().q;
  Eigen::VectorXd q = ready;
  q[3] = 3.5;  // J4 upper limit 3.1
  try {
    robot.arm().move_joints(q);
    ADD_FAILURE() << "not refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("joint 4 (j4) position 3.5 rad outside"), std::string::npos) << e.what();
  }
  EXPECT_THROW(robot.arm().move_joints(ready, 3.5), std::invalid_argument);  // faster than 3 rad/s
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(2.0, 0.0, 0.3);  // 2 m out: beyond the WAM's reach
  far.linear() = palm_down(0);
  try {
    robot.arm().move_cartesian(far);
    ADD_FAILURE() << "not refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("target (2, 0, 0.3) m is unreachable"), std::string::npos) << e.what();
  }
  EXPECT_THROW(robot.arm().command_torques(Eigen::VectorXd::Constant(7, 70.0)), std::invalid_argument);
  EXPECT_THROW(robot.arm().command_torques(Eigen::VectorXd::Zero(7)), std::logic_error);  // no torque mode
  robot.wait(0.3);
  EXPECT_LT((robot.arm().joint_state().q - ready).cwiseAbs().maxCoeff(), 0.01);
  // An in-limit joint move is carried out.
  q = ready;
  q[0] -= 0.3;
  robot.arm().move_joints(q, 1.0);
  EXPECT_TRUE(robot.wait_until_arrived(2.0));
  EXPECT_LT((robot.arm().joint_state().q - q).cwiseAbs().maxCoeff(), 0.01);
}

}  // namespace
}  // namespace grounded::hal
