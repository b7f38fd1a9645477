// The block behaviours of the thesis (issue 6): grasp block, position the hand above the object,
// drop block. Written against hal::Robot only, so they run unchanged on every binding. They use
// the robot's own sensing (proprioception, grasp success) and the experimenter's knowledge passed
// in by the caller (where the block and the object were put: the marks); never ground truth.
//
// Heights are of the grasp point (between the fingertips) above the table (z = 0), metres.
// Durations are simulated/real seconds on the session clock. Defaults: the sim's WAM geometry;
// the thesis gives no numbers for them. Throws what the HAL throws (limits, unreachable target).
#pragma once
#include <Eigen/Core>
#include <cmath>
#include <cstdint>

#include "hal/behaviours/behaviour.h"
#include "hal/behaviours/drop_points.h"
#include "hal/interfaces/robot.h"

namespace grounded::hal {

struct GraspBlockOptions {
  double approach_height = 0.25;  // m: above the block before descending
  double grasp_height = 0.085;    // m: open fingertips just clear the table
  double lift_height = 0.30;      // m: after closing
  // rad: closing direction of the fingers (palm y). pi/2 closes them along the table's x, so the
  // open fingers stay clear of a large object beside the block (at 0 they brush a 30 cm bucket).
  double yaw = M_PI / 2;
  double approach_s = 2.5, descend_s = 1.5, close_s = 1.0, lift_s = 2.0;
  double force_limit_n = 20.0;    // N, Hand::grasp
};
struct GraspResult {
  BehaviourSpan span;
  bool grasped = false;  // Hand::grasp_succeeded() after the lift
};
// Opens the hand, goes above block_xy, descends in a straight line, closes, lifts straight up.
GraspResult grasp_block(Robot& robot, const Eigen::Vector2d& block_xy, const GraspBlockOptions& options = {});

struct PositionAboveOptions {
  double drop_height = 0.42;  // m: the same for every trial and object (thesis ch5); clears the tallest object
  double move_s = 2.5;        // s: straight-line move of the grasp point there
  std::uint64_t seed = 0;     // the drop point's draw (one draw per call)
};
struct PositionResult {
  BehaviourSpan span;
  Eigen::Vector2d drop_point{0, 0};  // world x, y of the grasp point
};
// Rises to drop_height, then moves in a straight line above object_xy + an offset drawn from `where`.
PositionResult position_above(Robot& robot, const Eigen::Vector2d& object_xy, const DropPointDistribution& where,
                              const PositionAboveOptions& options = {});

struct DropBlockOptions {
  double settle_s = 1.5;  // s: after opening, for the block to fall and come to rest
};
// Opens the hand where it is and waits for the block to land.
BehaviourSpan drop_block(Robot& robot, const DropBlockOptions& options = {});

}  // namespace grounded::hal
