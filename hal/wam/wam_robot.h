// The `wam` binding of the HAL (issue 8): hal::Robot over a WamDriver on any CanBus, so that the
// behaviours written against the HAL drive a real Barrett WAM + BarrettHand (SocketCAN) or the
// puck emulator (virtual bus) unchanged.
//
// Arm: joint state from the driver's 500 Hz cycle (tau = the commanded joint torques: the WAM
// has no joint torque sensors); grasp pose by forward kinematics (sim::WamModel) of the measured
// joints, the grasp point 0.12 m out of the palm; IK = hal::kinematics (Orocos KDL) within the
// driver's limits, seeded by the driver's joint target, as the sim binding (unreachable: no
// in-limit solution within 5 mm / 0.05 rad); straight-line moves re-solve sim::solve_ik every
// cycle along a smoothstep path, as the sim does, their end checked by the HAL's IK first.
// Hand: the driver's hand commands; joint_positions in the sim's order (HandState).
// Proprioception: one sample per cycle. No cameras or microphone (nullptr): the WAM's own bus
// carries none.
//
// Clock: now_ns() = bus clock - the time start-up finished. A driver fault surfaces as WamFault
// from wait() (and every later command), the arm already commanded safe.
//
// Who runs the 500 Hz cycle:
//   - stepped (default; wam:emulated): wait() runs the driver's cycles on the caller's thread, on
//     the virtual bus's simulated clock: deterministic, bit-identical for a seed;
//   - threaded (`threaded_cycle`; the wall-clock buses, UDP and SocketCAN): a dedicated thread
//     sleeps to absolute CLOCK_MONOTONIC deadlines (clock_nanosleep), one every period, under
//     SCHED_FIFO where permitted (else one warning line to the config's log), whatever the caller does.
//     The HAL side never touches the driver: its commands go into a mutex-protected queue that the
//     thread applies at the start of the next cycle (straight-line paths are re-solved there,
//     cycle by cycle), and it reads the snapshot the thread publishes after every cycle (joint
//     state, hand, safety mode, fault) and the samples queued since. wait() sleeps; a caller busy
//     for seconds only delays its own next command. A cycle woken more than a quarter period late
//     is an overrun (counted, cycle_stats()); one more than a period late trips the driver's
//     missed-cycle watchdog: arm commanded safe, WamFault. The destructor commands the arm safe
//     (zero torques, pucks idle), stops the thread and gives its cycle statistics to the log.
// Not thread-safe itself (one caller thread).
#pragma once
#include <memory>
#include <string>

#include "hal/interfaces/robot.h"
#include "hal/wam/wam_driver.h"
#include "sim/world/world.h"

namespace grounded::hal::wam {

struct WamRobotConfig {
  WamDriverOptions driver;
  // Where the WAM's base sits in the world: the sim's right arm mount, so that behaviours and
  // marks given in the sim's world frame mean the same place.
  Eigen::Isometry3d world_from_base = Eigen::Isometry3d(Eigen::Translation3d(0.0, -0.22, 0.40));
  double grasp_offset_m = 0.12;   // grasp point along the palm's z (frame 7)
  double hand_max_force_n = 20.0;
  std::size_t sample_buffer_capacity = 100000;
  bool threaded_cycle = false;  // run the cycle on its own thread at wall-clock deadlines (see above)
  int realtime_priority = 50;   // SCHED_FIFO priority of that thread (0: do not ask for real time)
  RobotLog log;                 // the driver's lines (see robot.h); empty: stderr
};

// What the cycle thread measured (all zero when the cycle is stepped by wait()).
struct CycleStats {
  std::uint64_t cycles = 0;
  std::uint64_t overruns = 0;          // cycles woken more than a quarter period late
  std::int64_t worst_lateness_ns = 0;  // latest wake-up after a deadline
  bool realtime = false;               // SCHED_FIFO granted
};

class WamRobot : public Robot {
 public:
  // Starts the driver on `bus` (WamFault if the bus does not answer as a WAM). The bus must
  // outlive the robot.
  explicit WamRobot(CanBus& bus, WamRobotConfig config = {});
  ~WamRobot() override;

  Arm& arm() override;
  Hand& hand() override;
  Proprioception& proprioception() override;
  RgbdCamera* rgbd() override { return nullptr; }
  Camera* camera(int index) override;
  Microphone* microphone() override { return nullptr; }
  std::int64_t now_ns() const override;

  // The driver itself: for a stepped robot (tests, EmulatedWamRobot). With a cycle thread it
  // belongs to that thread; read state through arm(), hand() and cycle_stats() instead.
  WamDriver& driver() { return driver_; }
  bool threaded() const { return cycle_ != nullptr; }
  CycleStats cycle_stats() const;
  // Waits (running cycles) until the safety module is ACTIVE; false on timeout.
  bool wait_for_activation(double timeout_s);
  // Keeps `owned` alive as long as the robot (make_wam_robot's bus and emulator).
  void keep_alive(std::shared_ptr<void> owned) { owned_ = std::move(owned); }
  // Runs driver cycles for exactly `ns` of bus time (what wait() does, without its rounding
  // through seconds): for a composite robot that keeps its own clock (EmulatedWamRobot).
  void run_for_ns(std::int64_t ns) { advance_ns(ns); }

 protected:
  void advance_ns(std::int64_t ns) override;
  std::int64_t tick_ns() const override;

 private:
  class WamArm;
  class WamHand;
  struct Cycle;
  struct Snapshot;
  struct LinearPath;
  struct Command;
  Snapshot snapshot() const;  // the driver's state, directly or as the cycle thread last published it
  Snapshot snapshot_of_driver() const;
  void post(const Command& c);  // applied now (stepped) or before the thread's next cycle
  static void apply(WamDriver& d, LinearPath& path, const Command& c);
  void start_cycle_thread();
  void cycle_loop();
  void log(RobotLogLevel level, const std::string& line) const;  // to config_.log, else stderr
  std::shared_ptr<void> owned_;  // first member: destroyed last
  WamRobotConfig config_;
  WamDriver driver_;
  std::int64_t t0_ = 0;
  std::unique_ptr<WamArm> arm_;
  std::unique_ptr<WamHand> hand_;
  std::unique_ptr<BufferedSensor<Proprioception, ProprioSample>> proprio_;
  std::unique_ptr<LinearPath> path_;  // the straight-line move in progress (the cycle's side)
  std::unique_ptr<Cycle> cycle_;      // threaded_cycle only
};

// The binding's factory for `--hal wam:<spec>`: "emulated" = virtual bus + puck emulator (rigid
// arm plant at the ready pose, hand, the pendant's Shift-Activate pressed after start-up; the
// cycle stepped by wait()); "udp:127.0.0.1:PORT" = CAN over UDP to a grounded-wam-emulator
// process on that port (threaded cycle; waits up to 5 s for its Shift-Activate); anything else
// names a SocketCAN interface ("can0", threaded cycle), whose operator presses Shift-Activate.
// Throws std::invalid_argument for an empty spec or a bad udp host/port (naming it),
// CanBusError if the interface cannot be opened, WamFault if the WAM does not start. The driver's
// lines go to `log` (empty: stderr).
std::unique_ptr<Robot> make_wam_robot(const std::string& spec, RobotLog log = {});

// "emulated" inside a simulation the caller owns (a session whose experimenter resets `world`):
// the same stack, with the puck emulator's arm and hand in the world (SimWorldPlant), activated
// like make_wam_robot("emulated"). The world must outlive the robot. Throws as make_wam_robot.
std::unique_ptr<Robot> make_emulated_wam_robot(sim::World& world);

}  // namespace grounded::hal::wam
