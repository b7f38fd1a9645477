#include "hal/wam/puck_emulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace grounded::hal::wam {

namespace {
constexpr double kPi = std::numbers::pi;
// BarrettHand motor-to-joint ratios (sim-and-wam.md 2.2): inner link 125:1, spread 17.5:1.
constexpr double kInnerRatio = 125.0, kSpreadRatio = 17.5, kHandCts = 4096;
constexpr double kInnerClosed = 140.0 * kPi / 180, kSpreadMax = kPi;
constexpr int kRoleTater = 0, kRoleSafety = 2, kRoleHand = 5;
bool is_arm(int id) { return id >= kFirstArmPuck && id <= kLastArmPuck; }
bool is_hand(int id) { return id >= kFirstHandPuck && id <= kLastHandPuck; }
double hand_ratio(int id) { return id == kLastHandPuck ? kSpreadRatio : kInnerRatio; }
}  // namespace

PuckEmulator::PuckEmulator(VirtualCanBus& bus, ArmPlant& plant, PuckEmulatorOptions options, HandPlant* hand)
    : bus_(bus), plant_(plant), hand_plant_(hand), options_(std::move(options)) {
  if (options_.wake_time_ns <= 0 || options_.reply_latency_ns < 0 || options_.heartbeat_period_ns <= 0 ||
      options_.physics_period_ns <= 0)
    throw std::invalid_argument("PuckEmulatorOptions: wake_time_ns, heartbeat_period_ns and physics_period_ns must be > 0");
  if (options_.tl1 <= 0 || options_.tl2 < options_.tl1)
    throw std::invalid_argument("PuckEmulatorOptions: need 0 < tl1 <= tl2");
  options_.transmission.validate();
  for (int id = kFirstArmPuck; id <= kLastArmPuck; ++id) {
    Puck p;
    p.id = id;
    p.props = {{prop::VERS, options_.motor_firmware}, {prop::ROLE, kRoleTater}, {prop::STAT, stat::RESET},
               {prop::MODE, mode::IDLE}, {prop::GRPA, 0}, {prop::GRPB, id <= 4 ? kGroupLowerTorque : kGroupUpperTorque},
               {prop::GRPC, kGroupWam}, {prop::CTS, static_cast<std::int32_t>(options_.transmission.cts[id - 1])},
               {prop::IPNM, static_cast<std::int32_t>(options_.transmission.ipnm[id - 1])}};
    pucks_[id] = p;
  }
  if (options_.with_hand)
    for (int id = kFirstHandPuck; id <= kLastHandPuck; ++id) {
      Puck p;
      p.id = id;
      p.props = {{prop::VERS, options_.motor_firmware}, {prop::ROLE, kRoleHand}, {prop::STAT, stat::RESET},
                 {prop::MODE, mode::IDLE}, {prop::GRPA, 0}, {prop::GRPB, kGroupHand}, {prop::GRPC, kGroupHand},
                 {prop::CTS, static_cast<std::int32_t>(kHandCts)}, {prop::MT, 1000}, {prop::SG, 0}};
      pucks_[id] = p;
    }
  safety_props_ = {{prop::VERS, options_.safety_firmware}, {prop::ROLE, kRoleSafety}, {prop::STAT, stat::READY},
                   {prop::SAFETY_MODE, safety_mode_}, {prop::ZERO, options_.zeroed ? 1 : 0},
                   {prop::TL1, options_.tl1}, {prop::TL2, options_.tl2}, {prop::VL1, 2048}, {prop::VL2, 4096},
                   {prop::IFAULT, 0}};
  now_ = bus.now_ns();
  next_physics_ = now_ + options_.physics_period_ns;
  next_heartbeat_ = now_ + options_.heartbeat_period_ns;
  index_ = bus.attach(*this);
}

PuckEmulator::Puck* PuckEmulator::find(int id) {
  auto it = pucks_.find(id);
  return it == pucks_.end() ? nullptr : &it->second;
}
const PuckEmulator::Puck* PuckEmulator::find(int id) const { return const_cast<PuckEmulator*>(this)->find(id); }

int PuckEmulator::puck_mode(int id) const {
  const Puck* p = find(id);
  if (!p) throw std::invalid_argument("PuckEmulator: no puck " + std::to_string(id));
  return p->props.at(prop::MODE);
}
int PuckEmulator::puck_stat(int id) const {
  const Puck* p = find(id);
  if (!p) throw std::invalid_argument("PuckEmulator: no puck " + std::to_string(id));
  return p->props.at(prop::STAT);
}

bool PuckEmulator::member(const Puck& p, int group) const {
  return group == p.props.at(prop::GRPA) || group == p.props.at(prop::GRPB) || group == p.props.at(prop::GRPC);
}

bool PuckEmulator::braked() const {
  if (safety_mode_ != safety_mode::ACTIVE) return true;
  for (int id = kFirstArmPuck; id <= kLastArmPuck; ++id)
    if (pucks_.at(id).props.at(prop::MODE) != mode::TORQUE) return true;
  return false;
}

Vector7d PuckEmulator::applied_joint_torques() const {
  if (braked()) return Vector7d::Zero();
  Vector7d pt;
  for (int id = kFirstArmPuck; id <= kLastArmPuck; ++id) pt[id - 1] = pucks_.at(id).torque;
  return options_.transmission.joint_torques(pt);
}

Eigen::Vector4d PuckEmulator::hand_angles() const {
  Eigen::Vector4d a = Eigen::Vector4d::Zero();
  if (options_.with_hand)
    for (int i = 0; i < 4; ++i) a[i] = pucks_.at(kFirstHandPuck + i).angle;
  return a;
}

void PuckEmulator::set_object_at(int finger, double inner_rad) {
  if (finger < 0 || finger > 2) throw std::invalid_argument("PuckEmulator::set_object_at: finger " + std::to_string(finger));
  options_.object_at_inner_rad[finger] = inner_rad;
}

std::int32_t PuckEmulator::position_counts(const Puck& p) const {
  double c;
  if (is_arm(p.id)) {
    c = options_.transmission.motor_counts(plant_.q())[p.id - 1];
  } else {
    c = p.angle * hand_ratio(p.id) * kHandCts / (2 * kPi);
  }
  const double v = std::round(c + p.offset_counts);
  return static_cast<std::int32_t>(std::clamp(v, double(kPositionMin), double(kPositionMax)));
}

void PuckEmulator::reply(const CanFrame& f, std::int64_t t) { bus_.transmit(f, index_, t + options_.reply_latency_ns); }

void PuckEmulator::set_arm_modes(int m, std::int64_t t) {
  for (int id = kFirstArmPuck; id <= kLastArmPuck; ++id) {
    Puck& p = pucks_[id];
    p.props[prop::MODE] = m;
    if (m != mode::TORQUE) p.torque = 0;
  }
  // The safety module tells the pucks on the bus (the host sees it too).
  bus_.transmit(encode_set(kSafetyModule, kGroupWam, true, prop::MODE, m), index_, t + options_.reply_latency_ns);
}

void PuckEmulator::safety_trip(int m, const std::string& why, std::int64_t t) {
  if (safety_mode_ == safety_mode::ESTOP) return;
  if (safety_mode_ == safety_mode::ACTIVE || m == safety_mode::ESTOP) safety_fault_ = why;
  safety_mode_ = m;
  safety_props_[prop::SAFETY_MODE] = m;
  set_arm_modes(mode::IDLE, t);
}

void PuckEmulator::shift_activate() {
  // The pendant only activates from IDLE, and only a zeroed WAM with awake pucks.
  if (safety_mode_ != safety_mode::IDLE || safety_props_[prop::ZERO] != 1) return;
  for (int id = kFirstArmPuck; id <= kLastArmPuck; ++id)
    if (pucks_[id].props[prop::STAT] != stat::READY) return;
  safety_mode_ = safety_mode::ACTIVE;
  safety_props_[prop::SAFETY_MODE] = safety_mode_;
  set_arm_modes(mode::TORQUE, bus_.now_ns());
}

void PuckEmulator::shift_idle() {
  if (safety_mode_ != safety_mode::ACTIVE) return;
  safety_mode_ = safety_mode::IDLE;
  safety_props_[prop::SAFETY_MODE] = safety_mode_;
  set_arm_modes(mode::IDLE, bus_.now_ns());
}

void PuckEmulator::press_estop() { safety_trip(safety_mode::ESTOP, "E-stop pressed on the pendant", bus_.now_ns()); }

void PuckEmulator::watch_torques(const CanFrame& f) {
  const Address a = decode_id(f.id);
  std::array<std::int32_t, 4> v;
  try {
    v = decode_torques(f);
  } catch (const std::invalid_argument&) {
    return;  // not a packed torque frame
  }
  ++torque_frames_;
  const int first = a.to == kGroupLowerTorque ? 1 : 5;
  for (int s = 0; s < (a.to == kGroupLowerTorque ? 4 : 3); ++s)
    if (std::abs(v[s]) > safety_props_[prop::TL2])
      safety_trip(safety_mode::ESTOP,
                  "torque fault: puck " + std::to_string(first + s) + " commanded " + std::to_string(v[s]) +
                      " puck units, beyond TL2 " + std::to_string(safety_props_[prop::TL2]),
                  now_);
}

void PuckEmulator::handle_safety(const CanFrame& f, std::int64_t t) {
  PropertyMessage m;
  try {
    m = decode_property(f);
  } catch (const std::invalid_argument&) {
    return;
  }
  if (!m.is_set) {
    if (safety_props_.count(m.property)) reply(encode_property_reply(kSafetyModule, m.property, safety_props_[m.property]), t);
    return;
  }
  if (m.property == prop::SAFETY_MODE) {
    // Host requests may only lower the mode (ESTOP -> IDLE and IDLE -> ACTIVE are pendant-only).
    if (m.value < safety_mode_ && m.value >= safety_mode::ESTOP)
      safety_trip(m.value, m.value == safety_mode::ESTOP ? "E-stop requested by the host" : "idled by the host", t);
    return;
  }
  safety_props_[m.property] = m.value;
}

void PuckEmulator::start_finger_move(Puck& p, double target, double speed) {
  p.target = target;
  p.speed = speed;
  p.stalled = false;
  p.props[prop::SG] = 0;
  p.props[prop::MODE] = mode::TRAPEZOIDAL;
}

void PuckEmulator::handle(Puck& p, const CanFrame& f, std::int64_t t) {
  const Address a = decode_id(f.id);
  const bool awake = p.props[prop::STAT] == stat::READY && p.wake_at < 0;
  if (a.to_group && (a.to == kGroupLowerTorque || a.to == kGroupUpperTorque) && f.dlc == 8) {
    if (!awake) return;
    try {
      const auto v = decode_torques(f);
      const int slot = p.id <= 4 ? p.id - 1 : p.id - 5;
      if (p.props[prop::MODE] == mode::TORQUE) p.torque = v[slot];
    } catch (const std::invalid_argument&) {
    }
    return;
  }
  PropertyMessage m;
  try {
    m = decode_property(f);
  } catch (const std::invalid_argument&) {
    return;  // a puck ignores what it cannot parse
  }
  if (p.wake_at >= 0) return;  // booting: silent
  if (!awake) {                // RESET: only STAT and VERS
    if (!m.is_set && (m.property == prop::STAT || m.property == prop::VERS))
      reply(encode_property_reply(p.id, m.property, m.property == prop::STAT ? stat::RESET : p.props[prop::VERS]), t);
    else if (m.is_set && m.property == prop::STAT && m.value == stat::READY)
      p.wake_at = t + options_.wake_time_ns;
    return;
  }
  if (!m.is_set) {
    if (m.property == prop::P) reply(encode_position_reply(p.id, position_counts(p)), t);
    else if (p.props.count(m.property)) reply(encode_property_reply(p.id, m.property, p.props[m.property]), t);
    return;
  }
  switch (m.property) {
    case prop::MODE:
      if (is_arm(p.id)) {
        // Torque on is the safety module's decision; the host may only idle a puck.
        if (m.value == mode::IDLE) p.props[prop::MODE] = mode::IDLE, p.torque = 0;
        else if (m.value == mode::TORQUE && safety_mode_ == safety_mode::ACTIVE) p.props[prop::MODE] = mode::TORQUE;
      } else if (m.value == mode::TRAPEZOIDAL) {
        const double target = p.props.count(prop::E) ? p.props[prop::E] * 2 * kPi / (kHandCts * hand_ratio(p.id)) : p.angle;
        start_finger_move(p, std::clamp(target, 0.0, p.id == kLastHandPuck ? kSpreadMax : kInnerClosed),
                          options_.finger_close_speed);
      } else {
        p.props[prop::MODE] = m.value;
      }
      return;
    case prop::P:  // position redefinition (zeroing)
      p.offset_counts += m.value - position_counts(p);
      return;
    case prop::CMD:
      if (!is_hand(p.id)) return;
      if (hand_plant_) {
        if (m.value == hand_cmd::CLOSE) hand_plant_->close();
        if (m.value == hand_cmd::OPEN || m.value == hand_cmd::HI) hand_plant_->open();
        p.props[prop::MODE] = mode::TRAPEZOIDAL;
        return;
      }
      if (m.value == hand_cmd::CLOSE && p.id != kLastHandPuck) start_finger_move(p, kInnerClosed, options_.finger_close_speed);
      if (m.value == hand_cmd::OPEN && p.id != kLastHandPuck) start_finger_move(p, 0.0, options_.finger_open_speed);
      if (m.value == hand_cmd::HI) start_finger_move(p, 0.0, options_.finger_open_speed);
      return;
    case prop::STAT:
      return;  // already awake
    default:
      p.props[m.property] = m.value;
  }
}

void PuckEmulator::on_frame(const CanFrame& f, std::int64_t t, VirtualCanBus&) {
  now_ = t;
  const Address a = decode_id(f.id);
  if (a.from != kHost) return;  // pucks do not act on each other's replies
  if (a.to_group && (a.to == kGroupLowerTorque || a.to == kGroupUpperTorque) && f.dlc == 8 && f.data[0] == (0x80 | prop::T))
    watch_torques(f);
  if (!a.to_group) {
    if (a.to == kSafetyModule) handle_safety(f, t);
    else if (Puck* p = find(a.to)) handle(*p, f, t);
    return;
  }
  for (auto& [id, p] : pucks_)
    if (member(p, a.to)) handle(p, f, t);
}

std::int64_t PuckEmulator::next_wakeup_ns() const {
  std::int64_t t = std::min(next_physics_, next_heartbeat_);
  for (const auto& [id, p] : pucks_)
    if (p.wake_at >= 0) t = std::min(t, p.wake_at);
  return t;
}

void PuckEmulator::step_hand(double dt) {
  if (!options_.with_hand) return;
  if (hand_plant_) {
    const Eigen::Vector4d a = hand_plant_->angles();
    const bool moving = hand_plant_->moving();
    for (int k = 0; k < 4; ++k) {
      Puck& p = pucks_[kFirstHandPuck + k];
      p.angle = a[k];
      if (k == 3) continue;
      p.stalled = !moving && hand_plant_->stalled(k);
      p.props[prop::MODE] = moving ? mode::TRAPEZOIDAL : p.stalled ? mode::PID : mode::IDLE;
      p.props[prop::SG] = p.stalled ? p.props[prop::MT] : 0;
    }
    return;
  }
  for (int id = kFirstHandPuck; id <= kLastHandPuck; ++id) {
    Puck& p = pucks_[id];
    if (p.props[prop::MODE] != mode::TRAPEZOIDAL) continue;
    const double step = p.speed * dt;
    const double next = p.angle + std::clamp(p.target - p.angle, -step, step);
    const int finger = id - kFirstHandPuck;
    const double object = finger < 3 ? options_.object_at_inner_rad[finger] : NAN;
    if (std::isfinite(object) && p.target > p.angle && next >= object && p.angle <= object) {
      p.angle = object;
      p.stalled = true;
      p.props[prop::SG] = p.props[prop::MT];
      p.props[prop::MODE] = mode::PID;  // holding against the object
      continue;
    }
    p.angle = next;
    if (p.angle == p.target) p.props[prop::MODE] = mode::IDLE;
  }
}

void PuckEmulator::wake(std::int64_t t, VirtualCanBus& bus) {
  now_ = t;
  for (auto& [id, p] : pucks_)
    if (p.wake_at >= 0 && p.wake_at <= t) {
      p.wake_at = -1;
      p.props[prop::STAT] = stat::READY;
    }
  if (next_physics_ <= t) {
    const double dt = options_.physics_period_ns * 1e-9;
    plant_.step(applied_joint_torques(), braked(), dt);
    step_hand(dt);
    next_physics_ += options_.physics_period_ns;
    if (safety_mode_ == safety_mode::ACTIVE) {
      const Vector7d v = plant_.dq();
      for (int i = 0; i < 7; ++i)
        if (std::abs(v[i]) > options_.velocity_fault_rad_s) {
          safety_trip(safety_mode::IDLE, "velocity fault: joint " + std::to_string(i + 1) + " at " +
                                             std::to_string(v[i]) + " rad/s", t);
          break;
        }
    }
  }
  if (next_heartbeat_ <= t) {
    CanFrame h;
    h.id = kSafetyHeartbeatId;
    h.dlc = 0;
    bus.transmit(h, index_, t);
    next_heartbeat_ += options_.heartbeat_period_ns;
  }
}

}  // namespace grounded::hal::wam
