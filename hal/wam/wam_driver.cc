#include "hal/wam/wam_driver.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace grounded::hal::wam {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr int kMinMotorFirmware = 175, kMinSafetyFirmware = 61;
constexpr double kInnerRatio = 125.0, kSpreadRatio = 17.5;
constexpr double kStreamLag_s = 0.02;  // a streamed reference closes what it lags with this time constant

std::string ms(std::int64_t ns) {
  std::ostringstream s;
  s << ns / 1e6 << " ms";
  return s.str();
}
void require_range(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("WamDriverOptions: " + what);
}
}  // namespace

WamDriver::WamDriver(CanBus& bus, WamDriverOptions options)
    : bus_(bus), options_(std::move(options)), dynamics_(options_.dynamics) {
  const WamDriverOptions& o = options_;
  require_range(o.period_s >= 0.001 && o.period_s <= 0.004, "period_s must be in [0.001, 0.004]");
  period_ns_ = std::llround(o.period_s * 1e9);
  require_range(o.reply_timeout_ns > 0 && o.reply_timeout_ns < period_ns_, "reply_timeout_ns must be in (0, period)");
  require_range(o.late_cycle_periods >= 1 && o.late_cycle_periods <= 5, "late_cycle_periods must be in [1, 5]");
  require_range(o.heartbeat_timeout_ns > 0 && o.heartbeat_timeout_ns <= 500'000'000, "heartbeat_timeout_ns must be in (0, 500 ms]");
  require_range(o.property_timeout_ns > 0 && o.property_timeout_ns <= 200'000'000, "property_timeout_ns must be in (0, 200 ms]");
  require_range(o.poll_every_cycles >= 4 && o.poll_every_cycles <= 50, "poll_every_cycles must be in [4, 50]");
  require_range(o.kp.allFinite() && o.kd.allFinite() && (o.kp.array() >= 0).all() && (o.kd.array() >= 0).all(),
                "kp and kd must be finite and >= 0");
  require_range(o.max_acceleration > 0 && o.max_acceleration <= 50, "max_acceleration must be in (0, 50] rad/s^2");
  require_range(o.velocity_filter_rad_s > 0 && std::isfinite(o.velocity_filter_rad_s), "velocity_filter_rad_s must be > 0");
  require_range(o.position_margin_rad >= 0 && o.position_margin_rad <= 0.2, "position_margin_rad must be in [0, 0.2]");
  require_range(o.limits.dof() == 7, "limits must have 7 joints");
  LimitChecker check(o.limits);  // throws for inconsistent limits
  // Limits may be narrowed, never widened beyond the WAM's.
  const JointLimits w = wam_limits();
  for (int i = 0; i < 7; ++i)
    require_range(o.limits.lower[i] >= w.lower[i] && o.limits.upper[i] <= w.upper[i] &&
                      o.limits.max_velocity[i] <= w.max_velocity[i] && o.limits.max_torque[i] <= w.max_torque[i],
                  "limits of joint " + std::to_string(i + 1) + " are wider than the WAM's (hal::wam_limits())");
  require_range(o.hand_mt_per_newton > 0 && std::isfinite(o.hand_mt_per_newton), "hand_mt_per_newton must be > 0");
  require_range(o.enumerate_timeout_ns > 0 && o.wake_spacing_ns >= 0 && o.wake_quiet_ns >= 0 && o.ready_timeout_ns > 0,
                "start-up times must be >= 0 (timeouts > 0)");
}

void WamDriver::check_fault() const {
  if (fault_) throw WamFault("WAM driver stopped after a fault: " + *fault_);
}

void WamDriver::fail(const std::string& why) {
  if (!fault_) {
    fault_ = why;
    // Commanded safe: zero torques, then every arm puck idle (the pucks brake). Best effort: the
    // bus itself may be what failed.
    try {
      bus_.send(encode_torques(kGroupLowerTorque, {0, 0, 0, 0}));
      bus_.send(encode_torques(kGroupUpperTorque, {0, 0, 0, 0}));
      bus_.send(encode_set(kHost, kGroupWam, true, prop::MODE, mode::IDLE));
    } catch (const CanBusError&) {
    }
    tau_.setZero();
  }
  throw WamFault("WAM fault: " + *fault_);
}

void WamDriver::wait_until(std::int64_t t_ns) {
  while (auto f = bus_.receive(t_ns)) dispatch(*f);
}

void WamDriver::dispatch(const CanFrame& f) {
  if (f.id == kSafetyHeartbeatId) {
    last_heartbeat_ = bus_.now_ns();
    return;
  }
  const Address a = decode_id(f.id);
  if (a.from == kHost) return;
  auto settle_poll = [&](int node, int property) -> std::optional<std::int64_t> {
    for (auto it = polls_.begin(); it != polls_.end(); ++it)
      if (it->node == node && it->property == property) {
        const std::int64_t sent = it->sent_ns;
        polls_.erase(it);
        return sent;
      }
    return std::nullopt;
  };
  if (a.to_group && a.to == kGroupPositionReply) {
    PositionReply r;
    try {
      r = decode_position_reply(f);
    } catch (const std::invalid_argument& e) {
      fail("corrupt position reply from puck " + std::to_string(a.from) + ": " + e.what());
    }
    if (a.from >= kFirstArmPuck && a.from <= kLastArmPuck) {
      if (!collecting_)
        fail("late position reply from puck " + std::to_string(a.from) + " (after its cycle's " + ms(options_.reply_timeout_ns) +
             " deadline): " + to_string(f));
      if (!counts_[a.from]) counts_[a.from] = r.primary;
    } else if (a.from >= kFirstHandPuck && a.from <= kLastHandPuck) {
      settle_poll(a.from, prop::P);
      const double cts = 4096;
      const double angle = r.primary * 2 * kPi / cts / (a.from == kLastHandPuck ? kSpreadRatio : kInnerRatio);
      if (a.from == kLastHandPuck) {
        hand_.positions[0] = hand_.positions[1] = angle;
      } else {
        const int k = a.from - kFirstHandPuck;
        hand_.positions[2 + k] = angle;
        hand_.positions[5 + k] = angle / 3;
      }
    }
    return;
  }
  if (a.to_group && a.to == kGroupPropertyReply) {
    PropertyMessage m;
    try {
      m = decode_property(f);
    } catch (const std::invalid_argument& e) {
      fail("corrupt property reply from node " + std::to_string(a.from) + ": " + e.what());
    }
    if (!m.is_set) fail("corrupt property reply from node " + std::to_string(a.from) + " (no value): " + to_string(f));
    if (a.from == awaiting_node_ && m.property == awaiting_property_) awaited_ = m.value;
    const std::optional<std::int64_t> sent = settle_poll(a.from, m.property);
    if (a.from == kSafetyModule && m.property == prop::SAFETY_MODE && started_) {
      if (m.value == 0) fail("E-stop: the safety module reports E-STOP");
      if (m.value == 2 && safety_mode_ != 2) reset_reference();  // activation never jumps
      safety_mode_ = m.value;
    }
    if (a.from >= kFirstHandPuck && a.from <= kLastHandPuck && sent && *sent >= hand_command_ns_) {
      const int k = a.from - kFirstHandPuck;
      if (m.property == prop::MODE) hand_.mode[k] = m.value;
      if (m.property == prop::SG) hand_.strain[k] = m.value;
    }
    return;
  }
  if (a.from == kSafetyModule && a.to_group && a.to == kGroupWam) {
    // The safety module switching the pucks: torque on (activated) or off (idle / E-stop).
    PropertyMessage m;
    try {
      m = decode_property(f);
    } catch (const std::invalid_argument& e) {
      fail("corrupt frame from the safety module: " + std::string(e.what()));
    }
    if (m.is_set && m.property == prop::MODE && started_) {
      if (m.value == mode::TORQUE && safety_mode_ != 2) {
        reset_reference();
        safety_mode_ = 2;
      } else if (m.value == mode::IDLE && safety_mode_ == 2) {
        safety_mode_ = 1;  // the next MODE poll tells IDLE from E-STOP
      }
    }
  }
}

std::optional<std::int32_t> WamDriver::get_property(int node, int property, std::int64_t timeout_ns) {
  awaiting_node_ = node, awaiting_property_ = property;
  awaited_.reset();
  bus_.send(encode_get(kHost, node, false, property));
  const std::int64_t deadline = bus_.now_ns() + timeout_ns;
  while (!awaited_) {
    auto f = bus_.receive(deadline);
    if (!f) break;
    dispatch(*f);
  }
  awaiting_node_ = awaiting_property_ = -1;
  return awaited_;
}

std::int32_t WamDriver::require_property(int node, int property, const char* name) {
  const auto v = get_property(node, property, options_.property_timeout_ns);
  if (!v)
    fail("start: node " + std::to_string(node) + " did not answer GET " + name + " within " + ms(options_.property_timeout_ns));
  return *v;
}

void WamDriver::start() {
  if (started_) throw std::logic_error("WamDriver::start: already started");
  check_fault();
  // 1. Enumeration.
  std::array<std::optional<std::int32_t>, 32> stat{};
  for (int id = 1; id <= 31; ++id) stat[id] = get_property(id, prop::STAT, options_.enumerate_timeout_ns);
  std::string found;
  for (int id = 1; id <= 31; ++id)
    if (stat[id]) found += " " + std::to_string(id);
  if (found.empty()) found = " none";
  std::vector<int> required{1, 2, 3, 4, 5, 6, 7, kSafetyModule};
  for (int id : required)
    if (!stat[id])
      fail("start: " + std::string(id == kSafetyModule ? "the safety module (id 10)" : "puck " + std::to_string(id)) +
           " did not answer on " + bus_.describe() + " (ids found:" + found + "); check power, cable and termination");
  has_hand_ = true;
  for (int id = kFirstHandPuck; id <= kLastHandPuck; ++id) has_hand_ = has_hand_ && stat[id].has_value();
  if (options_.require_hand && !has_hand_) fail("start: the BarrettHand's pucks 11-14 did not all answer (ids found:" + found + ")");
  // 2. Wake-up: STAT = READY to every puck in RESET, 10 ms apart; then 1 s without traffic.
  std::vector<int> pucks{1, 2, 3, 4, 5, 6, 7};
  if (has_hand_) pucks.insert(pucks.end(), {11, 12, 13, 14});
  bool woke = false;
  for (int id : pucks)
    if (*stat[id] == stat::RESET) {
      bus_.send(encode_set(kHost, id, false, prop::STAT, stat::READY));
      wait_until(bus_.now_ns() + options_.wake_spacing_ns);
      woke = true;
    }
  if (woke) wait_until(bus_.now_ns() + options_.wake_quiet_ns);
  const std::int64_t ready_deadline = bus_.now_ns() + options_.ready_timeout_ns;
  for (int id : pucks) {
    for (;;) {
      const auto s = get_property(id, prop::STAT, options_.property_timeout_ns);
      if (s && *s == stat::READY) break;
      if (bus_.now_ns() >= ready_deadline)
        fail("start: puck " + std::to_string(id) + " did not become READY within " + ms(options_.ready_timeout_ns) + " of wake-up");
    }
  }
  // 3. Properties.
  for (int id : pucks) {
    const std::int32_t vers = require_property(id, prop::VERS, "VERS");
    if (vers < kMinMotorFirmware)
      fail("start: puck " + std::to_string(id) + " firmware VERS " + std::to_string(vers) +
           " is older than 175, whose property table this driver speaks");
  }
  for (int id = 1; id <= 7; ++id) {
    transmission_.cts[id - 1] = require_property(id, prop::CTS, "CTS");
    transmission_.ipnm[id - 1] = require_property(id, prop::IPNM, "IPNM");
  }
  try {
    transmission_.validate();
  } catch (const std::invalid_argument& e) {
    fail(std::string("start: the pucks report an unusable CTS or IPNM: ") + e.what());
  }
  const std::int32_t svers = require_property(kSafetyModule, prop::VERS, "VERS");
  if (svers < kMinSafetyFirmware)
    fail("start: safety module firmware VERS " + std::to_string(svers) + " is older than 61");
  if (require_property(kSafetyModule, prop::ZERO, "ZERO") != 1)
    fail("start: the WAM is not zeroed (safety module ZERO = 0): zero it at the home pose with Barrett's tools first");
  puck_limit_ = std::clamp<std::int32_t>(require_property(kSafetyModule, prop::TL1, "TL1"), 1, kTorqueMax);
  safety_mode_ = require_property(kSafetyModule, prop::SAFETY_MODE, "MODE");
  if (safety_mode_ == 0) fail("start: the safety module is in E-STOP: release the E-stop and press Shift-Idle");
  if (safety_mode_ == 2) {
    // Left active by an earlier host: idle it, so that torque flows only after this host's
    // pucks are set up and the operator presses Shift-Activate again.
    bus_.send(encode_set(kHost, kSafetyModule, false, prop::SAFETY_MODE, 1));
    safety_mode_ = 1;
  }
  // 4. Arm pucks idle until the safety module activates them; first positions.
  bus_.send(encode_set(kHost, kGroupWam, true, prop::MODE, mode::IDLE));
  last_heartbeat_ = bus_.now_ns();
  read_positions(true);
  reset_reference();
  started_ = true;
  next_cycle_ = bus_.now_ns() + period_ns_;
}

void WamDriver::read_positions(bool first) {
  counts_.fill(std::nullopt);
  collecting_ = true;
  const std::int64_t deadline = bus_.now_ns() + options_.reply_timeout_ns;
  bus_.send(encode_get(kHost, kGroupWam, true, prop::P));
  auto all = [&] {
    for (int id = 1; id <= 7; ++id)
      if (!counts_[id]) return false;
    return true;
  };
  while (!all()) {
    auto f = bus_.receive(deadline);
    if (!f) break;
    dispatch(*f);
  }
  collecting_ = false;
  for (int id = 1; id <= 7; ++id)
    if (!counts_[id]) {
      std::string answered;
      for (int k = 1; k <= 7; ++k)
        if (counts_[k]) answered += " " + std::to_string(k);
      fail("puck " + std::to_string(id) + " (joint motor " + std::to_string(id) + ") did not answer the position request of cycle " +
           std::to_string(cycles_) + " within " + ms(options_.reply_timeout_ns) + " (answered:" + (answered.empty() ? " none" : answered) +
           ")");
    }
  Vector7d c;
  for (int id = 1; id <= 7; ++id) c[id - 1] = *counts_[id];
  const Vector7d q = transmission_.joints_from_counts(c);
  const double dt = period_ns_ * 1e-9;
  if (first) {
    dq_.setZero();
  } else {
    const double alpha = 1 - std::exp(-options_.velocity_filter_rad_s * dt);
    dq_ += alpha * ((q - q_) / dt - dq_);
  }
  q_ = q;
  last_position_ns_ = bus_.now_ns();
  const JointLimits& l = options_.limits;
  for (int i = 0; i < 7; ++i) {
    const double m = options_.position_margin_rad;
    if (q_[i] < l.lower[i] - m || q_[i] > l.upper[i] + m) {
      std::ostringstream s;
      s << "joint " << i + 1 << " (" << l.names[i] << ") measured at " << q_[i] << " rad, beyond its limits [" << l.lower[i]
        << ", " << l.upper[i] << "] by more than " << m << " rad";
      fail(s.str());
    }
    if (std::abs(dq_[i]) > l.max_velocity[i]) {
      std::ostringstream s;
      s << "joint " << i + 1 << " (" << l.names[i] << ") measured at " << dq_[i] << " rad/s, beyond its velocity limit "
        << l.max_velocity[i] << " rad/s";
      fail(s.str());
    }
  }
}

void WamDriver::check_watchdogs() {
  const std::int64_t now = bus_.now_ns();
  if (now - last_heartbeat_ > options_.heartbeat_timeout_ns)
    fail("safety module heartbeat lost: no 0x540 frame for " + ms(now - last_heartbeat_) + " (limit " +
         ms(options_.heartbeat_timeout_ns) + ")");
  for (const Poll& p : polls_)
    if (now - p.sent_ns > options_.property_timeout_ns)
      fail("node " + std::to_string(p.node) + " is silent: no reply to GET of property " + std::to_string(p.property) +
           " within " + ms(options_.property_timeout_ns));
}

void WamDriver::poll() {
  const int slot = static_cast<int>(cycles_ % static_cast<std::uint64_t>(options_.poll_every_cycles));
  const std::int64_t now = bus_.now_ns();
  auto expect = [&](int node, int property) {
    for (const Poll& p : polls_)
      if (p.node == node && p.property == property) return;  // silence counts from the first unanswered
    polls_.push_back({node, property, now});
  };
  if (slot == 0) {
    bus_.send(encode_get(kHost, kSafetyModule, false, prop::SAFETY_MODE));
    expect(kSafetyModule, prop::SAFETY_MODE);
  } else if (has_hand_ && slot <= 3) {
    const int property = slot == 1 ? prop::P : slot == 2 ? prop::MODE : prop::SG;
    bus_.send(encode_get(kHost, kGroupHand, true, property));
    for (int id = kFirstHandPuck; id <= kLastHandPuck; ++id) expect(id, property);
  }
}

void WamDriver::send_torques(const Vector7d& tau) {
  const Vector7d pt = transmission_.puck_torques(tau);
  std::array<std::int32_t, 4> lower{}, upper{};
  Vector7d sent;
  for (int i = 0; i < 7; ++i) {
    const auto v = static_cast<std::int32_t>(std::clamp(std::round(pt[i]), double(-puck_limit_), double(puck_limit_)));
    (i < 4 ? lower[i] : upper[i - 4]) = v;
    sent[i] = v;
  }
  bus_.send(encode_torques(kGroupLowerTorque, lower));
  bus_.send(encode_torques(kGroupUpperTorque, upper));
  tau_ = transmission_.joint_torques(sent);
}

void WamDriver::run_cycle() {
  check_fault();
  if (!started_) throw std::logic_error("WamDriver::run_cycle: start() first");
  wait_until(next_cycle_);
  const std::int64_t now = bus_.now_ns();
  if (static_cast<double>(now - next_cycle_) > options_.late_cycle_periods * static_cast<double>(period_ns_))
    fail("missed cycle: cycle " + std::to_string(cycles_) + " ran " + ms(now - next_cycle_) + " after it was due (period " +
         ms(period_ns_) + ")");
  check_watchdogs();
  read_positions(false);
  const double dt = period_ns_ * 1e-9;
  Vector7d tau = Vector7d::Zero();
  if (!active()) {
    reset_reference();
    torque_command_.reset();
  } else if (torque_command_) {
    tau = *torque_command_ + dynamics_.gravity_torques(q_);
  } else {
    advance_reference(dt);
    const Vector7d model = options_.feedforward
                               ? dynamics_.inverse_dynamics(q_, reference_velocity_, reference_acceleration_)
                               : dynamics_.gravity_torques(q_);
    tau = options_.kp.cwiseProduct(reference_ - q_) + options_.kd.cwiseProduct(reference_velocity_ - dq_) + model;
  }
  const Vector7d lim = options_.limits.max_torque;
  tau = tau.cwiseMax(-lim).cwiseMin(lim);
  send_torques(tau);
  poll();
  ++cycles_;
  next_cycle_ += period_ns_;
}

void WamDriver::reset_reference() {
  reference_ = target_ = streamed_ = q_;
  reference_velocity_.setZero();
  reference_acceleration_.setZero();
}

void WamDriver::advance_reference(double dt) {
  const double a = options_.max_acceleration;
  if (streaming_) {
    // A streamed target (a new point of a path every cycle): the reference moves at the
    // stream's own velocity plus a correction of what it lags (time constant kStreamLag_s), its
    // speed and acceleration bounded as below; it lands on the target once the stream has
    // stopped and it is there. (The stop-at-the-target profile below, applied to a target
    // that moves every cycle, lands on it with zero speed every few cycles and starts again:
    // reference accelerations of +-max_acceleration alternating cycle by cycle, which the
    // inverse-dynamics feedforward turned into torques alternating between the joint limits.)
    for (int i = 0; i < 7; ++i) {
      const double stream_v = (target_[i] - streamed_[i]) / dt;
      const double e = target_[i] - reference_[i];
      const double v = reference_velocity_[i];
      if (stream_v == 0 && std::abs(e) <= 1e-6 && std::abs(v) <= 1e-3) {
        reference_[i] = target_[i];
        reference_acceleration_[i] = -v / dt;
        reference_velocity_[i] = 0;
        continue;
      }
      const double wanted = std::clamp(stream_v + e / kStreamLag_s, -max_speed_, max_speed_);
      const double nv = v + std::clamp(wanted - v, -a * dt, a * dt);
      reference_acceleration_[i] = (nv - v) / dt;
      reference_velocity_[i] = nv;
      reference_[i] += nv * dt;
    }
    streamed_ = target_;
    return;
  }
  // Per joint: accelerate (at most max_acceleration) towards the speed that still stops at the
  // target, capped at max_speed; land exactly on the target once within one step.
  for (int i = 0; i < 7; ++i) {
    const double e = target_[i] - reference_[i];
    const double v = reference_velocity_[i];
    if (std::abs(e) <= std::abs(v) * dt && std::abs(v) <= a * dt * 2) {
      reference_[i] = target_[i];
      reference_acceleration_[i] = -v / dt;
      reference_velocity_[i] = 0;
      continue;
    }
    const double stop_speed = std::sqrt(2 * a * std::abs(e));
    const double wanted = std::copysign(std::min(max_speed_, stop_speed), e);
    const double nv = v + std::clamp(wanted - v, -a * dt, a * dt);
    reference_acceleration_[i] = (nv - v) / dt;
    reference_velocity_[i] = nv;
    reference_[i] += nv * dt;
  }
}

void WamDriver::run_until(std::int64_t t_ns) {
  check_fault();
  while (next_cycle_ <= t_ns) run_cycle();
  wait_until(t_ns);
}

void WamDriver::move_joints(const Vector7d& q, double max_speed) {
  check_fault();
  LimitChecker check(options_.limits);
  check.check_positions(q, "WamDriver::move_joints");
  check.check_speed(max_speed, "WamDriver::move_joints");
  target_ = q;
  max_speed_ = max_speed;
  streaming_ = false;
  torque_command_.reset();
}

void WamDriver::set_target(const Vector7d& q) {
  check_fault();
  LimitChecker(options_.limits).check_positions(q, "WamDriver::set_target");
  if (!streaming_ || torque_command_) streamed_ = q;  // a new stream: no stream velocity yet
  streaming_ = true;
  target_ = q;
  max_speed_ = options_.limits.max_velocity.minCoeff();
  torque_command_.reset();
}

void WamDriver::command_torques(const Vector7d& tau) {
  check_fault();
  try {
    LimitChecker(options_.limits).check_torques(tau, "torque command");
  } catch (const std::invalid_argument& e) {
    fail(std::string(e.what()) + " (refused; arm commanded safe)");
  }
  torque_command_ = tau;
}

bool WamDriver::reference_at_target() const {
  return !torque_command_ && (reference_ - target_).cwiseAbs().maxCoeff() < 1e-12 && reference_velocity_.isZero();
}

bool WamDriver::at_target(double tolerance) const {
  return reference_at_target() && (q_ - target_).cwiseAbs().maxCoeff() <= tolerance;
}

void WamDriver::command_safe(const std::string& why) noexcept {
  try {
    fail(why);
  } catch (...) {
  }
}

void WamDriver::align_first_cycle() {
  check_fault();
  if (!started_ || cycles_ > 0) throw std::logic_error("WamDriver::align_first_cycle: only after start() and before the first cycle");
  next_cycle_ = bus_.now_ns() + period_ns_;
}

void WamDriver::estop(const std::string& why) {
  if (!fault_) {
    try {
      bus_.send(encode_set(kHost, kSafetyModule, false, prop::SAFETY_MODE, 0));
    } catch (const CanBusError&) {
    }
  }
  fail("E-stop requested by the host: " + why);
}

void WamDriver::hand_open() {
  check_fault();
  if (!has_hand_) throw std::logic_error("WamDriver::hand_open: no hand on the bus");
  for (int id = kFirstHandPuck; id < kLastHandPuck; ++id) bus_.send(encode_set(kHost, id, false, prop::CMD, hand_cmd::OPEN));
  hand_command_ns_ = bus_.now_ns();
  for (int k = 0; k < 3; ++k) hand_.mode[k] = mode::TRAPEZOIDAL, hand_.strain[k] = 0;
  hand_.closing = false;
}

void WamDriver::hand_close(double force_limit_n) {
  check_fault();
  if (!has_hand_) throw std::logic_error("WamDriver::hand_close: no hand on the bus");
  if (!std::isfinite(force_limit_n) || force_limit_n <= 0)
    throw std::invalid_argument("WamDriver::hand_close: force_limit_n must be > 0");
  const auto mt = static_cast<std::int32_t>(std::clamp(std::round(force_limit_n * options_.hand_mt_per_newton), 1.0, 8191.0));
  for (int id = kFirstHandPuck; id < kLastHandPuck; ++id) {
    bus_.send(encode_set(kHost, id, false, prop::MT, mt));
    bus_.send(encode_set(kHost, id, false, prop::CMD, hand_cmd::CLOSE));
  }
  hand_command_ns_ = bus_.now_ns();
  for (int k = 0; k < 3; ++k) hand_.mode[k] = mode::TRAPEZOIDAL;
  hand_.closing = true;
}

void WamDriver::hand_initialize() {
  check_fault();
  if (!has_hand_) throw std::logic_error("WamDriver::hand_initialize: no hand on the bus");
  for (int id = kFirstHandPuck; id <= kLastHandPuck; ++id) bus_.send(encode_set(kHost, id, false, prop::CMD, hand_cmd::HI));
  hand_command_ns_ = bus_.now_ns();
  for (int k = 0; k < 4; ++k) hand_.mode[k] = mode::TRAPEZOIDAL;
  hand_.closing = false;
}

}  // namespace grounded::hal::wam
