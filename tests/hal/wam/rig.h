// Test rig for the wam binding: a virtual bus, an emulated WAM on it, and a record of every frame
// the host sent, with the check that none of them ever carried a command beyond a limit.
#pragma once
#include <gtest/gtest.h>

#include <memory>
#include <utility>
#include <vector>

#include "hal/wam/puck_emulator.h"
#include "hal/wam/wam_driver.h"
#include "tests/error_of.h"

namespace grounded::hal::wam::testing {

struct SentFrame {
  std::int64_t t_ns;
  CanFrame frame;
};

struct Rig {
  VirtualCanBus bus;
  std::unique_ptr<ArmPlant> plant;
  std::unique_ptr<PuckEmulator> emulator;
  std::vector<SentFrame> host_frames;

  explicit Rig(PuckEmulatorOptions options = {}, std::unique_ptr<ArmPlant> arm = nullptr)
      : plant(arm ? std::move(arm) : std::make_unique<RigidArmPlant>()),
        emulator(std::make_unique<PuckEmulator>(bus, *plant, options)) {
    bus.set_monitor([this](const CanFrame& f, int sender, std::int64_t t) {
      if (sender == VirtualCanBus::kHostSender) host_frames.push_back({t, f});
    });
  }

  // Starts `driver`, presses Shift-Activate and runs until the driver sees ACTIVE.
  void start_active(WamDriver& driver) {
    driver.start();
    emulator->shift_activate();
    for (int i = 0; i < 20 && !driver.active(); ++i) driver.run_cycle();
    ASSERT_TRUE(driver.active());
  }
  void run_for(WamDriver& driver, double seconds) { driver.run_until(bus.now_ns() + std::llround(seconds * 1e9)); }

  // Every packed torque frame the host sent: puck units within the driver's puck limit, and the
  // joint torques they mean within the joint limits (to one puck unit's quantisation).
  void expect_every_torque_frame_within_limits(const WamDriver& driver) const {
    const Transmission& tr = driver.transmission();
    const Vector7d lim = driver.options().limits.max_torque;
    Vector7d pt = Vector7d::Zero();
    int frames = 0;
    for (const SentFrame& s : host_frames) {
      const Address a = decode_id(s.frame.id);
      if (!a.to_group || (a.to != kGroupLowerTorque && a.to != kGroupUpperTorque)) continue;
      const auto v = decode_torques(s.frame);
      ++frames;
      for (int k = 0; k < 4; ++k) ASSERT_LE(std::abs(v[k]), driver.puck_torque_limit()) << to_string(s.frame);
      if (a.to == kGroupLowerTorque) {
        for (int k = 0; k < 4; ++k) pt[k] = v[k];
      } else {
        for (int k = 0; k < 3; ++k) pt[4 + k] = v[k];
        ASSERT_EQ(v[3], 0) << "unused slot";
        const Vector7d jt = tr.joint_torques(pt);
        for (int i = 0; i < 7; ++i) ASSERT_LE(std::abs(jt[i]), lim[i] + 0.05) << "joint " << i + 1 << " at " << s.t_ns;
      }
    }
    EXPECT_GT(frames, 0);
  }

  // The arm commanded safe: the last torque frames were zero and every arm puck is idle.
  // Runs the bus 5 ms first so that the driver's last frames reach the pucks.
  void expect_commanded_safe() {
    bus.run_until(bus.now_ns() + 5'000'000);
    int zero_frames = 0;
    for (auto it = host_frames.rbegin(); it != host_frames.rend() && zero_frames < 2; ++it) {
      const Address a = decode_id(it->frame.id);
      if (a.to_group && (a.to == kGroupLowerTorque || a.to == kGroupUpperTorque)) {
        EXPECT_EQ(decode_torques(it->frame), (std::array<std::int32_t, 4>{0, 0, 0, 0}));
        ++zero_frames;
      }
    }
    EXPECT_EQ(zero_frames, 2);
    for (int id = 1; id <= 7; ++id) EXPECT_EQ(emulator->puck_mode(id), mode::IDLE) << "puck " << id;
    EXPECT_TRUE(emulator->braked());
    EXPECT_EQ(emulator->applied_joint_torques(), Vector7d::Zero());
  }
};

using grounded::testing::error_of;  // tests/error_of.h

// The message of the WamFault f throws, "(no error)" if none (another exception is not caught).
template <typename F>
std::string fault_of(F&& f) {
  return error_of<WamFault>(std::forward<F>(f));
}

}  // namespace grounded::hal::wam::testing
