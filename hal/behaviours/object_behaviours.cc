#include "hal/behaviours/object_behaviours.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "hal/behaviours/push_wave.h"

namespace grounded::hal {

namespace {
void check_duration(double s, const char* what) {
  if (!std::isfinite(s) || s <= 0) throw std::invalid_argument(std::string(what) + ": duration_s must be > 0");
}

// Where grasp_object puts the grasp point: rim_inset inside the upper edge nearest the robot's
// right, grasp_above_rim above it; the palm faces down, the fingers close along -y.
constexpr double kGraspYaw = -M_PI / 2;  // closing direction along -y: F3 outside the right-hand wall
Eigen::Vector3d grasp_point(const Eigen::Vector2d& object_xy, double top_width_m, double height_m,
                            const GraspObjectOptions& o) {
  if (!(top_width_m > 0) || !(height_m > 0) || !std::isfinite(top_width_m) || !std::isfinite(height_m))
    throw std::invalid_argument("grasp_object: top_width_m and height_m must be > 0");
  return {object_xy.x(), object_xy.y() - (0.5 * top_width_m - o.rim_inset), height_m + o.grasp_above_rim};
}
}  // namespace

BehaviourSpan reach_object(Robot& robot, const Eigen::Vector2d& object_xy, double top_width_m, double height_m,
                           const GraspObjectOptions& o) {
  const Eigen::Vector3d grasp = grasp_point(object_xy, top_width_m, height_m, o);
  BehaviourSpan s{"reach_object", robot.now_ns(), 0};
  robot.hand().open();
  const Eigen::Isometry3d approach = palm_down_at(grasp + Eigen::Vector3d(0, 0, o.approach_above), kGraspYaw);
  if (o.reach_posture.size() > 0)
    robot.arm().move_cartesian(approach, 1.0, o.reach_posture);
  else
    robot.arm().move_cartesian(approach);
  robot.wait(o.approach_s);
  robot.arm().move_linear(palm_down_at(grasp, kGraspYaw), o.descend_s);
  robot.wait(o.descend_s);
  s.end_ns = robot.now_ns();
  return s;
}

BehaviourSpan close_on_object(Robot& robot, const GraspObjectOptions& o) {
  BehaviourSpan s{"grasp_object", robot.now_ns(), 0};
  robot.hand().grasp(o.force_limit_n);
  robot.wait(o.close_s);
  s.end_ns = robot.now_ns();
  return s;
}

GraspResult lift_object(Robot& robot, const Eigen::Vector2d& object_xy, double top_width_m, double height_m,
                        const GraspObjectOptions& o) {
  const Eigen::Vector3d grasp = grasp_point(object_xy, top_width_m, height_m, o);
  GraspResult r;
  r.span = {"lift_object", robot.now_ns(), 0};
  robot.arm().move_linear(palm_down_at(grasp + Eigen::Vector3d(0, 0, o.lift), kGraspYaw), o.lift_s);
  robot.wait(o.lift_s);
  r.grasped = robot.hand().grasp_succeeded();
  r.span.end_ns = robot.now_ns();
  return r;
}

GraspResult grasp_object(Robot& robot, const Eigen::Vector2d& object_xy, double top_width_m, double height_m,
                         const GraspObjectOptions& o) {
  const std::int64_t start = robot.now_ns();
  reach_object(robot, object_xy, top_width_m, height_m, o);
  close_on_object(robot, o);
  GraspResult r = lift_object(robot, object_xy, top_width_m, height_m, o);
  r.span = {"grasp_object", start, r.span.end_ns};
  return r;
}

BehaviourSpan move_right(Robot& robot, const MoveRightOptions& o) {
  check_duration(o.duration_s, "move_right");
  BehaviourSpan s{"move_right", robot.now_ns(), 0};
  Eigen::Isometry3d t = robot.arm().grasp_pose();
  t.translation().y() -= o.distance;
  robot.arm().move_linear(t, o.duration_s);
  robot.wait(o.duration_s);
  s.end_ns = robot.now_ns();
  return s;
}

BehaviourSpan shake(Robot& robot, const ShakeOptions& o) {
  check_duration(o.duration_s, "shake");
  BehaviourSpan s{"shake", robot.now_ns(), 0};
  Eigen::VectorXd a = Eigen::VectorXd::Zero(robot.arm().dof());
  a[0] = o.shoulder_amplitude;
  a[5] = o.wrist_amplitude;
  oscillate(robot, a, o.frequency_hz, o.duration_s, o.command_period_s);
  s.end_ns = robot.now_ns();
  return s;
}

BehaviourSpan flip(Robot& robot, const FlipOptions& o) {
  check_duration(o.duration_s, "flip");
  if (o.steps < 1) throw std::invalid_argument("flip: steps must be >= 1");
  if (!std::isfinite(o.turn) || !std::isfinite(o.shift_left) || !(o.max_step_rad > 0))
    throw std::invalid_argument("flip: turn and shift_left must be finite, max_step_rad > 0");
  BehaviourSpan s{"flip", robot.now_ns(), 0};
  Arm& arm = robot.arm();
  const Eigen::Isometry3d start = arm.grasp_pose();
  // Plan: each pose solved from the joints of the one before.
  std::vector<Eigen::VectorXd> path{arm.limits().clamped(arm.joint_state().q)};
  for (int k = 1; k <= o.steps; ++k) {
    const double f = double(k) / o.steps;
    Eigen::Isometry3d pose = start;
    pose.linear() = Eigen::AngleAxisd(-o.turn * f, Eigen::Vector3d::UnitX()).toRotationMatrix() * start.linear();
    pose.translation() += Eigen::Vector3d(0, o.shift_left * f, 0);
    const std::optional<Eigen::VectorXd> q = arm.solve(pose, path.back());
    if (!q || (*q - path.back()).cwiseAbs().maxCoeff() > o.max_step_rad) break;
    path.push_back(*q);
  }
  // Move: step k ends at k/steps of the duration (on the clock, so that ticks do not add up), its
  // fastest joint at the speed that gets it there.
  const double max_speed = arm.limits().max_velocity.minCoeff();
  const auto step_end_ns = [&](int k) { return s.start_ns + std::llround(o.duration_s * 1e9 * k / o.steps); };
  const auto wait_until = [&](std::int64_t end_ns) {
    if (end_ns > robot.now_ns()) robot.wait(double(end_ns - robot.now_ns()) * 1e-9);
  };
  for (std::size_t k = 1; k < path.size(); ++k) {
    const double step_s = std::max(double(step_end_ns(int(k)) - robot.now_ns()) * 1e-9, 1e-3);
    arm.move_joints(path[k], std::clamp((path[k] - path[k - 1]).cwiseAbs().maxCoeff() / step_s, 0.05, max_speed));
    wait_until(step_end_ns(int(k)));
  }
  wait_until(step_end_ns(o.steps));  // the steps not taken: the span keeps its length
  s.end_ns = robot.now_ns();
  return s;
}

BehaviourSpan drop_object(Robot& robot, const DropObjectOptions& o) {
  check_duration(o.duration_s, "drop_object");
  if (!(o.open_s >= 0) || !(o.back_off_s > 0) || !(o.back_off >= 0) || o.open_s + o.back_off_s > o.duration_s)
    throw std::invalid_argument(
        "drop_object: need 0 <= open_s, 0 < back_off_s, 0 <= back_off, open_s + back_off_s <= duration_s");
  BehaviourSpan s{"drop_object", robot.now_ns(), 0};
  robot.hand().open();
  robot.wait(o.open_s);
  Arm& arm = robot.arm();
  Eigen::Isometry3d away = arm.grasp_pose();
  away.translation() -= o.back_off * away.linear().col(2);  // against the palm normal, out of the rim
  const Eigen::VectorXd q = arm.limits().clamped(arm.joint_state().q);
  const std::optional<Eigen::VectorXd> back = o.back_off > 0 ? arm.solve(away, q) : std::nullopt;
  const double speed = back ? (*back - q).cwiseAbs().maxCoeff() / o.back_off_s : 0.0;
  if (back && speed <= arm.limits().max_velocity.minCoeff()) arm.move_joints(*back, std::max(speed, 0.05));
  robot.wait(o.duration_s - o.open_s);
  s.end_ns = robot.now_ns();
  return s;
}

}  // namespace grounded::hal
