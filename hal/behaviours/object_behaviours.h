// The object behaviours of chapter 5 (issue 6): grasp object (detecting a failed grasp), move
// right (3 s), shake (4 s), flip (2 s), drop object (1 s). Written against hal::Robot only. The
// object's place and size are the experimenter's knowledge, passed in by the caller.
//
// grasp_object grasps the rim nearest the robot's right (palm down, F3 outside the wall, F1 and
// F2 inside), as the sim's rim-grasp test does; in the sim, holding a bucket by its rim needs
// WorldConfig.grasp_assist (friction alone lets it pivot out of the pinch; sim/README.md).
// The motions after it (move, shake, flip, drop) act on whatever the hand holds.
#pragma once
#include <Eigen/Core>

#include "hal/behaviours/behaviour.h"
#include "hal/behaviours/block_behaviours.h"
#include "hal/interfaces/robot.h"

namespace grounded::hal {

struct GraspObjectOptions {
  // One grasp for every object, upright or flipped (a behaviour that changed with the pose would
  // hand the learner the answer): the grasp point 2.5 cm inside the upper edge and 7 cm above it,
  // so the open fingertips (~8.5 cm below the grasp point) reach 1.5 cm down: over a rim, F1 and
  // F2 go inside the wall and F3 outside; over a flipped object's base, F1 and F2 press on it and
  // F3 hooks the outside. In the sim this holds every one of the 100 shipped objects
  // (tests/hal/every_object_test.cc) given the width across the closing direction; the earlier
  // 5 mm / 3.5 cm rim grasp failed on every flipped object. The inset is measured from the mark,
  // and the experimenter places objects with a 5 mm s.d.: at 1.5 cm, a draw of 1 cm away from the
  // hand left the palm 4 mm from a flipped base's edge, F3 closed on nothing, and 23 of 300
  // chapter-5 grasps failed (all of flipped objects); at 2.5 cm 1 of 300 (a probe of grasp block,
  // drop, grasp object on the 20 objects x 15 seeds; docs/reproducing.md, grasps).
  double rim_inset = 0.025;       // m: grasp point this far inside the upper edge
  double grasp_above_rim = 0.07;  // m: grasp point above the upper edge
  double approach_above = 0.15;  // m: start of the straight-line descent above the grasp point
  double lift = 0.15;            // m: straight up after closing
  double approach_s = 2.5, descend_s = 2.0, close_s = 1.0, lift_s = 2.0;
  double force_limit_n = 20.0;
  // The WAM posture the reach's IK starts from (rad, J1-J7; empty: from wherever the arm is
  // going). The arm holds the carry pose in two elbow/wrist families; the descent, lift, move and
  // shake keep the family the reach chose, and only this one lets the flip turn the object over
  // (from the other, J2 meets its limit part way). Seeded by the previous behaviour, the reach
  // fell in either, 9 and 11 of 20 objects (docs/reproducing.md, the flip).
  Eigen::VectorXd reach_posture = (Eigen::VectorXd(7) << -0.8, 0.75, 0.8, 1.85, -0.7, 0.85, -2.7).finished();
};
// object_xy: centre; top_width_m: the upper end's width along y, the closing direction (rim
// diameter, or a rectangular object's y side: hal::grasp_width); height_m: rim height.
// grasped = Hand::grasp_succeeded() after the lift (the protocol repeats a failed trial).
// The whole grasp: reach_object, close_on_object, lift_object in turn (the same commands).
GraspResult grasp_object(Robot& robot, const Eigen::Vector2d& object_xy, double top_width_m, double height_m,
                         const GraspObjectOptions& options = {});

// Its three phases, so that a protocol records only the closing of the hand (thesis ch5: "grasp
// took 1 second"; the reach to the rim and the lift are not part of the interaction):
// reach_object opens the hand, goes above the grasp point and descends onto it (approach_s +
// descend_s); close_on_object closes the hand with force_limit_n and waits close_s; lift_object
// lifts straight up by `lift` in lift_s and reports whether the hand still holds the object.
BehaviourSpan reach_object(Robot& robot, const Eigen::Vector2d& object_xy, double top_width_m, double height_m,
                           const GraspObjectOptions& options = {});
BehaviourSpan close_on_object(Robot& robot, const GraspObjectOptions& options = {});
GraspResult lift_object(Robot& robot, const Eigen::Vector2d& object_xy, double top_width_m, double height_m,
                        const GraspObjectOptions& options = {});

struct MoveRightOptions {
  double distance = 0.20;   // m, towards the robot's right (world -y)
  double duration_s = 3.0;  // thesis ch5: 3 s
};
BehaviourSpan move_right(Robot& robot, const MoveRightOptions& options = {});

struct ShakeOptions {
  double duration_s = 4.0;       // thesis ch5: 4 s
  double frequency_hz = 2.0;
  double shoulder_amplitude = 0.12;  // rad on J1 (side to side)
  double wrist_amplitude = 0.20;     // rad on J6 (peak joint speed 2 pi f a = 2.5 rad/s < 3)
  double command_period_s = 0.01;    // a new joint target every 10 ms
};
BehaviourSpan shake(Robot& robot, const ShakeOptions& options = {});

// The flip turns the grasp frame by `turn` about the world's x axis (the axis away from the
// robot), its right side down: the rim-held object swings out to the right of the grasp and ends
// with its opening down, so a block inside falls out onto the table (thesis §5.3), and the
// object hangs from the grasp (its centre level with it or below), so that the drop lets it fall.
// The grasp point moves `shift_left` to the left on the way, which keeps the swung-out object
// over the table. The path is planned before the arm moves: `steps` poses, each solved from the
// one before, so the arm stays in one elbow/wrist family; a step that would move a joint by more
// than max_step_rad (the IK jumped branch, or the turn is not reachable) ends the turn at the
// step before, rather than fling the object.
struct FlipOptions {
  double duration_s = 2.0;       // thesis ch5: 2 s
  double turn = 3 * M_PI / 4;    // rad: 135 degrees, the opening 45 degrees below horizontal
  double shift_left = 0.25;      // m towards world +y, over the turn
  int steps = 12;
  double max_step_rad = 0.5;
};
BehaviourSpan flip(Robot& robot, const FlipOptions& options = {});

// The drop opens the hand, waits open_s, then backs the hand away along its palm normal by
// back_off (a joint move, when reachable within the velocity limits), which pulls the fingers
// out of a rim they would otherwise stay hooked in.
struct DropObjectOptions {
  double duration_s = 1.0;  // thesis ch5: 1 s
  double open_s = 0.2;
  double back_off = 0.12;   // m
  double back_off_s = 0.4;
};
BehaviourSpan drop_object(Robot& robot, const DropObjectOptions& options = {});

}  // namespace grounded::hal
