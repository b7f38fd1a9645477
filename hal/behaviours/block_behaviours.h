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
  double clear_height = 0.35;     // m: the least height of the move across to above the block (above everything)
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
// Opens the hand, goes across to above block_xy at clear_height or higher and down to approach_height
// (approach_s in all), descends in a straight line, closes, lifts straight up.
GraspResult grasp_block(Robot& robot, const Eigen::Vector2d& block_xy, const GraspBlockOptions& options = {});

struct PositionAboveOptions {
  double drop_height = 0.42;  // m: the same for every trial and object (thesis ch5); clears the tallest object
  double move_s = 2.5;        // s: straight-line move of the grasp point there
  // rad: the most the palm leans, about the fingers' closing direction (palm y), at the drop point;
  // each call draws a lean uniformly in [-release_tilt, release_tilt]; 0 releases level. A block
  // held by friction between opposed fingertips pivots about the line through its contacts, so a
  // real hand lets it go at some angle. Released level a cube lands flat and stays on any flat
  // base it hits, where the thesis's blocks "fell beside" a non-container (sections 4.3.1, 5.3):
  // on chapter 5's flipped objects the small block stays on top in 20 of 30 drops level, 6 of 30
  // at this default (29 degrees); the upright containers take it in 28 of 30 either way.
  double release_tilt = 0.5;
  std::uint64_t seed = 0;     // the drop point's and the lean's draws (one of each per call)
};
struct PositionResult {
  BehaviourSpan span;
  Eigen::Vector2d drop_point{0, 0};  // world x, y of the grasp point
  double tilt = 0;                   // rad: the palm's lean at the drop point (PositionAboveOptions;
                                     // halved or dropped where the drawn lean is out of reach)
};
// Rises to drop_height, then moves in a straight line above object_xy + an offset drawn from `where`,
// leaning the palm by the drawn tilt on the way.
PositionResult position_above(Robot& robot, const Eigen::Vector2d& object_xy, const DropPointDistribution& where,
                              const PositionAboveOptions& options = {});

struct DropBlockOptions {
  double settle_s = 1.5;  // s: after opening, for the block to fall and come to rest
};
// Opens the hand where it is and waits for the block to land.
BehaviourSpan drop_block(Robot& robot, const DropBlockOptions& options = {});

}  // namespace grounded::hal
