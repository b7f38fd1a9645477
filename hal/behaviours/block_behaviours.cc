#include "hal/behaviours/block_behaviours.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

namespace grounded::hal {

GraspResult grasp_block(Robot& robot, const Eigen::Vector2d& block_xy, const GraspBlockOptions& o) {
  GraspResult r;
  r.span = {"grasp_block", robot.now_ns(), 0};
  Arm& arm = robot.arm();
  robot.hand().open();
  // Across in a straight line at the hand's height (at least clear_height), then straight down to
  // approach_height. The ready pose holds the hand over the object's mark, and a joint-space move
  // from there dipped while it went out: its open fingers caught the rim of chapter 4's big red
  // bucket (30 cm across) and knocked it over in 9 of 20 trials, before the block was grasped.
  const Eigen::Vector3d here = arm.grasp_pose().translation();
  const double across_s = o.approach_s * 2 / 3;
  arm.move_linear(palm_down_at({block_xy.x(), block_xy.y(), std::max(here.z(), o.clear_height)}, o.yaw), across_s);
  robot.wait(across_s);
  arm.move_linear(palm_down_at({block_xy.x(), block_xy.y(), o.approach_height}, o.yaw), o.approach_s - across_s);
  robot.wait(o.approach_s - across_s);
  arm.move_linear(palm_down_at({block_xy.x(), block_xy.y(), o.grasp_height}, o.yaw), o.descend_s);
  robot.wait(o.descend_s);
  robot.hand().grasp(o.force_limit_n);
  robot.wait(o.close_s);
  arm.move_linear(palm_down_at({block_xy.x(), block_xy.y(), o.lift_height}, o.yaw), o.lift_s);
  robot.wait(o.lift_s);
  r.grasped = robot.hand().grasp_succeeded();
  r.span.end_ns = robot.now_ns();
  return r;
}

PositionResult position_above(Robot& robot, const Eigen::Vector2d& object_xy, const DropPointDistribution& where,
                              const PositionAboveOptions& o) {
  PositionResult r;
  r.span = {"position_above", robot.now_ns(), 0};
  std::mt19937_64 rng(o.seed);
  r.drop_point = object_xy + where.sample(rng);
  // Drawn after the drop point, so a level release (tilt 0) draws the same points as before.
  r.tilt = std::uniform_real_distribution<double>(-o.release_tilt, o.release_tilt)(rng);
  Arm& arm = robot.arm();
  const Eigen::Isometry3d now = arm.grasp_pose();
  // Keep the current palm orientation's yaw: palm y in the world's xy plane.
  const Eigen::Vector3d palm_y = now.linear().col(1);
  const double yaw = std::atan2(palm_y.y(), palm_y.x());
  // Rise first (a third of the time), then across: the block never sweeps low over the object.
  const double rise_s = o.move_s / 3;
  const Eigen::Vector3d here = now.translation();
  arm.move_linear(palm_down_at({here.x(), here.y(), std::max(here.z(), o.drop_height)}, yaw), rise_s);
  robot.wait(rise_s);
  const Eigen::Isometry3d level = palm_down_at({r.drop_point.x(), r.drop_point.y(), o.drop_height}, yaw);
  const Eigen::Vector3d lean_axis(std::cos(yaw), std::sin(yaw), 0);
  Eigen::Isometry3d target = level;
  // At the edge of the workspace (chapter 4's drops reach 20 cm past the object) a leaning palm
  // may be out of reach: lean half as far, then not at all (the level pose fails as it always did).
  for (const double share : {1.0, 0.5, 0.0}) {
    target.linear() = Eigen::AngleAxisd(share * r.tilt, lean_axis) * level.linear();
    if (r.tilt == 0.0 || share == 0.0 || arm.reachable(target)) {
      r.tilt *= share;
      break;
    }
  }
  arm.move_linear(target, o.move_s - rise_s);
  robot.wait(o.move_s - rise_s);
  r.span.end_ns = robot.now_ns();
  return r;
}

BehaviourSpan drop_block(Robot& robot, const DropBlockOptions& o) {
  BehaviourSpan s{"drop_block", robot.now_ns(), 0};
  robot.hand().open();
  robot.wait(o.settle_s);
  s.end_ns = robot.now_ns();
  return s;
}

}  // namespace grounded::hal
