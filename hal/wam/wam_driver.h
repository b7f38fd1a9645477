// The WAM driver (issue 8): the host side of the puck protocol over any CanBus.
//
// start(): enumerates the bus (GET STAT to ids 1-31, 1 ms each), wakes pucks found in RESET
// (SET STAT = READY 10 ms apart, then 1 s without traffic, then STAT polled until READY), reads
// firmware versions, CTS and IPNM of the arm pucks and the safety module's MODE, ZERO, TL1, TL2,
// refuses an unzeroed WAM, and idles the arm pucks. Torque only flows once the safety module is
// ACTIVE (Shift-Activate on the pendant: the driver never sets MODE TORQUE itself).
//
// run_cycle(), every period_s (500 Hz) on the bus clock: GET P to group 4; every arm puck's
// 22-bit reply must arrive within reply_timeout_ns; joint angles q = m2jp (2 pi / CTS counts),
// velocities by finite difference, low-passed at 180 rad/s (libbarrett's joint_velocity_filter);
// joint-space PD about a reference moving towards the target on a per-joint trapezoidal profile
// (bounded speed and acceleration; kp = wam7w.conf's 900/2500/600/500/50/50/8, kd see below) plus
// the model's torque for the reference motion (inverse dynamics: gravity compensation and, with
// `feedforward`, the reference's inertial and Coriolis torques; WamDynamics);
// torques clamped to the joint limits, converted to puck units (IPNM m2jp^T tau), clamped to
// min(TL1, 8191) and sent packed to groups 1 and 2. One extra poll rides on each cycle in turn:
// the safety module's MODE, then the hand's positions, MODEs and strain (group 5).
//
// Safety (none can be switched off; options are range-checked so they cannot be set out of reach):
// a measured joint beyond its position limit (+ margin) or velocity limit; a position reply
// missing by its deadline, malformed or late; a polled device silent for property_timeout_ns; no
// safety-module heartbeat (0x540) for heartbeat_timeout_ns; a cycle run later than one period
// after it was due (a missed cycle); a torque command beyond a limit; the safety module in
// E-STOP; a host estop(). Each latches a fault: zero torques to groups 1 and 2, SET MODE IDLE to
// group 4, and WamFault (a std::runtime_error naming the cause) from that call and every later
// one. While the safety module is IDLE the driver sends zero torques and its reference follows
// the measured joints, so activation never jumps.
//
// Units: rad, rad/s, N*m; times are the bus clock's ns. Not thread-safe; the bus must outlive it.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "hal/interfaces/limits.h"
#include "hal/wam/can_bus.h"
#include "hal/wam/wam_dynamics.h"

namespace grounded::hal::wam {

class WamFault : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct WamDriverOptions {
  double period_s = 0.002;                           // 500 Hz; allowed [0.001, 0.004]
  std::int64_t reply_timeout_ns = 1'500'000;         // position replies due after the request; < period
  // A cycle woken more than this many periods after it was due stops the arm (missed cycle); allowed
  // [1, 5]. 1 on a real-time host; the UDP tests on a loaded, non-real-time machine allow more.
  double late_cycle_periods = 1.0;
  std::int64_t heartbeat_timeout_ns = 100'000'000;   // safety module silence; allowed (0, 500 ms]
  std::int64_t property_timeout_ns = 50'000'000;     // a polled device must answer; allowed (0, 200 ms]
  int poll_every_cycles = 5;                         // one extra poll per cycle, each kind every 5 cycles (100 Hz)
  Vector7d kp = (Vector7d() << 900, 2500, 600, 500, 50, 50, 8).finished();  // N*m/rad
  // kd: damping ratio about 0.7 on the rigid model; libbarrett's (10, 20, 5, 2, 0.5, 0.5, 0.05)
  // lean on the real arm's joint friction, which the emulator does not have (docs/hal.md).
  Vector7d kd = (Vector7d() << 50, 100, 15, 15, 1.2, 1.2, 0.3).finished();  // N*m*s/rad
  bool feedforward = true;                           // inverse-dynamics feedforward of the reference (else gravity only)
  double max_acceleration = 40.0;                    // rad/s^2 of the reference (trapezoidal profile; the shake needs 32)
  double velocity_filter_rad_s = 180;                // low-pass corner of the joint velocity estimate
  JointLimits limits = wam_limits();
  double position_margin_rad = 0.05;                 // measured beyond a limit by more: fault; allowed [0, 0.2]
  WamDynamicsOptions dynamics;                       // gravity compensation model (hand payload, gravity)
  bool require_hand = true;
  double hand_mt_per_newton = 50;                    // hand puck MT units per N of grip (unverified)
  std::int64_t enumerate_timeout_ns = 1'000'000;     // per id
  std::int64_t wake_spacing_ns = 10'000'000, wake_quiet_ns = 1'000'000'000;
  std::int64_t ready_timeout_ns = 3'000'000'000;
};

// The hand as the driver last heard it. positions in the sim's order: spread F1, spread F2,
// inner F1..F3, distal F1..F3 (distal = inner / 3: the 125:375 gearing before breakaway; the
// pucks report no distal angle without secondary encoders).
struct HandState {
  Eigen::Matrix<double, 8, 1> positions = Eigen::Matrix<double, 8, 1>::Zero();
  std::array<int, 4> mode{0, 0, 0, 0};  // pucks 11-14
  std::array<int, 4> strain{0, 0, 0, 0};
  bool closing = false;                 // last command was a close
};

class WamDriver {
 public:
  // Throws std::invalid_argument naming an option out of range.
  WamDriver(CanBus& bus, WamDriverOptions options = {});

  void start();
  // Waits for the next cycle time on the bus clock (dispatching what arrives), then runs it.
  void run_cycle();
  // Runs cycles while the next is due at or before t_ns, then waits (listening) until t_ns.
  void run_until(std::int64_t t_ns);
  std::int64_t next_cycle_ns() const { return next_cycle_; }

  // Commands. Checked here again (defence in depth under the HAL's own checks): a target outside
  // the position limits or a speed beyond the velocity limits throws std::invalid_argument;
  // a torque beyond a limit is a fault.
  void move_joints(const Vector7d& q, double max_speed);
  // Streams a reference target (Cartesian moves re-solved every cycle): the reference follows
  // the stream's velocity (closing its lag in 20 ms) within the velocity limits and
  // max_acceleration, rather than stopping at each point as move_joints does.
  void set_target(const Vector7d& q);
  void command_torques(const Vector7d& tau);  // torque mode: tau + gravity compensation, until the next move
  void estop(const std::string& why);
  // Commands the arm safe (zero torques, pucks idle) and latches `why` as the fault, without
  // throwing: a host shutting down. Later calls throw WamFault as after any fault.
  void command_safe(const std::string& why) noexcept;
  // Re-times the first cycle one period from now: for a cycle thread that takes over after
  // start() (logic_error once a cycle has run; the missed-cycle watchdog applies from then on).
  void align_first_cycle();
  void hand_open();
  void hand_close(double force_limit_n);
  void hand_initialize();

  // State.
  const Vector7d& q() const { return q_; }
  const Vector7d& dq() const { return dq_; }
  const Vector7d& commanded_torques() const { return tau_; }  // N*m sent in the last cycle
  const Vector7d& target() const { return target_; }
  const Vector7d& reference() const { return reference_; }  // where the PD pulls this cycle
  bool at_target(double tolerance) const;
  // The reference has arrived at the target and stopped (not in torque mode): at_target() less
  // the measured tolerance.
  bool reference_at_target() const;
  int safety_mode() const { return safety_mode_; }
  bool active() const { return safety_mode_ == 2; }
  const HandState& hand() const { return hand_; }
  bool has_hand() const { return has_hand_; }
  const std::optional<std::string>& fault() const { return fault_; }
  std::int64_t now_ns() const { return bus_.now_ns(); }
  std::uint64_t cycles() const { return cycles_; }
  const WamDriverOptions& options() const { return options_; }
  const Transmission& transmission() const { return transmission_; }
  int puck_torque_limit() const { return puck_limit_; }

 private:
  [[noreturn]] void fail(const std::string& why);
  void check_fault() const;
  void dispatch(const CanFrame& f);
  std::optional<std::int32_t> get_property(int node, int property, std::int64_t timeout_ns);
  std::int32_t require_property(int node, int property, const char* name);
  void wait_until(std::int64_t t_ns);
  void read_positions(bool first);
  void poll();
  void send_torques(const Vector7d& tau);
  void check_watchdogs();
  void advance_reference(double dt);
  void reset_reference();

  CanBus& bus_;
  WamDriverOptions options_;
  WamDynamics dynamics_;
  Transmission transmission_ = Transmission::wam7();
  std::int64_t period_ns_;
  bool started_ = false, has_hand_ = false;
  std::optional<std::string> fault_;
  std::int64_t next_cycle_ = 0, last_heartbeat_ = 0;
  std::uint64_t cycles_ = 0;
  int puck_limit_ = kTorqueMax;
  int safety_mode_ = 1;
  // Per cycle position collection.
  std::array<std::optional<std::int32_t>, 8> counts_{};  // index = puck id
  bool collecting_ = false;
  // Outstanding property polls: node -> (property, sent at).
  struct Poll { int node, property; std::int64_t sent_ns; };
  std::vector<Poll> polls_;
  // A property answer awaited by get_property.
  int awaiting_node_ = -1, awaiting_property_ = -1;
  std::optional<std::int32_t> awaited_;
  Vector7d q_ = Vector7d::Zero(), dq_ = Vector7d::Zero(), tau_ = Vector7d::Zero();
  Vector7d reference_ = Vector7d::Zero(), reference_velocity_ = Vector7d::Zero(), reference_acceleration_ = Vector7d::Zero();
  Vector7d target_ = Vector7d::Zero();
  double max_speed_ = 1.0;
  bool streaming_ = false;                 // set_target (a path streamed cycle by cycle), not move_joints
  Vector7d streamed_ = Vector7d::Zero();   // the streamed target the reference saw last cycle
  std::optional<Vector7d> torque_command_;
  std::int64_t last_position_ns_ = 0, hand_command_ns_ = 0;
  HandState hand_;
};

}  // namespace grounded::hal::wam
