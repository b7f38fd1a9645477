#include "hal/wam/wam_robot.h"

#include <pthread.h>
#include <sched.h>
#include <time.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <thread>

#include "hal/kinematics/wam_kinematics.h"
#include "hal/wam/puck_emulator.h"
#include "hal/wam/sim_world_plant.h"
#include "hal/wam/socket_can_bus.h"
#include "hal/wam/udp_can_bus.h"

namespace grounded::hal::wam {

namespace {
constexpr double kIkPositionTolerance = 0.005;    // m, as the sim binding
constexpr double kIkOrientationTolerance = 0.05;  // rad

}  // namespace

// A straight-line move of the grasp point, re-solved every cycle along a smoothstep path.
struct WamRobot::LinearPath {
  Eigen::Isometry3d from = Eigen::Isometry3d::Identity(), to = Eigen::Isometry3d::Identity();
  double duration_s = 1;
  std::int64_t start_ns = 0;
  bool active = false;

  // The joint target for the cycle at cycle_ns (seeded by the driver's present target); ends
  // the path at its last point.
  Vector7d step(std::int64_t cycle_ns, const Vector7d& seed, const Eigen::Isometry3d& base_from_world, double grasp_offset) {
    const double x = std::clamp((cycle_ns - start_ns) * 1e-9 / duration_s, 0.0, 1.0);
    const double s = x * x * (3 - 2 * x);  // smoothstep: zero speed at both ends
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = (1 - s) * from.translation() + s * to.translation();
    pose.linear() = Eigen::Quaterniond(from.rotation()).slerp(s, Eigen::Quaterniond(to.rotation())).toRotationMatrix();
    sim::IkOptions o;
    o.max_iterations = 30;
    // Solved to well under a cycle's motion: with the default tolerances (0.1 mm, 1 mrad) a
    // converged seed comes back unchanged, and the slow ends of the path streamed as a staircase
    // (a step every few cycles), whose steps the driver's feedforward turned into torque spikes.
    o.position_tolerance = 1e-6;
    o.orientation_tolerance = 1e-5;
    const sim::IkResult r =
        sim::solve_ik(seed, base_from_world * pose, Eigen::Isometry3d(Eigen::Translation3d(0, 0, grasp_offset)), o);
    if (x >= 1.0) active = false;
    return r.q;
  }
};

// A command from the HAL side, applied by whoever runs the cycle before its next cycle.
struct WamRobot::Command {
  enum class Kind { Joints, Linear, Torques, HandOpen, HandClose } kind;
  Vector7d v = Vector7d::Zero();
  double x = 0;  // joint speed, path duration, grip force
  Eigen::Isometry3d from = Eigen::Isometry3d::Identity(), to = Eigen::Isometry3d::Identity();
};

struct WamRobot::Snapshot {
  Vector7d q = Vector7d::Zero(), dq = Vector7d::Zero(), tau = Vector7d::Zero(), target = Vector7d::Zero();
  bool reference_at_target = false, linear = false, active = false;
  HandState hand;
  std::optional<std::string> fault;
};

// The cycle thread and what it shares with the HAL side (threaded_cycle).
struct WamRobot::Cycle {
  std::mutex mutex;  // guards everything below it
  std::vector<Command> commands;
  Snapshot published;
  std::vector<ProprioSample> samples;
  CycleStats stats;
  bool stop = false, finished = false;
  std::thread thread;
};

// Applies one command to the driver (the thread's side, or a stepped robot's).
void WamRobot::apply(WamDriver& d, LinearPath& path, const Command& c) {
  switch (c.kind) {
    case Command::Kind::Joints:
      path.active = false;
      d.move_joints(c.v, c.x);
      break;
    case Command::Kind::Linear:
      path = LinearPath{c.from, c.to, c.x, d.next_cycle_ns(), true};
      break;
    case Command::Kind::Torques:
      path.active = false;
      d.command_torques(c.v);
      break;
    case Command::Kind::HandOpen: d.hand_open(); break;
    case Command::Kind::HandClose: d.hand_close(c.x); break;
  }
}

class WamRobot::WamArm : public Arm {
 public:
  WamArm(WamRobot& robot)
      : Arm(robot.config_.driver.limits), robot_(robot), kinematics_(arm_kinematics(robot.config_, limits())) {}

  JointState joint_state() const override {
    const Snapshot s = robot_.snapshot();
    return JointState{robot_.now_ns(), s.q, s.dq, s.tau};
  }
  Eigen::Isometry3d grasp_pose() const override { return pose_of(robot_.snapshot().q); }
  bool at_target(double tolerance) const override {
    const Snapshot s = robot_.snapshot();
    return !s.linear && s.reference_at_target && (s.q - s.target).cwiseAbs().maxCoeff() <= tolerance;
  }

 protected:
  std::optional<Eigen::VectorXd> inverse_kinematics(const Eigen::Isometry3d& target,
                                                    const Eigen::VectorXd* posture) const override {
    // Seeded by the driver's joint target (where the arm is going), within the driver's limits.
    const Eigen::VectorXd seed = posture ? *posture : Eigen::VectorXd(robot_.snapshot().target);
    const kinematics::IkSolution s = kinematics_.inverse(base_target(target), seed);
    if (!s.reached) return std::nullopt;
    return s.q;
  }
  void do_move_joints(const Eigen::VectorXd& q, double max_speed) override {
    robot_.post(Command{Command::Kind::Joints, Vector7d(q), max_speed});
  }
  void do_move_linear(const Eigen::Isometry3d& target, double duration_s) override {
    Command c{Command::Kind::Linear};
    c.from = grasp_pose();
    c.to = target;
    c.x = duration_s;
    robot_.post(c);
  }
  void do_command_torques(const Eigen::VectorXd& tau) override { robot_.post(Command{Command::Kind::Torques, Vector7d(tau)}); }

 private:
  Eigen::Isometry3d base_target(const Eigen::Isometry3d& world_target) const {
    return robot_.config_.world_from_base.inverse() * world_target;
  }
  Eigen::Isometry3d pose_of(const Vector7d& q) const {
    return robot_.config_.world_from_base * sim::WamModel::forward(q)[7] *
           Eigen::Isometry3d(Eigen::Translation3d(0, 0, robot_.config_.grasp_offset_m));
  }
  // The WAM's chain to the grasp point within the driver's (possibly narrowed) limits.
  static kinematics::ChainKinematics arm_kinematics(const WamRobotConfig& c, const JointLimits& limits) {
    kinematics::IkOptions o;
    o.accept_position = kIkPositionTolerance;
    o.accept_orientation = kIkOrientationTolerance;
    return kinematics::wam_kinematics(Eigen::Isometry3d(Eigen::Translation3d(0, 0, c.grasp_offset_m)), limits.lower,
                                      limits.upper, o);
  }
  WamRobot& robot_;
  kinematics::ChainKinematics kinematics_;
};

class WamRobot::WamHand : public Hand {
 public:
  WamHand(WamRobot& robot, double max_force) : Hand(max_force), robot_(robot) {}
  bool settled() const override {
    const HandState h = robot_.snapshot().hand;
    for (int k = 0; k < 3; ++k)
      if (h.mode[k] == mode::TRAPEZOIDAL || h.mode[k] == mode::VELOCITY) return false;
    return true;
  }
  // As the sim binding: closing, and at least two inner joints 20 degrees or more short of their
  // 140-degree closed limit (meaningful once settled(), as hal::Hand says).
  bool grasp_succeeded() const override {
    const HandState h = robot_.snapshot().hand;
    if (!h.closing) return false;
    int stalled = 0;
    for (int i = 2; i <= 4; ++i) stalled += h.positions[i] < 120.0 * M_PI / 180.0 ? 1 : 0;
    return stalled >= 2;
  }
  Eigen::VectorXd joint_positions() const override { return robot_.snapshot().hand.positions; }

 protected:
  void do_open() override { robot_.post(Command{Command::Kind::HandOpen}); }
  void do_grasp(double force_limit_n) override { robot_.post(Command{Command::Kind::HandClose, Vector7d::Zero(), force_limit_n}); }

 private:
  WamRobot& robot_;
};

WamRobot::WamRobot(CanBus& bus, WamRobotConfig config)
    : config_(std::move(config)), driver_(bus, config_.driver), path_(std::make_unique<LinearPath>()) {
  if (!std::isfinite(config_.grasp_offset_m) || config_.grasp_offset_m < 0 || config_.grasp_offset_m > 0.5)
    throw std::invalid_argument("WamRobotConfig: grasp_offset_m must be in [0, 0.5]");
  if (config_.realtime_priority < 0 || config_.realtime_priority > 99)
    throw std::invalid_argument("WamRobotConfig: realtime_priority must be in [0, 99]");
  driver_.start();
  t0_ = bus.now_ns();
  arm_ = std::make_unique<WamArm>(*this);
  hand_ = std::make_unique<WamHand>(*this, config_.hand_max_force_n);
  proprio_ = std::make_unique<BufferedSensor<Proprioception, ProprioSample>>(config_.sample_buffer_capacity,
                                                                              1.0 / config_.driver.period_s);
  if (config_.threaded_cycle) start_cycle_thread();
}

WamRobot::~WamRobot() {
  if (!cycle_) return;
  {
    std::lock_guard<std::mutex> g(cycle_->mutex);
    cycle_->stop = true;
  }
  cycle_->thread.join();
  driver_.command_safe("the host stopped (robot closed)");
  const CycleStats s = cycle_->stats;
  char line[200];
  std::snprintf(line, sizeof line, "wam: cycle thread ran %llu cycles, %llu overruns (woken > %.2f ms late), worst lateness %.3f ms%s",
                static_cast<unsigned long long>(s.cycles), static_cast<unsigned long long>(s.overruns),
                config_.driver.period_s * 250, s.worst_lateness_ns * 1e-6, s.realtime ? "" : " (not real-time)");
  // Late cycles are the operator's business even under --quiet: the arm's commands went out late.
  log(s.overruns > 0 ? RobotLogLevel::Warning : RobotLogLevel::Note, line);
}

void WamRobot::log(RobotLogLevel level, const std::string& line) const {
  if (config_.log) config_.log(level, line);
  else std::fprintf(stderr, "%s%s\n", level == RobotLogLevel::Warning ? "warning: " : "", line.c_str());
}

WamRobot::Snapshot WamRobot::snapshot() const {
  if (!cycle_) return snapshot_of_driver();
  std::lock_guard<std::mutex> g(cycle_->mutex);
  return cycle_->published;
}

void WamRobot::post(const Command& c) {
  if (!cycle_) {
    apply(driver_, *path_, c);
    return;
  }
  std::lock_guard<std::mutex> g(cycle_->mutex);
  if (cycle_->published.fault) throw WamFault("WAM driver stopped after a fault: " + *cycle_->published.fault);
  cycle_->commands.push_back(c);
  // The HAL's own view changes at once (as on a stepped robot): a joint move is not at target,
  // a path is running, the hand is moving.
  Snapshot& p = cycle_->published;
  if (c.kind == Command::Kind::Joints) p.target = c.v, p.reference_at_target = false, p.linear = false;
  if (c.kind == Command::Kind::Linear) p.linear = true, p.reference_at_target = false;
  if (c.kind == Command::Kind::Torques) p.reference_at_target = false, p.linear = false;
  if (c.kind == Command::Kind::HandOpen || c.kind == Command::Kind::HandClose) {
    for (int k = 0; k < 3; ++k) p.hand.mode[k] = mode::TRAPEZOIDAL;
    p.hand.closing = c.kind == Command::Kind::HandClose;
  }
}

CycleStats WamRobot::cycle_stats() const {
  if (!cycle_) return {};
  std::lock_guard<std::mutex> g(cycle_->mutex);
  return cycle_->stats;
}

Arm& WamRobot::arm() { return *arm_; }
Hand& WamRobot::hand() { return *hand_; }
Proprioception& WamRobot::proprioception() { return *proprio_; }
Camera* WamRobot::camera(int index) {
  if (index < 0 || index > 1) throw std::invalid_argument("WamRobot::camera: index " + std::to_string(index) + " is not 0 or 1");
  return nullptr;
}
std::int64_t WamRobot::now_ns() const { return driver_.now_ns() - t0_; }
std::int64_t WamRobot::tick_ns() const { return std::llround(config_.driver.period_s * 1e9); }

void WamRobot::advance_ns(std::int64_t ns) {
  if (cycle_) {
    // The thread runs the cycles; this side waits, collecting what they measured.
    const std::int64_t end = driver_.now_ns() + ns;
    for (;;) {
      std::vector<ProprioSample> samples;
      std::optional<std::string> fault;
      {
        std::lock_guard<std::mutex> g(cycle_->mutex);
        samples.swap(cycle_->samples);
        fault = cycle_->published.fault;
      }
      for (ProprioSample& s : samples) {
        s.time_ns -= t0_;
        proprio_->push(std::move(s));
      }
      if (fault) throw WamFault("WAM fault: " + *fault);
      const std::int64_t now = driver_.now_ns();
      if (now >= end) return;
      const std::int64_t nap = std::min<std::int64_t>(end - now, tick_ns());
      std::this_thread::sleep_for(std::chrono::nanoseconds(nap));
    }
  }
  const std::int64_t end = driver_.now_ns() + ns;
  while (driver_.next_cycle_ns() <= end) {
    if (path_->active) driver_.set_target(path_->step(driver_.next_cycle_ns(), driver_.target(), config_.world_from_base.inverse(), config_.grasp_offset_m));
    driver_.run_cycle();
    proprio_->push(ProprioSample{now_ns(), driver_.q(), driver_.dq(), driver_.commanded_torques(), driver_.hand().positions});
  }
  driver_.run_until(end);
}

void WamRobot::start_cycle_thread() {
  cycle_ = std::make_unique<Cycle>();
  cycle_->published = snapshot_of_driver();
  cycle_->thread = std::thread([this] { cycle_loop(); });
}

WamRobot::Snapshot WamRobot::snapshot_of_driver() const {
  Snapshot s;
  s.q = driver_.q(), s.dq = driver_.dq(), s.tau = driver_.commanded_torques(), s.target = driver_.target();
  s.reference_at_target = driver_.reference_at_target();
  s.linear = path_->active;
  s.active = driver_.active();
  s.hand = driver_.hand();
  s.fault = driver_.fault();
  return s;
}

void WamRobot::cycle_loop() {
  // The thread never waits for the HAL side: it only try_locks the exchange (a caller descheduled
  // while holding it would otherwise hold the real-time cycle with it, priority inversion). What
  // it could not hand over (samples, statistics, the snapshot) waits for the next cycle that gets
  // the lock; commands posted meanwhile are applied one cycle later.
  Cycle& c = *cycle_;
  const std::int64_t period = tick_ns();
  std::vector<Command> commands;
  std::vector<ProprioSample> samples;
  CycleStats stats;
  if (config_.realtime_priority > 0) {
    sched_param p{};
    p.sched_priority = config_.realtime_priority;
    const int e = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p);
    stats.realtime = e == 0;
    if (e != 0)
      log(RobotLogLevel::Warning, "wam: SCHED_FIFO " + std::to_string(config_.realtime_priority) + " not permitted (" +
                                      std::strerror(e) + "): the 500 Hz cycle thread runs at normal priority");
  }
  try {
    driver_.align_first_cycle();  // the first deadline one period after the thread took over
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> g(c.mutex);
    c.published.fault = e.what();
    c.finished = true;
    return;
  }
  try {
    for (;;) {
      const std::int64_t due = driver_.next_cycle_ns();
      // steady_clock is CLOCK_MONOTONIC: sleep to the absolute deadline, not for a duration.
      const timespec at{static_cast<time_t>(due / 1'000'000'000), static_cast<long>(due % 1'000'000'000)};
      while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &at, nullptr) == EINTR) {
      }
      const std::int64_t late = driver_.now_ns() - due;
      ++stats.cycles;
      if (late > period / 4) ++stats.overruns;
      stats.worst_lateness_ns = std::max(stats.worst_lateness_ns, late);
      std::unique_lock<std::mutex> lock(c.mutex, std::try_to_lock);
      if (lock.owns_lock()) {
        if (c.stop) break;
        commands.swap(c.commands);
        lock.unlock();
      }
      for (const Command& cmd : commands) apply(driver_, *path_, cmd);
      commands.clear();
      if (path_->active)
        driver_.set_target(path_->step(driver_.next_cycle_ns(), driver_.target(), config_.world_from_base.inverse(),
                                       config_.grasp_offset_m));
      driver_.run_cycle();  // the missed-cycle watchdog is the driver's: more than a period late -> safe
      const Snapshot s = snapshot_of_driver();
      samples.push_back(ProprioSample{driver_.now_ns(), s.q, s.dq, s.tau, s.hand.positions});
      lock.try_lock();
      if (!lock.owns_lock()) continue;
      // Commands posted since the swap already changed the HAL's view; keep it until applied.
      if (c.commands.empty()) c.published = s;
      else c.published.q = s.q, c.published.dq = s.dq, c.published.tau = s.tau, c.published.active = s.active;
      for (ProprioSample& p : samples) c.samples.push_back(std::move(p));
      samples.clear();
      c.stats = stats;
    }
  } catch (const std::exception& e) {
    // A fault (the driver already commanded the arm safe) or a refused command: stop here.
    driver_.command_safe(e.what());
    std::lock_guard<std::mutex> g(c.mutex);
    c.published.fault = driver_.fault() ? *driver_.fault() : std::string(e.what());
    for (ProprioSample& p : samples) c.samples.push_back(std::move(p));
    c.stats = stats;
    c.finished = true;
    return;
  }
  std::lock_guard<std::mutex> g(c.mutex);
  c.stats = stats;
  c.finished = true;
}

bool WamRobot::wait_for_activation(double timeout_s) {
  const std::int64_t end = driver_.now_ns() + std::llround(timeout_s * 1e9);
  while (!snapshot().active) {
    if (driver_.now_ns() >= end) return false;
    advance_ns(tick_ns());
  }
  return true;
}

namespace {
struct EmulatedRig {
  VirtualCanBus bus;
  RigidArmPlant plant;
  PuckEmulator emulator{bus, plant};
};
struct EmulatedWorldRig {
  explicit EmulatedWorldRig(sim::World& world) : plant(world), emulator(bus, plant, {}, &plant) {}
  VirtualCanBus bus;
  SimWorldPlant plant;
  PuckEmulator emulator;
};
// Starts the robot on the rig's bus, presses the emulated pendant's Shift-Activate.
template <typename Rig>
std::unique_ptr<Robot> start_emulated(std::shared_ptr<Rig> rig) {
  auto robot = std::make_unique<WamRobot>(rig->bus);
  robot->keep_alive(rig);
  rig->emulator.shift_activate();
  if (!robot->wait_for_activation(0.1)) throw WamFault("make_wam_robot: the emulated safety module did not activate");
  return robot;
}
}  // namespace

std::unique_ptr<Robot> make_emulated_wam_robot(sim::World& world) {
  return start_emulated(std::make_shared<EmulatedWorldRig>(world));
}

namespace {
// "udp:127.0.0.1:PORT" -> PORT; std::invalid_argument naming the part that is wrong.
int udp_port_of(const std::string& spec) {
  const std::string rest = spec.substr(4);
  const auto colon = rest.rfind(':');
  const std::string usage = " (want wam:udp:127.0.0.1:PORT, the port grounded-wam-emulator --udp listens on)";
  if (colon == std::string::npos) throw std::invalid_argument("wam:" + spec + ": no port" + usage);
  const std::string host = rest.substr(0, colon), port = rest.substr(colon + 1);
  if (host != "127.0.0.1" && host != "localhost")
    throw std::invalid_argument("wam:" + spec + ": host '" + host + "': CAN over UDP runs on loopback only" + usage);
  int p = 0;
  if (port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos || (p = std::stoi(port)) < 1 ||
      p > 65535)
    throw std::invalid_argument("wam:" + spec + ": port '" + port + "' is not in 1..65535" + usage);
  return p;
}
}  // namespace

std::unique_ptr<Robot> make_wam_robot(const std::string& spec, RobotLog log) {
  if (spec.empty()) throw std::invalid_argument("make_wam_robot: empty spec (want \"emulated\", \"udp:127.0.0.1:PORT\" or a CAN interface such as \"can0\")");
  if (spec == "emulated") return start_emulated(std::make_shared<EmulatedRig>());
  WamRobotConfig c;
  c.threaded_cycle = true;  // wall-clock buses: the cycle on its own thread
  c.log = std::move(log);
  if (spec.rfind("udp:", 0) == 0) {
    const int port = udp_port_of(spec);
    auto bus = std::make_shared<UdpCanBus>(UdpCanBusOptions{.local_port = 0, .remote_port = port, .learn_remote = false});
    auto robot = std::make_unique<WamRobot>(*bus, c);
    robot->keep_alive(bus);
    if (!robot->wait_for_activation(5.0))
      throw WamFault("wam:" + spec + ": the emulated WAM did not activate within 5 s of start-up (grounded-wam-emulator "
                     "presses Shift-Activate after the host's start-up unless started with --no-activate)");
    return robot;
  }
  auto bus = std::make_shared<SocketCanBus>(spec);
  auto robot = std::make_unique<WamRobot>(*bus, c);
  robot->keep_alive(bus);
  return robot;
}

}  // namespace grounded::hal::wam
