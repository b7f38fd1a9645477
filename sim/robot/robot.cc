#include "sim/robot/robot.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sim/objects/shell.h"
#include "sim/render/demo_scene.h"
#include "sim/world/world.h"

namespace grounded::sim {
namespace {

using std::numbers::pi;

// BarrettHand BH8-280 geometry in the palm frame (origin at the palm base on the tool plate, z out
// of the palm), after the jhu-lcsr URDF (sim-and-wam.md 2.2), rounded.
constexpr double kPalmHalf = 0.045, kPalmHeight = 0.08, kKnuckleZ = 0.085;
constexpr double kKnuckleRadius = 0.05, kSpreadPivot = 0.025;
constexpr double kMedialLength = 0.07, kDistalLength = 0.05;
constexpr double kPalmMass = 0.50573, kKnuckleMass = 0.14109, kMedialMass = 0.062139, kDistalMass = 0.041377;
constexpr double kInnerMax = 140.0 * pi / 180, kDistalMax = 48.0 * pi / 180;
constexpr double kInnerTorque = 1.0, kDistalTorque = 0.5, kSpreadTorque = 2.0;  // N*m
constexpr double kCloseSpeed = 1.5, kOpenSpeed = 2.0;                            // rad/s
constexpr double kGraspOffset = 0.12;  // grasp point out along palm z
constexpr int kStallTicks = 10, kAssistTicks = 25;
// kg m^2 per link: about (motor rotor inertia) x (gear ratio)^2 for the WAM's cable drives.
constexpr double kArmature[7] = {0.10, 0.10, 0.05, 0.05, 0.01, 0.01, 0.005};

Primitive round_part(Primitive::Shape shape, double radius, double length, const Eigen::Isometry3d& pose,
                     const Eigen::Vector3f& rgb) {
  Primitive p;
  p.shape = shape;
  p.radius = radius;
  p.length = length;
  p.world_from_local = pose;
  p.rgb = rgb;
  return p;
}

Eigen::Isometry3d at(double x, double y, double z) {
  return Eigen::Translation3d(x, y, z) * Eigen::Isometry3d::Identity();
}
// A pose whose local z points along local y of the frame (for capsules along a link's y axis).
Eigen::Isometry3d along_y(double x, double y, double z) {
  return Eigen::Translation3d(x, y, z) * Eigen::AngleAxisd(-pi / 2, Eigen::Vector3d::UnitX());
}

// Marker colours, as a lab would paint a robot that tracks objects by colour. The hand, fingers
// included, is magenta (about 328 degrees in sRGB; chapter 6 tracks it): at least 21 degrees from
// every object and block it is filmed with, so no tracked range takes in another's pixels under any
// lighting (tests/hal/colour_separation_test.cc). The links and the torso
// are violet: a hue (about 252 degrees as the camera shows it) between the blue block's and the
// purple objects', saturated enough (0.45 in sRGB) that no grey range accepts it, so neither the
// grey metal cans, the white styrofoam bucket nor the black bed riser share a colour with the
// robot (white links and black finger pads made the colour tracker follow the arm instead of a
// grey can, the fingers instead of a black riser).
const Eigen::Vector3f kLinkColour{0.28f, 0.20f, 0.75f}, kHandColour{0.85f, 0.11f, 0.41f};
const Eigen::Vector3f kFingerColour = kHandColour;
const Eigen::Vector3f kTorsoColour{0.14f, 0.10f, 0.40f};

// Visual and collision parts of link i (1-based) in frame i.
std::vector<Primitive> link_parts(int i) {
  switch (i) {
    case 1: return {round_part(Primitive::Shape::Capsule, 0.06, 0.16, along_y(0, 0.11, 0), kLinkColour)};
    case 2: return {round_part(Primitive::Shape::Sphere, 0.06, 0, at(0, 0, 0), kLinkColour)};
    case 3: return {round_part(Primitive::Shape::Capsule, 0.045, 0.40, along_y(-0.045, 0.30, 0), kLinkColour)};
    case 4: return {round_part(Primitive::Shape::Capsule, 0.04, 0.20, at(0, 0, 0.16), kLinkColour)};
    case 5: return {round_part(Primitive::Shape::Sphere, 0.04, 0, at(0, 0, 0), kLinkColour)};
    case 6: return {round_part(Primitive::Shape::Cylinder, 0.04, 0.05, at(0, 0, 0.03), kLinkColour)};
    default:  // link 7 with the palm of the hand
      return {make_box(Eigen::Vector3d(kPalmHalf, kPalmHalf, 0.5 * kPalmHeight), at(0, 0, 0.5 * kPalmHeight),
                       kHandColour)};
  }
}

double hinge_rate(dJointID j) { return dJointGetHingeAngleRate(j); }

}  // namespace

// ---------------------------------------------------------------- Arm

void Arm::set_joint_targets(const Vector7d& q) {
  linear_active_ = false;
  for (int i = 0; i < 7; ++i)
    if (!std::isfinite(q[i])) throw std::invalid_argument("set_joint_targets: joint " + std::to_string(i) + " is not finite");
  target_ = WamModel::clamp(q);
}

bool Arm::at_target(double tolerance) const { return (joint_positions() - target_).cwiseAbs().maxCoeff() < tolerance; }

Vector7d Arm::joint_positions() const {
  Vector7d q;
  for (int i = 0; i < 7; ++i) q[i] = dJointGetHingeAngle(joints_[i].get()) + WamModel::ready_pose()[i];
  return q;
}

Vector7d Arm::joint_velocities() const {
  Vector7d v;
  for (int i = 0; i < 7; ++i) v[i] = hinge_rate(joints_[i].get());
  return v;
}

Vector7d Arm::joint_torques() const {
  Vector7d t;
  for (int i = 0; i < 7; ++i) {
    dVector3 axis;
    dJointGetHingeAxis(joints_[i].get(), axis);
    const dJointFeedback& f = feedback_[i];
    t[i] = f.t1[0] * axis[0] + f.t1[1] * axis[1] + f.t1[2] * axis[2];
  }
  return t;
}

Eigen::Isometry3d Arm::palm_pose() const { return world_from_base_ * WamModel::forward(joint_positions())[7]; }

Eigen::Isometry3d Arm::grasp_pose() const { return palm_pose() * Eigen::Translation3d(0, 0, kGraspOffset); }

Eigen::Matrix3d Arm::palm_down(double yaw) {
  // Palm z = world -z; palm y (the F3 side) along the horizontal direction `yaw`.
  Eigen::Matrix3d r;
  const Eigen::Vector3d y(std::cos(yaw), std::sin(yaw), 0);
  const Eigen::Vector3d z(0, 0, -1);
  r.col(0) = y.cross(z);
  r.col(1) = y;
  r.col(2) = z;
  return r;
}

IkResult Arm::move_grasp_to(const Eigen::Isometry3d& target, const IkOptions& options) {
  const Eigen::Isometry3d base_target = world_from_base_.inverse() * target;
  const IkResult r = solve_ik(joint_targets(), base_target, Eigen::Isometry3d(Eigen::Translation3d(0, 0, kGraspOffset)), options);
  set_joint_targets(r.q);  // also cancels a linear move
  return r;
}

void Arm::move_grasp_linear(const Eigen::Isometry3d& target, double duration_s) {
  if (!(duration_s > 0)) throw std::invalid_argument("move_grasp_linear: duration_s must be positive");
  linear_from_ = grasp_pose();
  linear_to_ = target;
  linear_duration_ = duration_s;
  linear_elapsed_ = 0;
  linear_active_ = true;
}

void Arm::tick(double dtc) {
  if (linear_active_) {
    linear_elapsed_ += dtc;
    const double x = std::min(1.0, linear_elapsed_ / linear_duration_);
    const double s = x * x * (3 - 2 * x);  // smoothstep: zero speed at both ends
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = (1 - s) * linear_from_.translation() + s * linear_to_.translation();
    pose.linear() = Eigen::Quaterniond(linear_from_.rotation()).slerp(s, Eigen::Quaterniond(linear_to_.rotation()))
                        .toRotationMatrix();
    IkOptions o;
    o.max_iterations = 30;
    const IkResult r = solve_ik(target_, world_from_base_.inverse() * pose,
                                Eigen::Isometry3d(Eigen::Translation3d(0, 0, kGraspOffset)), o);
    target_ = r.q;
    if (x >= 1.0) linear_active_ = false;
  }
  const Vector7d q = joint_positions();
  const Vector7d& effort = WamModel::effort_limits();
  for (int i = 0; i < 7; ++i) {
    const double step = std::clamp(target_[i] - reference_[i], -max_speed_ * dtc, max_speed_ * dtc);
    reference_[i] += step;
    reference_velocity_[i] = step / dtc;
    const double v = reference_velocity_[i] + kv_ * (reference_[i] - q[i]);
    dJointSetHingeParam(joints_[i].get(), dParamVel, v);
    dJointSetHingeParam(joints_[i].get(), dParamFMax, effort[i]);
  }
}

// ---------------------------------------------------------------- Hand

void Hand::close() { closing_ = true; }

void Hand::open() {
  closing_ = false;
  for (Finger& f : fingers_) {
    f.broken_away = false;
    f.stall_ticks = 0;
  }
  assist_joint_.reset();
  assist_object_ = -1;
  assist_ticks_ = 0;
}

void Hand::set_spread(double radians) { spread_target_ = std::clamp(radians, 0.0, pi); }

bool Hand::settled() const {
  for (const Finger& f : fingers_)
    if (f.stall_ticks < kStallTicks) return false;
  return true;
}

bool Hand::finger_closing(int k) const {
  if (k < 0 || k > 2) throw std::invalid_argument("Hand::finger_closing: no finger " + std::to_string(k));
  const Finger& f = fingers_[k];
  const double oldest = f.inner_history[size_t(f.history_next)];  // the ring's next slot is its oldest
  return dJointGetHingeAngle(f.inner) - oldest > 0.05;
}

Eigen::Matrix<double, 8, 1> Hand::joint_positions() const {
  Eigen::Matrix<double, 8, 1> q;
  q[0] = dJointGetHingeAngle(fingers_[0].spread);
  q[1] = dJointGetHingeAngle(fingers_[1].spread);
  for (int k = 0; k < 3; ++k) {
    q[2 + k] = dJointGetHingeAngle(fingers_[k].inner);
    q[5 + k] = dJointGetHingeAngle(fingers_[k].distal);
  }
  return q;
}

void Hand::tick(World& world, bool assist_enabled) {
  for (int k = 0; k < 2; ++k) {
    const double e = spread_target_ - dJointGetHingeAngle(fingers_[k].spread);
    dJointSetHingeParam(fingers_[k].spread, dParamVel, std::clamp(20.0 * e, -2.0, 2.0));
    dJointSetHingeParam(fingers_[k].spread, dParamFMax, kSpreadTorque);
  }
  for (Finger& f : fingers_) {
    const double inner = dJointGetHingeAngle(f.inner), distal = dJointGetHingeAngle(f.distal);
    f.inner_history[size_t(f.history_next)] = inner;
    f.history_next = (f.history_next + 1) % Finger::kInnerHistory;
    const bool still = std::abs(hinge_rate(f.inner)) < 0.05;
    f.stall_ticks = still ? f.stall_ticks + 1 : 0;
    if (closing_) {
      // The TorqueSwitch: the inner link keeps squeezing at its torque limit; once it has
      // stalled on contact the distal link closes on its own.
      if (!f.broken_away && f.stall_ticks >= kStallTicks && inner < kInnerMax - 0.05) f.broken_away = true;
      dJointSetHingeParam(f.inner, dParamVel, kCloseSpeed);
      dJointSetHingeParam(f.inner, dParamFMax, kInnerTorque);
      const double v = f.broken_away ? kCloseSpeed : 20.0 * (inner / 3.0 - distal) + kCloseSpeed / 3.0;
      dJointSetHingeParam(f.distal, dParamVel, v);
      dJointSetHingeParam(f.distal, dParamFMax, kDistalTorque);
    } else {
      // Servo to the open stop rather than pushing into it (a motor fighting a stop chatters).
      dJointSetHingeParam(f.inner, dParamVel, std::clamp(-20.0 * inner, -kOpenSpeed, kOpenSpeed));
      dJointSetHingeParam(f.inner, dParamFMax, kInnerTorque);
      dJointSetHingeParam(f.distal, dParamVel, std::clamp(-20.0 * distal, -kOpenSpeed, kOpenSpeed));
      dJointSetHingeParam(f.distal, dParamFMax, kDistalTorque);
    }
  }
  if (assist_enabled && closing_) update_assist(world);
}

void Hand::update_assist(World& world) {
  if (assist_joint_) return;
  // Which fingers touch which (non-robot, dynamic) body now.
  int best = -1;
  std::vector<std::pair<int, int>> touch;  // (object, finger index)
  for (const auto& c : world.touching()) {
    for (int side = 0; side < 2; ++side) {
      const int mine = side == 0 ? c.body_a : c.body_b, other = side == 0 ? c.body_b : c.body_a;
      if (mine < 0 || other < 0) continue;
      if (world.body(other).kind == BodyKind::RobotLink || world.body(other).kind == BodyKind::Table) continue;
      for (int k = 0; k < 3; ++k)
        if (std::find(fingers_[k].bodies.begin(), fingers_[k].bodies.end(), mine) != fingers_[k].bodies.end())
          touch.emplace_back(other, k);
    }
  }
  std::sort(touch.begin(), touch.end());
  for (const auto& [object, finger] : touch) {
    if (finger != 2) continue;  // F3 must oppose F1 or F2 on the same object
    const bool opposed = std::binary_search(touch.begin(), touch.end(), std::make_pair(object, 0)) ||
                         std::binary_search(touch.begin(), touch.end(), std::make_pair(object, 1));
    if (opposed) {
      best = object;
      break;
    }
  }
  if (best < 0 || best != assist_object_) {
    assist_object_ = best;
    assist_ticks_ = best < 0 ? 0 : 1;
    return;
  }
  if (++assist_ticks_ < kAssistTicks) return;
  dJointID j = dJointCreateFixed(world.ode_world(), nullptr);
  dJointAttach(j, world.body(palm_body_).body.get(), world.body(best).body.get());
  dJointSetFixed(j);
  assist_joint_.reset(j);
  assist_ever_ = true;
}

// ---------------------------------------------------------------- Robot

Robot::Robot(World& world) : world_(world) {
  const int n = world.config().arms;
  // Arms mounted with their base frames upright at shoulder height, 0.44 m apart (right = 0).
  for (int i = 0; i < n; ++i) {
    const double y = i == 0 ? -0.22 : 0.22;
    build_arm(i, Eigen::Isometry3d(Eigen::Translation3d(0.0, y, 0.40)));
  }
  const Eigen::Vector3f torso = kTorsoColour;
  static_visuals_.push_back(make_box(Eigen::Vector3d(0.10, 0.16, 0.55), at(-0.18, 0, -0.10), torso));
  static_visuals_.push_back(make_box(Eigen::Vector3d(0.07, 0.09, 0.08), at(-0.12, 0, 0.68), torso));
  for (int i = 0; i < n; ++i)
    static_visuals_.push_back(make_box(Eigen::Vector3d(0.09, 0.06, 0.05), at(-0.09, i == 0 ? -0.22 : 0.22, 0.30), torso));
  for (auto& p : static_visuals_) p.body_id = -1;
}

Robot::~Robot() = default;

void Robot::build_arm(int index, const Eigen::Isometry3d& world_from_base) {
  auto arm = std::make_unique<Arm>();
  arm->world_from_base_ = world_from_base;
  const Vector7d q0 = WamModel::ready_pose();
  arm->target_ = arm->reference_ = q0;
  const auto frames = WamModel::forward(q0);
  const Material& aluminium = world_.materials().get("aluminium");
  int parent = -1;
  for (int i = 1; i <= 7; ++i) {
    MassModel m;
    m.explicit_inertia = true;
    m.mass = WamModel::link_mass()[i - 1];
    m.com_in_frame = WamModel::link_com()[i - 1];
    // Reflected rotor inertia (not in libbarrett's link data, sim-and-wam.md 1.2) added as an
    // isotropic armature: it also keeps QuickStep's joint chain well conditioned.
    m.inertia_diag = WamModel::link_inertia()[i - 1] + Eigen::Vector3d::Constant(kArmature[i - 1]);
    if (i == 7) {  // the palm rides on link 7
      const double mp = kPalmMass;
      m.com_in_frame = (m.mass * m.com_in_frame + mp * Eigen::Vector3d(0, 0, 0.5 * kPalmHeight)) / (m.mass + mp);
      m.mass += mp;
      m.inertia_diag += Eigen::Vector3d(1.2e-3, 1.2e-3, 0.7e-3);
    }
    const Eigen::Isometry3d world_from_frame = world_from_base * frames[i];
    const int id = world_.create_body("arm" + std::to_string(index) + "_link" + std::to_string(i),
                                      BodyKind::RobotLink, link_parts(i), m, aluminium, 0.1, world_from_frame);
    build_poses_.emplace_back(id, world_from_frame);
    SimBody& sb = world_.mutable_body(id);
    sb.arm = index;
    sb.hand_part = (i == 7);
    // Joint i turns link i about z_{i-1} through the origin of frame i-1.
    const Eigen::Isometry3d joint_frame = world_from_base * frames[i - 1];
    dJointID j = dJointCreateHinge(world_.ode_world(), nullptr);
    dJointAttach(j, sb.body.get(), parent < 0 ? nullptr : world_.body(parent).body.get());
    const Eigen::Vector3d a = joint_frame.translation(), ax = joint_frame.rotation().col(2);
    dJointSetHingeAnchor(j, a.x(), a.y(), a.z());
    dJointSetHingeAxis(j, ax.x(), ax.y(), ax.z());
    // The hinge angle is zero in the pose the arm was built in (q0), so the stops are offset.
    dJointSetHingeParam(j, dParamLoStop, WamModel::lower_limits()[i - 1] - q0[i - 1]);
    dJointSetHingeParam(j, dParamHiStop, WamModel::upper_limits()[i - 1] - q0[i - 1]);
    dJointSetHingeParam(j, dParamFMax, WamModel::effort_limits()[i - 1]);
    dJointSetFeedback(j, &arm->feedback_[i - 1]);
    arm->joints_.emplace_back(j);
    arm->link_bodies_.push_back(id);
    parent = id;
  }
  build_hand(*arm, parent, world_from_base * frames[7]);
  arms_.push_back(std::move(arm));
}

void Robot::build_hand(Arm& arm, int palm, const Eigen::Isometry3d& world_from_palm) {
  Hand& h = arm.hand_;
  h.palm_body_ = palm;
  const Material& finger_material = world_.materials().get(world_.config().finger_material);
  const Material& aluminium = world_.materials().get("aluminium");
  const int arm_index = world_.body(palm).arm;
  auto add = [&](const std::string& name, const Eigen::Vector3d& origin, const Eigen::Vector3d& half, double z,
                 double mass, const Material& mat, const Eigen::Vector3f& rgb) {
    MassModel m;
    m.mass = mass;
    const Eigen::Isometry3d pose = world_from_palm * Eigen::Translation3d(origin);
    const int id = world_.create_body(name, BodyKind::RobotLink, {make_box(half, at(0, 0, z), rgb)}, m, mat, 0.05, pose);
    build_poses_.emplace_back(id, pose);
    SimBody& sb = world_.mutable_body(id);
    sb.arm = arm_index;
    sb.hand_part = true;
    return id;
  };
  auto hinge = [&](int child, int parent, const Eigen::Vector3d& anchor_palm, const Eigen::Vector3d& axis_palm,
                   double lo, double hi) {
    dJointID j = dJointCreateHinge(world_.ode_world(), nullptr);
    dJointAttach(j, world_.body(child).body.get(), world_.body(parent).body.get());
    const Eigen::Vector3d a = world_from_palm * anchor_palm, ax = world_from_palm.rotation() * axis_palm;
    dJointSetHingeAnchor(j, a.x(), a.y(), a.z());
    dJointSetHingeAxis(j, ax.x(), ax.y(), ax.z());
    dJointSetHingeParam(j, dParamLoStop, lo);
    dJointSetHingeParam(j, dParamHiStop, hi);
    h.joints_.emplace_back(j);
    return j;
  };
  const std::string prefix = "arm" + std::to_string(arm_index) + "_";
  for (int k = 0; k < 3; ++k) {
    Hand::Finger& f = h.fingers_[k];
    // At zero spread F1 and F2 stand side by side opposite F3.
    const double side = k == 0 ? -1 : (k == 1 ? 1 : 0);
    const Eigen::Vector3d knuckle = k == 2 ? Eigen::Vector3d(0, kKnuckleRadius, kKnuckleZ)
                                           : Eigen::Vector3d(side * kSpreadPivot, -kKnuckleRadius, kKnuckleZ);
    const Eigen::Vector3d axis = k == 2 ? Eigen::Vector3d(1, 0, 0) : Eigen::Vector3d(-1, 0, 0);
    int base = palm;
    const std::string fname = prefix + "f" + std::to_string(k + 1);
    if (k < 2) {
      base = add(fname + "_knuckle", knuckle, Eigen::Vector3d(0.012, 0.012, 0.006), 0, kKnuckleMass, aluminium,
                 kHandColour);
      f.spread = hinge(base, palm, Eigen::Vector3d(side * kSpreadPivot, 0, kKnuckleZ), Eigen::Vector3d(0, 0, side),
                       0, pi);
      f.bodies.push_back(base);
    }
    const int medial = add(fname + "_medial", knuckle, Eigen::Vector3d(0.0125, 0.009, 0.5 * kMedialLength),
                           0.5 * kMedialLength, kMedialMass, finger_material, kFingerColour);
    f.inner = hinge(medial, base, knuckle, axis, 0, kInnerMax);
    const Eigen::Vector3d tip = knuckle + Eigen::Vector3d(0, 0, kMedialLength);
    const int distal = add(fname + "_distal", tip, Eigen::Vector3d(0.0115, 0.008, 0.5 * kDistalLength),
                           0.5 * kDistalLength, kDistalMass, finger_material, kFingerColour);
    f.distal = hinge(distal, medial, tip, axis, 0, kDistalMax);
    f.bodies.push_back(medial);
    f.bodies.push_back(distal);
    h.finger_bodies_.insert(h.finger_bodies_.end(), f.bodies.begin(), f.bodies.end());
  }
}

Arm& Robot::arm(int i) {
  if (i < 0 || i >= arm_count()) throw std::invalid_argument("no arm " + std::to_string(i));
  return *arms_[i];
}
const Arm& Robot::arm(int i) const { return const_cast<Robot*>(this)->arm(i); }

void Robot::reset() {
  for (auto& a : arms_) {
    a->hand_.open();
    a->hand_.clear_assist_log();
    a->hand_.spread_target_ = 0;
    // The fingers are put back open (angle 0): a trial's closing test must not see the last one's.
    for (Hand::Finger& f : a->hand_.fingers_) {
      f.inner_history.fill(0.0);
      f.history_next = 0;
    }
    a->target_ = a->reference_ = WamModel::ready_pose();
    a->reference_velocity_.setZero();
  }
  for (const auto& [id, pose] : build_poses_) world_.set_pose(id, pose);
  samples_.clear();
  next_tick_ = world_.time();
}

bool Robot::grasp_assist_engaged() const {
  for (const auto& a : arms_)
    if (a->hand_.grasp_assist_engaged()) return true;
  return false;
}

void Robot::before_step(double time_s) {
  // Ticks fall on multiples of the control period (500 Hz), counted in simulated time only.
  if (time_s + 1e-12 < next_tick_) return;
  next_tick_ += kControlPeriod;
  for (auto& a : arms_) {
    a->tick(kControlPeriod);
    a->hand_.tick(world_, world_.config().grasp_assist);
  }
}

void Robot::after_step(double time_s) {
  // Sample proprioception at the end of the step that precedes each control tick.
  if (time_s + 1e-12 < next_tick_) return;
  ProprioSample s;
  s.time_s = time_s;
  for (const auto& a : arms_) {
    s.q.push_back(a->joint_positions());
    s.dq.push_back(a->joint_velocities());
    s.tau.push_back(a->joint_torques());
    s.hand_q.push_back(a->hand_.joint_positions());
  }
  samples_.push_back(std::move(s));
}

std::vector<ProprioSample> Robot::drain_proprioception() {
  std::vector<ProprioSample> out;
  out.swap(samples_);
  return out;
}

Eigen::Isometry3d Robot::zcam_pose() {
  return look_at(Eigen::Vector3d(-0.10, 0.0, 0.80), Eigen::Vector3d(0.55, -0.05, 0.0));
}

Eigen::Isometry3d Robot::head_camera_pose(int index) {
  const double y = index == 0 ? 0.05 : -0.05;
  return look_at(Eigen::Vector3d(-0.06, y, 0.70), Eigen::Vector3d(0.55, -0.05, 0.0));
}

}  // namespace grounded::sim
