// An emulation of the WAM's CAN devices on a VirtualCanBus (issue 8): arm pucks 1-7, the safety
// module 10 and the BarrettHand's pucks 11-14, answering the puck protocol as
// shared/reference/sim-and-wam.md 3 describes it, so that the driver can be proven without
// hardware.
//
// Pucks power up in RESET (they answer only GET STAT and GET VERS); SET STAT = READY wakes a
// puck after `wake_time_ns`, during which it is silent. Awake pucks answer GETs to group 6
// (`P` as a 22-bit position reply to group 3), store SETs, take their slot of the packed torques
// to group 1 (pucks 1-4) or 2 (pucks 5-7) and apply them only in MODE TORQUE. Group membership
// follows the pucks' GRPA/B/C properties (defaults: arm 0 / 1 or 2 / 4, hand 0 / 5 / 5). Motor
// positions come from the ArmPlant through the WAM's transmission (j2mp, CTS); puck torques go
// back through IPNM and j2mp^T into the plant. Idle pucks brake (the plant holds its joints).
//
// Safety module: MODE ESTOP / IDLE / ACTIVE; only the pendant (shift_activate) turns torque on,
// by setting every arm puck to MODE TORQUE (a SET MODE from node 10 to group 4, visible on the
// bus); host SETs of its MODE may only lower it. It watches every packed torque frame: a value
// beyond TL2 E-stops. Departure: its velocity fault is a joint-speed threshold
// (velocity_fault_rad_s) instead of VL2's Cartesian speed 350 mm beyond the elbow. It broadcasts
// a heartbeat frame 0x540 (dlc 0: the real payload is not documented) every heartbeat_period_ns.
//
// Hand pucks: CMD HI / CLOSE / OPEN, E + MODE 5 (trapezoidal), MT (max torque). Fingers move at
// a fixed speed; a finger closing onto an object (object_at_inner_rad) stalls there, reports
// MODE 3 (holding) and SG = MT. A finger that arrived reports MODE 0. A HandPlant, if given,
// moves the fingers instead (CLOSE / OPEN forwarded; angles, moving and stalls read back).
//
// Deterministic (no randomness at all). Not thread-safe. Bus and plant must outlive it.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>

#include "hal/wam/arm_plant.h"
#include "hal/wam/hand_plant.h"
#include "hal/wam/virtual_can_bus.h"

namespace grounded::hal::wam {

struct PuckEmulatorOptions {
  bool with_hand = true;
  bool zeroed = true;                              // safety module ZERO = 1
  std::int64_t wake_time_ns = 300'000'000;         // RESET -> READY after STAT = 2
  std::int64_t reply_latency_ns = 30'000;          // puck firmware's answer time
  std::int64_t heartbeat_period_ns = 10'000'000;   // 0x540 broadcasts
  std::int64_t physics_period_ns = 500'000;        // plant and hand steps
  Transmission transmission = Transmission::wam7();
  int motor_firmware = 180, safety_firmware = 61;  // VERS
  int tl1 = 4731, tl2 = 5204;                      // safety torque warning / fault, puck units (wiki)
  double velocity_fault_rad_s = 3.5;               // stand-in for VL2 (see header comment)
  // Hand.
  double finger_close_speed = 1.5, finger_open_speed = 2.0;  // rad/s of the inner joint (as the sim)
  std::array<double, 3> object_at_inner_rad = {NAN, NAN, NAN};  // F1..F3 meet an object here (NaN: none)
};

class PuckEmulator : public VirtualNode {
 public:
  // Attaches itself to the bus. Throws std::invalid_argument for non-positive periods or times.
  // hand: drives the fingers instead of the built-in model (not owned; nullptr: built-in).
  PuckEmulator(VirtualCanBus& bus, ArmPlant& plant, PuckEmulatorOptions options = {}, HandPlant* hand = nullptr);

  // The pendant.
  void shift_activate();
  void shift_idle();
  void press_estop();
  int safety_mode() const { return safety_mode_; }
  // Why the safety module last left ACTIVE on its own ("" if it never did).
  const std::string& safety_fault() const { return safety_fault_; }

  // Ground truth for tests.
  int puck_mode(int id) const;
  int puck_stat(int id) const;
  Vector7d applied_joint_torques() const;  // N*m the plant gets now (zero when braked)
  bool braked() const;
  Eigen::Vector4d hand_angles() const;     // inner F1..F3, spread (rad)
  void set_object_at(int finger, double inner_rad);  // finger 0..2; NaN clears
  ArmPlant& plant() { return plant_; }
  std::uint64_t torque_frames_seen() const { return torque_frames_; }

  // VirtualNode.
  void on_frame(const CanFrame& f, std::int64_t t_ns, VirtualCanBus& bus) override;
  std::int64_t next_wakeup_ns() const override;
  void wake(std::int64_t t_ns, VirtualCanBus& bus) override;

 private:
  struct Puck {
    int id = 0;
    std::map<int, std::int32_t> props;
    std::int64_t wake_at = -1;     // >= 0 while waking
    std::int32_t torque = 0;       // last commanded puck units
    double offset_counts = 0;      // P redefinition
    // Hand finger state (pucks 11-14).
    double angle = 0, target = 0, speed = 0;
    bool stalled = false;
  };
  Puck* find(int id);
  const Puck* find(int id) const;
  bool member(const Puck& p, int group) const;
  void handle(Puck& p, const CanFrame& f, std::int64_t t);
  void handle_safety(const CanFrame& f, std::int64_t t);
  void watch_torques(const CanFrame& f);
  void reply(const CanFrame& f, std::int64_t t);
  std::int32_t position_counts(const Puck& p) const;
  void set_arm_modes(int mode, std::int64_t t);
  void safety_trip(int mode, const std::string& why, std::int64_t t);
  void step_hand(double dt);
  void start_finger_move(Puck& p, double target, double speed);

  VirtualCanBus& bus_;
  ArmPlant& plant_;
  HandPlant* hand_plant_ = nullptr;
  PuckEmulatorOptions options_;
  int index_ = -1;
  std::map<int, Puck> pucks_;  // arm 1-7, hand 11-14
  std::map<int, std::int32_t> safety_props_;
  int safety_mode_ = 1;  // IDLE
  std::string safety_fault_;
  std::int64_t now_ = 0, next_physics_ = 0, next_heartbeat_ = 0;
  std::uint64_t torque_frames_ = 0;
};

}  // namespace grounded::hal::wam
