// The wam binding as a hal::Robot: behaviours run through driver -> virtual bus -> puck emulator,
// and end where the same behaviour ends on the sim binding, within stated tolerances.
#include <gtest/gtest.h>

#include <cstring>

#include "hal/behaviours/object_behaviours.h"
#include "hal/sim/sim_robot.h"
#include "hal/wam/socket_can_bus.h"
#include "hal/wam/wam_robot.h"
#include "tests/hal/wam/rig.h"

namespace grounded::hal::wam {
namespace {

using testing::Rig;

TEST(WamRobot, FactoryMakesAnActiveEmulatedWam) {
  std::unique_ptr<Robot> robot = make_wam_robot("emulated");
  EXPECT_EQ(robot->rgbd(), nullptr);
  EXPECT_EQ(robot->camera(0), nullptr);
  EXPECT_EQ(robot->microphone(), nullptr);
  EXPECT_LT(robot->now_ns(), 100'000'000);  // the clock starts when start-up is done
  const JointState s0 = robot->arm().joint_state();
  EXPECT_LT((s0.q - sim::WamModel::ready_pose()).cwiseAbs().maxCoeff(), 1e-3);
  robot->wait(1.0);
  EXPECT_LT((robot->arm().joint_state().q - s0.q).cwiseAbs().maxCoeff(), 0.005);  // holds
  const auto samples = robot->proprioception().drain();
  EXPECT_GE(samples.size(), 500u);  // 500 Hz
  EXPECT_EQ(samples.back().hand.size(), 8);
}

TEST(WamRobot, FactoryRejectsBadSpecsClearly) {
  EXPECT_THROW(make_wam_robot(""), std::invalid_argument);
  try {
    make_wam_robot("can0");
    GTEST_SKIP() << "a WAM answered on can0";
  } catch (const CanBusError& e) {
    EXPECT_NE(std::string(e.what()).find("'can0'"), std::string::npos) << e.what();
  }
}

TEST(WamRobot, HalJointMoveAndLimitsThroughTheBus) {
  std::unique_ptr<Robot> robot = make_wam_robot("emulated");
  Eigen::VectorXd q = sim::WamModel::ready_pose();
  q[0] += 0.3;
  q[3] -= 0.4;
  robot->arm().move_joints(q, 0.8);
  ASSERT_TRUE(robot->wait_until_arrived(4.0));
  EXPECT_LT((robot->arm().joint_state().q - q).cwiseAbs().maxCoeff(), 0.01);
  // The HAL refuses before anything reaches the binding.
  Eigen::VectorXd bad = q;
  bad[3] = 3.5;
  EXPECT_THROW(robot->arm().move_joints(bad, 1.0), std::invalid_argument);
  EXPECT_THROW(robot->arm().command_torques(Eigen::VectorXd::Constant(7, 100.0)), std::invalid_argument);
  robot->wait(0.1);  // still running: refused commands are not faults
}

TEST(WamRobot, HandGraspThroughTheHal) {
  std::unique_ptr<Robot> robot = make_wam_robot("emulated");
  robot->hand().close();
  robot->wait(2.0);
  EXPECT_TRUE(robot->hand().settled());
  EXPECT_FALSE(robot->hand().grasp_succeeded());  // nothing between the fingers: closed to the limit
  EXPECT_NEAR(robot->hand().joint_positions()[2], 140.0 * M_PI / 180, 1e-3);
  robot->hand().open();
  robot->wait(0.004);
  EXPECT_FALSE(robot->hand().settled());
  robot->wait(2.0);
  EXPECT_TRUE(robot->hand().settled());
  EXPECT_THROW(robot->hand().grasp(500.0), std::invalid_argument);

  Rig rig(PuckEmulatorOptions{.object_at_inner_rad = {1.0, 1.1, 1.2}});
  WamRobot wam(rig.bus);
  rig.emulator->shift_activate();
  ASSERT_TRUE(wam.wait_for_activation(0.1));
  wam.hand().grasp(10.0);
  wam.wait(2.0);
  EXPECT_TRUE(wam.hand().grasp_succeeded());
}

// hal::move_right (20 cm to the right in 3 s, thesis ch5) from the ready pose, on both bindings.
Eigen::Vector3d move_right_on(Robot& robot, Eigen::Vector3d& start) {
  start = robot.arm().grasp_pose().translation();
  move_right(robot);
  robot.wait(0.5);  // settle
  return robot.arm().grasp_pose().translation();
}

TEST(WamRobot, MoveRightMatchesTheSimBinding) {
  std::unique_ptr<Robot> wam = make_wam_robot("emulated");
  Eigen::Vector3d wam_start, sim_start;
  const Eigen::Vector3d wam_end = move_right_on(*wam, wam_start);

  sim::World world;
  SimRobotConfig c;
  c.rig.zcam = c.rig.head_cameras = c.rig.microphone = false;
  SimRobot sim_robot(world, c);
  const Eigen::Vector3d sim_end = move_right_on(sim_robot, sim_start);

  // Same start (both at the ready pose, same mount), the target 20 cm to the right.
  EXPECT_LT((wam_start - sim_start).norm(), 0.002);
  const Eigen::Vector3d target = wam_start - Eigen::Vector3d(0, 0.20, 0);
  // Stated tolerances: the WAM binding ends within 5 mm of the target and within 1 cm of the sim.
  EXPECT_LT((wam_end - target).norm(), 0.005) << wam_end.transpose() << " vs " << target.transpose();
  EXPECT_LT((wam_end - sim_end).norm(), 0.01) << wam_end.transpose() << " vs sim " << sim_end.transpose();
  std::printf("move_right end: wam %.4f %.4f %.4f, sim %.4f %.4f %.4f, target %.4f %.4f %.4f\n", wam_end.x(), wam_end.y(),
              wam_end.z(), sim_end.x(), sim_end.y(), sim_end.z(), target.x(), target.y(), target.z());
}

TEST(WamRobot, ADriverFaultStopsTheSessionWithAClearError) {
  Rig rig;
  WamRobot wam(rig.bus);
  rig.emulator->shift_activate();
  ASSERT_TRUE(wam.wait_for_activation(0.1));
  rig.emulator->press_estop();
  try {
    wam.wait(0.5);
    ADD_FAILURE() << "no fault";
  } catch (const WamFault& e) {
    EXPECT_NE(std::string(e.what()).find("E-STOP"), std::string::npos) << e.what();
  }
  EXPECT_THROW(wam.arm().move_joints(sim::WamModel::ready_pose(), 1.0), WamFault);
  rig.expect_commanded_safe();
}

}  // namespace
}  // namespace grounded::hal::wam

namespace grounded::hal::wam {
namespace {

// Same calls, same bits: the emulated stack has no randomness and no wall clock.
TEST(WamRobot, EmulatedRunsAreBitIdentical) {
  auto run = [] {
    std::unique_ptr<Robot> robot = make_wam_robot("emulated");
    move_right(*robot);
    robot->hand().close();
    robot->wait(0.5);
    std::vector<double> out;
    for (const ProprioSample& s : robot->proprioception().drain())
      for (int i = 0; i < 7; ++i) out.insert(out.end(), {s.q[i], s.dq[i], s.tau[i]});
    return out;
  };
  const std::vector<double> a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
}

}  // namespace
}  // namespace grounded::hal::wam

namespace grounded::hal::wam {
namespace {

// Peak-to-peak of joints 1 and 6 over the proprioception of a behaviour.
Eigen::Vector2d swing(Robot& robot) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = -lo;
  for (const ProprioSample& s : robot.proprioception().drain()) {
    const Eigen::Vector2d v(s.q[0], s.q[5]);
    lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  }
  return hi - lo;
}

// The shake (2 Hz, J1 +-0.12 rad, J6 +-0.20 rad, a target every 10 ms) swings the joints as far on
// the wam binding as on the sim's: within 10 % of the sim's peak-to-peak.
TEST(WamRobot, ShakeSwingsAsOnTheSimBinding) {
  std::unique_ptr<Robot> wam = make_wam_robot("emulated");
  wam->proprioception().drain();
  shake(*wam);
  const Eigen::Vector2d w = swing(*wam);

  sim::World world;
  SimRobotConfig c;
  c.rig.zcam = c.rig.head_cameras = c.rig.microphone = false;
  SimRobot sim_robot(world, c);
  sim_robot.proprioception().drain();
  shake(sim_robot);
  const Eigen::Vector2d s = swing(sim_robot);
  std::printf("shake peak-to-peak J1, J6: wam %.3f %.3f, sim %.3f %.3f rad\n", w[0], w[1], s[0], s[1]);
  EXPECT_NEAR(w[0], s[0], 0.1 * s[0]);
  EXPECT_NEAR(w[1], s[1], 0.1 * s[1]);
}

}  // namespace
}  // namespace grounded::hal::wam
