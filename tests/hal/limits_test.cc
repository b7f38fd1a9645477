// The HAL's own limit checks: every command out of the joint position, velocity or torque limits
// is refused with a message naming the joint and the value, before any binding sees it.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <optional>
#include <string>

#include "hal/interfaces/arm.h"
#include "hal/interfaces/hand.h"
#include "hal/interfaces/limits.h"

namespace grounded::hal {
namespace {

JointLimits two_joints() {
  JointLimits l;
  l.names = {"shoulder", "elbow"};
  l.lower = Eigen::Vector2d(-1.0, 0.0);
  l.upper = Eigen::Vector2d(1.0, 2.0);
  l.max_velocity = Eigen::Vector2d(2.0, 0.5);
  l.max_torque = Eigen::Vector2d(10.0, 5.0);
  return l;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(LimitChecker, RefusesEachLimitNamingJointAndValue) {
  const LimitChecker c(two_joints());
  EXPECT_NO_THROW(c.check_positions(Eigen::Vector2d(1.0, 0.0), "move"));  // limits are inclusive
  const std::string pos = message_of([&] { c.check_positions(Eigen::Vector2d(0.0, 2.5), "move"); });
  EXPECT_NE(pos.find("joint 2 (elbow) position 2.5 rad outside [0, 2]"), std::string::npos) << pos;
  EXPECT_NE(pos.find("move"), std::string::npos);
  const std::string vel = message_of([&] { c.check_velocities(Eigen::Vector2d(-2.1, 0.0), "v"); });
  EXPECT_NE(vel.find("joint 1 (shoulder) velocity -2.1 rad/s outside [-2, 2]"), std::string::npos) << vel;
  const std::string tau = message_of([&] { c.check_torques(Eigen::Vector2d(0.0, -6.0), "t"); });
  EXPECT_NE(tau.find("joint 2 (elbow) torque -6 N*m outside [-5, 5]"), std::string::npos) << tau;
  // A speed cap above the slowest joint's limit names that joint.
  const std::string sp = message_of([&] { c.check_speed(1.0, "s"); });
  EXPECT_NE(sp.find("joint 2 (elbow) velocity 1 rad/s"), std::string::npos) << sp;
  EXPECT_NE(message_of([&] { c.check_positions(Eigen::Vector2d(NAN, 0.0), "m"); }).find("joint 1"), std::string::npos);
  EXPECT_NE(message_of([&] { c.check_positions(Eigen::Vector3d(0, 0, 0), "m"); }).find("3 values for 2 joints"),
            std::string::npos);
}

// within_positions answers what check_positions would refuse, without throwing.
TEST(LimitChecker, WithinPositionsAnswersWhatCheckPositionsRefuses) {
  const LimitChecker c(two_joints());
  EXPECT_TRUE(c.within_positions(Eigen::Vector2d(1.0, 0.0)));  // inclusive, as check_positions
  EXPECT_TRUE(c.within_positions(Eigen::Vector2d(-0.5, 1.5)));
  EXPECT_FALSE(c.within_positions(Eigen::Vector2d(0.0, 2.5)));
  EXPECT_FALSE(c.within_positions(Eigen::Vector2d(-1.1, 1.0)));
  EXPECT_FALSE(c.within_positions(Eigen::Vector2d(NAN, 0.0)));
  EXPECT_FALSE(c.within_positions(Eigen::Vector3d(0, 0, 0)));
}

TEST(LimitChecker, RejectsInconsistentLimits) {
  JointLimits l = two_joints();
  l.lower[1] = 3.0;
  EXPECT_THROW(LimitChecker{l}, std::invalid_argument);
  l = two_joints();
  l.max_torque[0] = 0;
  EXPECT_THROW(LimitChecker{l}, std::invalid_argument);
  l = two_joints();
  l.names.pop_back();
  EXPECT_THROW(LimitChecker{l}, std::invalid_argument);
}

TEST(LimitChecker, WamLimitsAreTheManualsAndEffortLimits) {
  const JointLimits l = wam_limits();
  ASSERT_EQ(l.dof(), 7);
  EXPECT_NEAR(l.upper[0], 2.6, 0.01);  // J1 +-150 degrees (D1001 Table 6)
  EXPECT_DOUBLE_EQ(l.max_torque[0], 60.0);
  EXPECT_DOUBLE_EQ(l.max_torque[6], 10.0);
}

// A binding that records what reaches it: refused commands must never get there.
class RecordingArm : public Arm {
 public:
  RecordingArm() : Arm(two_joints()) {}
  int calls = 0;
  std::optional<Eigen::VectorXd> ik;
  mutable std::optional<Eigen::VectorXd> posture;  // what the last IK call started from
  JointState joint_state() const override { return {0, Eigen::Vector2d(0, 1), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()}; }
  Eigen::Isometry3d grasp_pose() const override { return Eigen::Isometry3d::Identity(); }
  bool at_target(double) const override { return true; }

 protected:
  std::optional<Eigen::VectorXd> inverse_kinematics(const Eigen::Isometry3d&, const Eigen::VectorXd* p) const override {
    posture = p ? std::optional<Eigen::VectorXd>(*p) : std::nullopt;
    return ik;
  }
  void do_move_joints(const Eigen::VectorXd&, double) override { ++calls; }
  void do_move_linear(const Eigen::Isometry3d&, double) override { ++calls; }
  void do_command_torques(const Eigen::VectorXd&) override { ++calls; }
};

TEST(Arm, RefusedCommandsNeverReachTheBinding) {
  RecordingArm arm;
  EXPECT_THROW(arm.move_joints(Eigen::Vector2d(1.5, 1.0), 0.4), std::invalid_argument);
  EXPECT_THROW(arm.move_joints(Eigen::Vector2d(0.5, 1.0), 0.6), std::invalid_argument);  // elbow max 0.5 rad/s
  EXPECT_THROW(arm.command_torques(Eigen::Vector2d(11, 0)), std::invalid_argument);
  const Eigen::Isometry3d target(Eigen::Translation3d(0.3, -0.2, 0.9));
  arm.ik = std::nullopt;
  const std::string unreachable = message_of([&] { arm.move_cartesian(target, 0.4); });
  EXPECT_NE(unreachable.find("target (0.3, -0.2, 0.9) m is unreachable"), std::string::npos) << unreachable;
  arm.ik = Eigen::VectorXd(Eigen::Vector2d(0.0, 2.2));  // a binding's IK outside the limits
  EXPECT_THROW(arm.move_cartesian(target, 0.4), std::invalid_argument);
  // A straight line whose end needs 0.9 rad on the elbow in 1 s: faster than its 0.5 rad/s.
  arm.ik = Eigen::VectorXd(Eigen::Vector2d(0.0, 1.9));
  const std::string fast = message_of([&] { arm.move_linear(target, 1.0); });
  EXPECT_NE(fast.find("joint 2 (elbow) velocity 0.9"), std::string::npos) << fast;
  EXPECT_EQ(arm.calls, 0);
  arm.move_linear(target, 2.0);
  arm.move_joints(Eigen::Vector2d(0.5, 1.0), 0.5);
  arm.command_torques(Eigen::Vector2d(-10, 5));
  EXPECT_EQ(arm.calls, 3);
}

TEST(JointLimits, ClampedMovesEveryJointInsideItsRange) {
  const JointLimits l = two_joints();
  const Eigen::VectorXd inside = Eigen::Vector2d(0.5 * (l.lower[0] + l.upper[0]), l.upper[1]);
  EXPECT_EQ(l.clamped(inside), inside);
  const Eigen::VectorXd past = Eigen::Vector2d(l.lower[0] - 1e-5, l.upper[1] + 1e-5);
  EXPECT_EQ(l.clamped(past), Eigen::VectorXd(Eigen::Vector2d(l.lower[0], l.upper[1])));
}

// A Cartesian move from a posture: the posture is checked like a joint command and reaches the
// binding's IK; without one the IK gets none (it starts from the joint target).
TEST(Arm, ACartesianMoveFromAPostureChecksThePostureAndHandsItToTheIk) {
  RecordingArm arm;
  const Eigen::Isometry3d target(Eigen::Translation3d(0.3, -0.2, 0.9));
  arm.ik = Eigen::VectorXd(Eigen::Vector2d(0.2, 1.0));
  const std::string outside = message_of([&] { arm.move_cartesian(target, 0.4, Eigen::Vector2d(0.0, 2.5)); });
  EXPECT_NE(outside.find("Arm::move_cartesian posture: joint 2 (elbow) position 2.5"), std::string::npos) << outside;
  // Three values for two joints.
  EXPECT_THROW(arm.move_cartesian(target, 0.4, Eigen::Vector3d(0.0, 1.0, 0.0)), std::invalid_argument);
  EXPECT_THROW((void)arm.reachable(target, Eigen::Vector2d(0.0, 2.5)), std::invalid_argument);
  EXPECT_FALSE(arm.posture.has_value());
  EXPECT_EQ(arm.calls, 0);
  arm.move_cartesian(target, 0.4, Eigen::Vector2d(0.1, 0.7));
  ASSERT_TRUE(arm.posture.has_value());
  EXPECT_EQ(*arm.posture, Eigen::VectorXd(Eigen::Vector2d(0.1, 0.7)));
  EXPECT_TRUE(arm.reachable(target, Eigen::Vector2d(0.3, 0.2)));
  EXPECT_EQ(*arm.posture, Eigen::VectorXd(Eigen::Vector2d(0.3, 0.2)));
  arm.move_cartesian(target, 0.4);
  EXPECT_FALSE(arm.posture.has_value());
  EXPECT_EQ(arm.calls, 2);
}

class RecordingHand : public Hand {
 public:
  RecordingHand() : Hand(20.0) {}
  double last = 0;
  bool settled() const override { return true; }
  bool grasp_succeeded() const override { return false; }
  Eigen::VectorXd joint_positions() const override { return Eigen::VectorXd(); }

 protected:
  void do_open() override {}
  void do_grasp(double f) override { last = f; }
};

TEST(Hand, ForceLimitIsChecked) {
  RecordingHand h;
  EXPECT_THROW(h.grasp(25.0), std::invalid_argument);
  EXPECT_THROW(h.grasp(0.0), std::invalid_argument);
  EXPECT_THROW(h.grasp(NAN), std::invalid_argument);
  EXPECT_EQ(h.last, 0.0);
  h.close();
  EXPECT_EQ(h.last, 20.0);
}

}  // namespace
}  // namespace grounded::hal
