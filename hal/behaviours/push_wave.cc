#include "hal/behaviours/push_wave.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "hal/behaviours/drop_points.h"

namespace grounded::hal {

PushDirection draw_push_direction(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  return uniform01(rng) < 0.5 ? PushDirection::TowardSelf : PushDirection::TowardRight;
}

BehaviourSpan push(Robot& robot, const Eigen::Vector2d& object_xy, double object_width_m, PushDirection direction,
                   const PushOptions& o) {
  if (!std::isfinite(object_width_m) || object_width_m <= 0)
    throw std::invalid_argument("push: object_width_m " + std::to_string(object_width_m) + " must be > 0");
  BehaviourSpan s{"push", robot.now_ns(), 0};
  const Eigen::Vector2d dir = direction == PushDirection::TowardSelf ? Eigen::Vector2d(-1, 0) : Eigen::Vector2d(0, -1);
  // The fingers' closing direction across the push, so the open hand is a wide flat paddle.
  const double yaw = direction == PushDirection::TowardSelf ? M_PI / 2 : 0.0;
  const Eigen::Vector2d start = object_xy - dir * (0.5 * object_width_m + o.gap + o.hand_half_depth);
  const Eigen::Vector2d end = start + dir * (o.gap + o.distance);
  Arm& arm = robot.arm();
  robot.hand().open();
  const Eigen::Vector3d here = arm.grasp_pose().translation();
  arm.move_linear(palm_down_at({here.x(), here.y(), std::max(here.z(), o.clear_height)}, yaw), o.travel_s / 3);
  robot.wait(o.travel_s / 3);
  arm.move_linear(palm_down_at({start.x(), start.y(), o.clear_height}, yaw), o.travel_s * 2 / 3);
  robot.wait(o.travel_s * 2 / 3);
  arm.move_linear(palm_down_at({start.x(), start.y(), o.push_height}, yaw), o.descend_s);
  robot.wait(o.descend_s);
  arm.move_linear(palm_down_at({end.x(), end.y(), o.push_height}, yaw), o.push_s);
  robot.wait(o.push_s);
  arm.move_linear(palm_down_at({end.x(), end.y(), o.clear_height}, yaw), o.retreat_s);
  robot.wait(o.retreat_s);
  s.end_ns = robot.now_ns();
  return s;
}

void oscillate(Robot& robot, const Eigen::VectorXd& amplitudes, double frequency_hz, double duration_s,
               double command_period_s) {
  if (!std::isfinite(duration_s) || duration_s <= 0 || !std::isfinite(command_period_s) || command_period_s <= 0 ||
      !std::isfinite(frequency_hz) || frequency_hz <= 0)
    throw std::invalid_argument("oscillate: frequency_hz, duration_s and command_period_s must be > 0");
  Arm& arm = robot.arm();
  if (amplitudes.size() != arm.dof())
    throw std::invalid_argument("oscillate: " + std::to_string(amplitudes.size()) + " amplitudes for " +
                                std::to_string(arm.dof()) + " joints");
  const Eigen::VectorXd held = arm.joint_state().q;
  const double speed = arm.limits().max_velocity.minCoeff();
  const long n = std::lround(duration_s / command_period_s);
  for (long k = 1; k <= n; ++k) {
    arm.move_joints(held + amplitudes * std::sin(2 * M_PI * frequency_hz * k * command_period_s), speed);
    robot.wait(command_period_s);
  }
  arm.move_joints(held, 1.0);
}

BehaviourSpan wave(Robot& robot, const WaveOptions& o) {
  if (o.times < 1 || !(o.period_s > 0)) throw std::invalid_argument("wave: times must be >= 1 and period_s > 0");
  BehaviourSpan s{"wave", robot.now_ns(), 0};
  Eigen::VectorXd a = Eigen::VectorXd::Zero(robot.arm().dof());
  a[0] = o.shoulder_amplitude;
  oscillate(robot, a, 1.0 / o.period_s, o.times * o.period_s, o.command_period_s);
  s.end_ns = robot.now_ns();
  return s;
}

}  // namespace grounded::hal
