// Fault tests on the emulated bus (issue 8): a puck that stops answering, a delayed frame, a
// corrupt frame, a torque command beyond a limit, a lost heartbeat, a missed cycle, E-stops. Each
// ends with a clear WamFault, the arm commanded safe (zero torques, every puck idle, the emulated
// arm braked), the fault latched, and no frame the host ever sent beyond a limit.
#include <gtest/gtest.h>

#include "tests/hal/wam/rig.h"

namespace grounded::hal::wam {
namespace {

using testing::fault_of;
using testing::Rig;

// Starts the rig active and sets a joint move going, so that each fault strikes mid-motion.
struct Moving {
  Rig rig;
  WamDriver driver{rig.bus};
  explicit Moving(PuckEmulatorOptions o = {}) : rig(o) {
    rig.start_active(driver);
    driver.move_joints((Vector7d() << 0.4, 0.3, -0.3, 1.5, 0.4, 0.2, -0.5).finished(), 1.0);
    rig.run_for(driver, 0.2);
  }
  // The end every fault test checks.
  void expect_safe_and_latched(const std::string& fault, const std::string& cause) {
    EXPECT_NE(fault.find(cause), std::string::npos) << fault;
    ASSERT_TRUE(driver.fault().has_value());
    rig.expect_commanded_safe();
    rig.expect_every_torque_frame_within_limits(driver);
    const std::string again = fault_of([&] { driver.run_cycle(); });
    EXPECT_NE(again.find("stopped after a fault"), std::string::npos) << again;
    EXPECT_NE(again.find(cause), std::string::npos) << again;
    EXPECT_NE(fault_of([&] { driver.move_joints(Vector7d(sim::WamModel::ready_pose()), 1.0); }).find(cause), std::string::npos);
  }
};

// Frames from puck `id` (the emulator is the bus's node 0) are passed to `hook` once armed.
int from_of(const CanFrame& f) { return decode_id(f.id).from; }

TEST(WamFaults, APuckThatStopsAnswering) {
  Moving m;
  m.rig.bus.set_fault_hook([](const CanFrame& f, int, std::int64_t) {
    FrameFault x;
    x.drop = from_of(f) == 3;
    return x;
  });
  const std::string e = fault_of([&] { m.rig.run_for(m.driver, 0.1); });
  m.expect_safe_and_latched(e, "puck 3 (joint motor 3) did not answer the position request");
}

TEST(WamFaults, ADelayedPositionReply) {
  Moving m;
  bool delayed = false;
  m.rig.bus.set_fault_hook([&](const CanFrame& f, int, std::int64_t) {
    FrameFault x;
    if (!delayed && from_of(f) == 5 && decode_id(f.id).to == kGroupPositionReply) {
      x.delay_ns = 3'000'000;  // past its 1.5 ms deadline, into the next cycle
      delayed = true;
    }
    return x;
  });
  const std::string e = fault_of([&] { m.rig.run_for(m.driver, 0.1); });
  EXPECT_TRUE(delayed);
  m.expect_safe_and_latched(e, "puck 5 (joint motor 5) did not answer the position request");
}

TEST(WamFaults, ACorruptPositionReply) {
  Moving m;
  bool corrupted = false;
  m.rig.bus.set_fault_hook([&](const CanFrame& f, int, std::int64_t) {
    FrameFault x;
    if (!corrupted && from_of(f) == 2 && decode_id(f.id).to == kGroupPositionReply) {
      CanFrame bad = f;
      bad.data[0] |= 0xC0;  // marker bits that a 22-bit reply never has
      x.replace = bad;
      corrupted = true;
    }
    return x;
  });
  const std::string e = fault_of([&] { m.rig.run_for(m.driver, 0.1); });
  m.expect_safe_and_latched(e, "corrupt position reply from puck 2");
}

TEST(WamFaults, ACorruptPropertyReply) {
  Moving m;
  m.rig.bus.set_fault_hook([&](const CanFrame& f, int, std::int64_t) {
    FrameFault x;
    if (from_of(f) == kSafetyModule && decode_id(f.id).to == kGroupPropertyReply) {
      CanFrame bad = f;
      bad.dlc = 5;
      x.replace = bad;
    }
    return x;
  });
  const std::string e = fault_of([&] { m.rig.run_for(m.driver, 0.1); });
  m.expect_safe_and_latched(e, "corrupt property reply from node 10");
}

TEST(WamFaults, ATorqueCommandBeyondItsLimit) {
  Moving m;
  const std::size_t sent_before = m.rig.host_frames.size();
  const std::string e = fault_of([&] { m.driver.command_torques((Vector7d() << 70, 0, 0, 0, 0, 0, 0).finished()); });
  // The refused command never reached the bus: the only frames after it are the safe ones.
  ASSERT_GE(m.rig.host_frames.size(), sent_before + 3);
  for (std::size_t i = sent_before; i < m.rig.host_frames.size(); ++i) {
    const CanFrame& f = m.rig.host_frames[i].frame;
    if (f.dlc == 8) {
      EXPECT_EQ(decode_torques(f), (std::array<std::int32_t, 4>{0, 0, 0, 0}));
    }
  }
  m.expect_safe_and_latched(e, "joint 1 (j1) torque 70 N*m outside [-60, 60]");
}

TEST(WamFaults, ALostSafetyHeartbeat) {
  Moving m;
  m.rig.bus.set_fault_hook([&](const CanFrame& f, int, std::int64_t) {
    FrameFault x;
    x.drop = f.id == kSafetyHeartbeatId;
    return x;
  });
  const std::int64_t t0 = m.rig.bus.now_ns();
  const std::string e = fault_of([&] { m.rig.run_for(m.driver, 0.5); });
  // Detected within the 100 ms timeout plus one heartbeat period and a cycle.
  EXPECT_LT(m.rig.bus.now_ns() - t0, 115'000'000);
  m.expect_safe_and_latched(e, "safety module heartbeat lost");
}

TEST(WamFaults, ASilentHandPuck) {
  Moving m;
  m.rig.bus.set_fault_hook([&](const CanFrame& f, int, std::int64_t) {
    FrameFault x;
    x.drop = from_of(f) == 13;
    return x;
  });
  const std::string e = fault_of([&] { m.rig.run_for(m.driver, 0.5); });
  m.expect_safe_and_latched(e, "node 13 is silent");
}

TEST(WamFaults, AMissedCycle) {
  Moving m;
  m.rig.bus.run_until(m.rig.bus.now_ns() + 10'000'000);  // the host stalls 10 ms
  const std::string e = fault_of([&] { m.driver.run_cycle(); });
  m.expect_safe_and_latched(e, "missed cycle");
}

TEST(WamFaults, TheSafetyModuleTripsOnATorqueBeyondTl2) {
  // If a driver bug ever sent more than TL2, the (emulated) safety module would E-stop: shown by
  // lowering TL2 below what holding the arm needs. The driver's own limit (TL1, read at start-up)
  // is lowered with it, so here the driver clamps first and the module never trips...
  PuckEmulatorOptions o;
  o.tl1 = 1500;
  o.tl2 = 1600;
  Moving m(o);
  m.rig.run_for(m.driver, 0.5);
  EXPECT_EQ(m.driver.puck_torque_limit(), 1500);
  EXPECT_EQ(m.rig.emulator->safety_mode(), safety_mode::ACTIVE);
  m.rig.expect_every_torque_frame_within_limits(m.driver);
  // ...and a frame beyond TL2 (sent straight onto the bus, not by the driver) E-stops the WAM,
  // which the driver reports.
  m.rig.bus.send(encode_torques(kGroupLowerTorque, {0, 2000, 0, 0}));
  const std::string e = fault_of([&] { m.rig.run_for(m.driver, 0.1); });
  EXPECT_EQ(m.rig.emulator->safety_mode(), safety_mode::ESTOP);
  EXPECT_NE(m.rig.emulator->safety_fault().find("beyond TL2"), std::string::npos);
  EXPECT_NE(e.find("E-stop"), std::string::npos) << e;
  m.rig.expect_commanded_safe();
}

TEST(WamFaults, PendantEStop) {
  Moving m;
  m.rig.emulator->press_estop();
  const std::string e = fault_of([&] { m.rig.run_for(m.driver, 0.1); });
  m.expect_safe_and_latched(e, "safety module reports E-STOP");
}

TEST(WamFaults, HostEStop) {
  Moving m;
  const std::string e = fault_of([&] { m.driver.estop("operator asked"); });
  m.rig.bus.run_until(m.rig.bus.now_ns() + 1'000'000);
  EXPECT_EQ(m.rig.emulator->safety_mode(), safety_mode::ESTOP);
  m.expect_safe_and_latched(e, "E-stop requested by the host: operator asked");
}

TEST(WamFaults, AnArmOutOfControlTripsTheVelocityLimit) {
  // The plant spins joint 4 away whatever the torques: the measured velocity passes 3 rad/s.
  Rig rig({}, std::make_unique<CallbackArmPlant>(sim::WamModel::ready_pose(),
                                                 [](const Vector7d&, bool braked, double dt, Vector7d& q, Vector7d& dq) {
                                                   if (braked) {
                                                     dq.setZero();
                                                     return;
                                                   }
                                                   dq[3] = std::max(-4.0, dq[3] - 40 * dt);
                                                   q += dq * dt;
                                                 }));
  WamDriver driver(rig.bus);
  rig.start_active(driver);
  const std::string e = fault_of([&] { rig.run_for(driver, 1.0); });
  EXPECT_NE(e.find("joint 4 (j4) measured at -3."), std::string::npos) << e;
  EXPECT_NE(e.find("velocity limit"), std::string::npos) << e;
  rig.expect_commanded_safe();
  rig.expect_every_torque_frame_within_limits(driver);
}

}  // namespace
}  // namespace grounded::hal::wam
