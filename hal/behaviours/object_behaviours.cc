#include "hal/behaviours/object_behaviours.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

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
  robot.arm().move_cartesian(palm_down_at(grasp + Eigen::Vector3d(0, 0, o.approach_above), kGraspYaw));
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
  BehaviourSpan s{"flip", robot.now_ns(), 0};
  Eigen::VectorXd q = robot.arm().joint_state().q;
  const JointLimits& l = robot.arm().limits();
  // Twist (or pitch) the other way round when this way would pass a joint limit: the object
  // turns over either way.
  const auto turn = [&](int j, double by) {
    q[j] += (q[j] + by > l.upper[j] || q[j] + by < l.lower[j]) ? -by : by;
  };
  turn(6, o.wrist_twist);
  turn(5, o.wrist_pitch);
  const double speed = std::max(std::abs(o.wrist_twist), std::abs(o.wrist_pitch)) / o.duration_s;
  robot.arm().move_joints(q, speed);
  robot.wait(o.duration_s);
  s.end_ns = robot.now_ns();
  return s;
}

BehaviourSpan drop_object(Robot& robot, const DropObjectOptions& o) {
  check_duration(o.duration_s, "drop_object");
  BehaviourSpan s{"drop_object", robot.now_ns(), 0};
  robot.hand().open();
  robot.wait(o.duration_s);
  s.end_ns = robot.now_ns();
  return s;
}

}  // namespace grounded::hal
