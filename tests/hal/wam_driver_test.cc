// The WAM driver against the puck emulator on the virtual bus: start-up (enumeration, wake-up,
// properties), the safety module's states, joint moves with gravity compensation, the hand, and
// the dynamics model under them.
#include <gtest/gtest.h>

#include <cstdio>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "tests/hal/wam/rig.h"

namespace grounded::hal::wam {
namespace {

using testing::fault_of;
using testing::Rig;

TEST(WamDynamics, GravityTorquesAreTheGradientOfPotentialEnergy) {
  const WamDynamics dyn;
  const Vector7d q = (Vector7d() << 0.3, 0.7, -0.4, 1.6, 0.5, -0.6, 0.2).finished();
  auto potential = [&](const Vector7d& x) {
    const auto f = sim::WamModel::forward(x);
    double u = 0;
    for (int i = 0; i < 6; ++i) u += 9.81 * sim::WamModel::link_mass()[i] * (f[i + 1] * sim::WamModel::link_com()[i]).z();
    const Payload p;
    const double m7 = sim::WamModel::link_mass()[6];
    u += 9.81 * (m7 * (f[7] * sim::WamModel::link_com()[6]).z() + p.mass * (f[7] * p.com_in_7).z());
    return u;
  };
  const Vector7d g = dyn.gravity_torques(q);
  for (int i = 0; i < 7; ++i) {
    const double h = 1e-6;
    const double numeric = (potential(q + h * Vector7d::Unit(i)) - potential(q - h * Vector7d::Unit(i))) / (2 * h);
    EXPECT_NEAR(g[i], numeric, 1e-5) << "joint " << i + 1;
  }
  EXPECT_GT(std::abs(g[1]), 5.0);  // the shoulder carries the arm
}

TEST(WamDynamics, MassMatrixIsSymmetricPositiveDefiniteAndInvertsInverseDynamics) {
  const WamDynamics dyn;
  const Vector7d q = (Vector7d() << -0.5, 0.2, 0.9, 2.0, -1.0, 0.4, -2.0).finished();
  const Vector7d dq = (Vector7d() << 0.3, -0.2, 0.5, 0.1, 1.0, -0.7, 0.4).finished();
  const Matrix7d m = dyn.mass_matrix(q);
  EXPECT_LT((m - m.transpose()).norm(), 1e-12);
  EXPECT_EQ(m.ldlt().info(), Eigen::Success);
  EXPECT_GT(m.eigenvalues().real().minCoeff(), 0.0);
  const Vector7d ddq = (Vector7d() << 1, -2, 0.5, 0.3, -1, 2, 4).finished();
  const Vector7d tau = dyn.inverse_dynamics(q, dq, ddq);
  EXPECT_LT((dyn.forward_dynamics(q, dq, tau) - ddq).norm(), 1e-9);
  WamDynamicsOptions bad;
  bad.payload.mass = -1;
  EXPECT_THROW(WamDynamics{bad}, std::invalid_argument);
}

TEST(WamTransmission, CountsAndTorquesRoundTrip) {
  const Transmission t = Transmission::wam7();
  const Vector7d q = (Vector7d() << 0.3, 0.7, -0.4, 1.6, 0.5, -0.6, 0.2).finished();
  EXPECT_LT((t.joints_from_counts(t.motor_counts(q)) - q).norm(), 1e-12);
  // J1: 42 motor revolutions per joint revolution, 4096 counts each.
  EXPECT_NEAR(t.motor_counts(Vector7d::Unit(0) * 2 * M_PI)[0], -42.0 * 4096, 1e-6);
  const Vector7d tau = (Vector7d() << 60, -60, 45, 30, -10, 10, 10).finished();
  EXPECT_LT((t.joint_torques(t.puck_torques(tau)) - tau).norm(), 1e-9);
  EXPECT_NEAR(t.puck_torques(Vector7d::Unit(0) * 42.0)[0], -2700, 1e-9);  // 42 N*m = 1 motor N*m = IPNM units
}

TEST(WamDriver, StartEnumeratesWakesAndReadsTheWam) {
  Rig rig;
  WamDriver driver(rig.bus);
  driver.start();
  for (int id : {1, 2, 3, 4, 5, 6, 7, 11, 12, 13, 14}) EXPECT_EQ(rig.emulator->puck_stat(id), stat::READY) << id;
  EXPECT_TRUE(driver.has_hand());
  EXPECT_EQ(driver.safety_mode(), safety_mode::IDLE);
  EXPECT_EQ(driver.puck_torque_limit(), 4731);  // TL1 read from the safety module
  EXPECT_LT((driver.q() - rig.plant->q()).cwiseAbs().maxCoeff(), 1e-3);
  // Enumeration (up to 1 ms per id), wake-up 11 x 10 ms, then the 1 s quiet time.
  EXPECT_GT(rig.bus.now_ns(), 1'100'000'000);
  // STAT = READY went to each puck in turn, 10 ms apart, and nothing was sent for 1 s after.
  std::vector<std::int64_t> wakes;
  for (const auto& s : rig.host_frames)
    if (s.frame.dlc == 6 && s.frame.data[0] == (0x80 | prop::STAT)) wakes.push_back(s.t_ns);
  ASSERT_EQ(wakes.size(), 11u);
  for (std::size_t i = 1; i < wakes.size(); ++i) EXPECT_EQ(wakes[i] - wakes[i - 1], 10'000'000);
  std::int64_t next = 0;
  for (const auto& s : rig.host_frames)
    if (s.t_ns > wakes.back()) {
      next = s.t_ns;
      break;
    }
  EXPECT_GE(next - wakes.back(), 1'000'000'000);
}

TEST(WamDriver, ANewHostIdlesAWamLeftActive) {
  Rig rig;
  WamDriver first(rig.bus);
  rig.start_active(first);
  // The first host vanishes; a second starts on the same bus: pucks already awake, WAM active.
  WamDriver second(rig.bus);
  second.start();
  rig.bus.run_until(rig.bus.now_ns() + 1'000'000);
  EXPECT_EQ(rig.emulator->safety_mode(), safety_mode::IDLE);
  EXPECT_FALSE(second.active());
  for (int id = 1; id <= 7; ++id) EXPECT_EQ(rig.emulator->puck_mode(id), mode::IDLE);
  rig.emulator->shift_activate();
  for (int i = 0; i < 10; ++i) second.run_cycle();
  EXPECT_TRUE(second.active());
}

TEST(WamDriver, MissingWamFailsStartNamingThePuck) {
  VirtualCanBus empty;
  WamDriver driver(empty);
  const std::string e = fault_of([&] { driver.start(); });
  EXPECT_NE(e.find("puck 1 did not answer"), std::string::npos) << e;
  EXPECT_NE(e.find("ids found: none"), std::string::npos) << e;
}

TEST(WamDriver, OptionsCannotSwitchTheWatchdogsOff) {
  VirtualCanBus bus;
  auto with = [](auto set) {
    WamDriverOptions o;
    set(o);
    return o;
  };
  EXPECT_THROW(WamDriver(bus, with([](auto& o) { o.heartbeat_timeout_ns = 0; })), std::invalid_argument);
  EXPECT_THROW(WamDriver(bus, with([](auto& o) { o.heartbeat_timeout_ns = 10'000'000'000; })), std::invalid_argument);
  EXPECT_THROW(WamDriver(bus, with([](auto& o) { o.reply_timeout_ns = 5'000'000; })), std::invalid_argument);
  EXPECT_THROW(WamDriver(bus, with([](auto& o) { o.position_margin_rad = 1.0; })), std::invalid_argument);
  EXPECT_THROW(WamDriver(bus, with([](auto& o) { o.late_cycle_periods = 50; })), std::invalid_argument);
  EXPECT_THROW(WamDriver(bus, with([](auto& o) { o.late_cycle_periods = 0.5; })), std::invalid_argument);
  EXPECT_THROW(WamDriver(bus, with([](auto& o) { o.limits.max_torque[2] = 100; })), std::invalid_argument);
  EXPECT_NO_THROW(WamDriver(bus, with([](auto& o) { o.limits.max_torque[2] = 20; })));  // narrower is fine
}

TEST(WamDriver, NoTorqueUntilActivatedThenHoldsAgainstGravity) {
  Rig rig;
  WamDriver driver(rig.bus);
  driver.start();
  for (int i = 0; i < 50; ++i) driver.run_cycle();
  EXPECT_EQ(driver.commanded_torques(), Vector7d::Zero());  // safety module IDLE
  const Vector7d q0 = rig.plant->q();
  rig.emulator->shift_activate();
  rig.run_for(driver, 0.05);
  ASSERT_TRUE(driver.active());
  rig.run_for(driver, 2.0);
  EXPECT_LT((rig.plant->q() - q0).cwiseAbs().maxCoeff(), 0.005);
  EXPECT_GT(std::abs(driver.commanded_torques()[1]), 5.0);  // gravity compensation on the shoulder
  // Shift-Idle: zero torques, no fault; activating again does not jump.
  rig.emulator->shift_idle();
  rig.run_for(driver, 0.05);
  EXPECT_FALSE(driver.active());
  EXPECT_EQ(driver.commanded_torques(), Vector7d::Zero());
  rig.emulator->shift_activate();
  rig.run_for(driver, 1.0);
  EXPECT_TRUE(driver.active());
  EXPECT_LT((rig.plant->q() - q0).cwiseAbs().maxCoeff(), 0.005);
  rig.expect_every_torque_frame_within_limits(driver);
}

TEST(WamDriver, JointMoveEndsAtTheTarget) {
  Rig rig;
  WamDriver driver(rig.bus);
  rig.start_active(driver);
  const Vector7d target = (Vector7d() << 0.4, 0.3, -0.3, 1.5, 0.4, 0.2, -0.5).finished();
  driver.move_joints(target, 1.0);
  rig.run_for(driver, 3.0);
  // Stated tolerance: 0.01 rad per joint (the HAL's at_target default) at rest after the move.
  EXPECT_LT((rig.plant->q() - target).cwiseAbs().maxCoeff(), 0.01);
  EXPECT_TRUE(driver.at_target(0.01));
  EXPECT_LT(rig.plant->dq().cwiseAbs().maxCoeff(), 0.05);
  EXPECT_THROW(driver.move_joints(Vector7d::Constant(5.0), 1.0), std::invalid_argument);  // nothing moves
  rig.expect_every_torque_frame_within_limits(driver);
}

// A path streamed one target per cycle (what a straight-line move does): the reference follows
// the stream at its own speed. Before, each target was a stop-at-the-target move, so slow joints
// landed and restarted every few cycles and the feedforward of those +-40 rad/s^2 reference
// steps drove torques from one joint limit to the other cycle by cycle (the arm swung 2 cm off a
// descent: the flipped-object grasp that failed on wam:emulated).
TEST(WamDriver, AStreamedPathIsFollowedWithSmoothTorques) {
  Rig rig;
  WamDriver driver(rig.bus);
  rig.start_active(driver);
  rig.run_for(driver, 0.2);
  const Vector7d q0 = driver.q();
  Vector7d delta;
  delta << 0.10, 0.15, -0.10, 0.10, 0.15, -0.20, 0.20;
  const int n = 1000;  // 2 s, smoothstep: slow at both ends (0.1 mrad steps), 0.15 rad/s at most
  double worst_step = 0, worst_error = 0;
  Vector7d previous = driver.commanded_torques();
  for (int k = 1; k <= n + 200; ++k) {
    const double x = std::min(1.0, double(k) / n), s = x * x * (3 - 2 * x);
    driver.set_target(q0 + s * delta);
    driver.run_cycle();
    if (k > 1) worst_step = std::max(worst_step, (driver.commanded_torques() - previous).cwiseAbs().maxCoeff());
    worst_error = std::max(worst_error, (driver.q() - driver.target()).cwiseAbs().maxCoeff());
    previous = driver.commanded_torques();
  }
  std::printf("streamed path: largest torque step %.3f N*m per cycle, largest |q - target| %.5f rad\n", worst_step, worst_error);
  EXPECT_LT(worst_step, 2.0);     // measured 0.2; the landing profile: 60+ (limit to limit)
  EXPECT_LT(worst_error, 0.003);  // measured 0.0004; before: 0.03
  EXPECT_TRUE(driver.at_target(1e-3)) << "the reference lands once the stream stops";
  rig.expect_every_torque_frame_within_limits(driver);
}

TEST(WamDriver, SaturatedControlNeverSendsATorqueBeyondALimit) {
  // A jammed arm: the plant never moves, so the PD error grows and every joint saturates.
  Rig rig({}, std::make_unique<CallbackArmPlant>(sim::WamModel::ready_pose(),
                                                 [](const Vector7d&, bool, double, Vector7d&, Vector7d& dq) { dq.setZero(); }));
  WamDriver driver(rig.bus);
  rig.start_active(driver);
  driver.move_joints(Vector7d(sim::WamModel::ready_pose() + (Vector7d() << 1, 1, 1, 1, 1, -1, 1).finished()), 2.0);
  rig.run_for(driver, 1.0);
  rig.expect_every_torque_frame_within_limits(driver);
  // Saturated: the first joint at its 60 N*m, clamped further in puck units below TL1 where two
  // joints share a motor (J2/J3 and J5/J6 differentials).
  EXPECT_NEAR(std::abs(driver.commanded_torques()[0]), 60.0, 0.05);
  EXPECT_EQ(rig.emulator->safety_mode(), safety_mode::ACTIVE);  // the safety module never saw a fault
}

TEST(WamDriver, HandClosesOntoAnObjectAndReportsTheGrasp) {
  PuckEmulatorOptions o;
  o.object_at_inner_rad = {1.2, 1.2, NAN};  // F1 and F2 meet the object; F3 closes fully
  Rig rig(o);
  WamDriver driver(rig.bus);
  rig.start_active(driver);
  driver.hand_close(10.0);
  rig.run_for(driver, 0.02);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(driver.hand().mode[k], mode::TRAPEZOIDAL);
  rig.run_for(driver, 2.0);
  const HandState& h = driver.hand();
  EXPECT_NEAR(h.positions[2], 1.2, 1e-3);
  EXPECT_NEAR(h.positions[3], 1.2, 1e-3);
  EXPECT_NEAR(h.positions[4], 140.0 * M_PI / 180, 1e-3);
  EXPECT_EQ(h.mode[0], mode::PID);  // holding against the object
  EXPECT_EQ(h.mode[2], mode::IDLE);
  EXPECT_EQ(h.strain[0], 500);      // MT = 10 N x 50 units per N
  driver.hand_open();
  rig.run_for(driver, 2.0);
  EXPECT_LT(driver.hand().positions.segment<3>(2).maxCoeff(), 1e-3);
}

}  // namespace
}  // namespace grounded::hal::wam
