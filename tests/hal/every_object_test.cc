// Issue 6, "each behaviour runs on every shipped object", judged from the world's ground truth
// (here in the test only), one trial per object, upright and flipped, with the protocols' grasp
// assist. The behaviours get only what the session gives them: the marks, the object's height
// and hal::grasp_width (the experimenter's measures).
//   - The training sets (ch4, ch5, ch6): chapter 5's trial (grasp the block, position the hand
//     over the object's centre, drop the block, grasp the object, move it right, shake, flip,
//     drop it); an upright container takes the block in, a flipped one does not; the flip turns
//     the object over by more than 110 degrees and tips out a block that was inside; the dropped
//     object comes to rest on the table (ch5 and ch6, the sets a protocol drops).
//   - The novel sets, which the protocols only look at: the object behaviours alone. (Dropped
//     from 42 cm the block bounces out of the shallow ceramic bowl, and a block left on a flipped
//     storage box or paint can is in the fingers' way; neither happens in a shipped protocol.)
//   - Chapter 4's push on chapter 4's objects, the only ones it is applied to.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "hal/behaviours/block_behaviours.h"
#include "hal/behaviours/object_behaviours.h"
#include "hal/behaviours/push_wave.h"
#include "hal/session/protocol.h"
#include "hal/sim/sim_robot.h"
#include "sim/world/experimenter.h"
#include "tests/hal/sim_trial.h"

namespace grounded::hal {
namespace {

using testing_sim::Trial;

struct Outcome {
  bool block_grasped = false, block_released = false, block_inside = false;
  bool grasped = false;
  double lifted_z = 0, after_move_dy = 0, after_shake_z = 0, turned_deg = 0, held_z = 0, dropped_z = 0;
  bool released = false;
  Eigen::Vector3d settled = Eigen::Vector3d::Zero();
  bool block_inside_before_flip = false, block_inside_after_flip = false, on_table_after_drop = false;
};

Outcome run_behaviours(const sim::ObjectSpec& spec, bool with_block, std::uint64_t seed) {
  Trial t(spec, seed, /*assist=*/true);  // as graphs/protocols/ch5.yaml and ch6.yaml
  SimRobot& robot = *t.robot;
  const auto object = [&] { return t.object_pose(); };
  Outcome o;
  if (with_block) {
    o.block_grasped = grasp_block(robot, t.block_mark()).grasped;
    // Over the centre, let go level: this checks the object's shape takes a block in. (The
    // protocols' leaning release bounces it out of the shallow bowl and off the bed riser's rim at
    // times; tests/hal/behaviours_test.cc measures the rates.)
    PositionAboveOptions level;
    level.release_tilt = 0;
    position_above(robot, t.object_mark(), DropPointDistribution::ch5(grasp_width(spec), 0.0), level);
    drop_block(robot);
    o.block_released = !robot.hand().grasp_succeeded();
    o.block_inside = t.world.block_inside(t.experimenter.object_id(), t.experimenter.block_id());
  }
  o.grasped = grasp_object(robot, t.object_mark(), grasp_width(spec), spec.height).grasped;
  o.lifted_z = object().translation().z();
  const double y0 = object().translation().y();
  move_right(robot);
  o.after_move_dy = object().translation().y() - y0;
  shake(robot);
  o.after_shake_z = object().translation().z();
  const Eigen::Vector3d axis_before = object().linear().col(2);
  o.block_inside_before_flip = t.world.block_inside(t.experimenter.object_id(), t.experimenter.block_id());
  flip(robot);
  o.block_inside_after_flip = t.world.block_inside(t.experimenter.object_id(), t.experimenter.block_id());
  o.turned_deg = std::acos(std::clamp(axis_before.dot(object().linear().col(2)), -1.0, 1.0)) * 180 / M_PI;
  o.held_z = object().translation().z();
  drop_object(robot);
  o.released = !robot.hand().grasp_succeeded();
  o.dropped_z = object().translation().z();
  robot.wait(1.0);  // landed and settled: on the table top, inside its extent (the sim has no floor)
  const Eigen::Vector3d at = o.settled = object().translation();
  const sim::TableConfig& table = t.world.config().table;
  o.on_table_after_drop = at.z() > -0.02 && std::abs(at.x() - table.centre.x()) < 0.5 * table.size.x() &&
                          std::abs(at.y() - table.centre.y()) < 0.5 * table.size.y();
  return o;
}

// Pushes the object from its mark and returns how far it moved along `direction`, and across it.
Eigen::Vector2d push_object(const sim::ObjectSpec& spec, PushDirection direction, std::uint64_t seed) {
  Trial t(spec, seed);
  const Eigen::Vector2d before = t.object().head<2>();
  push(*t.robot, t.object_mark(), std::max(spec.top.x(), spec.bottom.x()), direction);  // as the session
  const Eigen::Vector2d moved = t.object().head<2>() - before;
  const Eigen::Vector2d along = direction == PushDirection::TowardSelf ? Eigen::Vector2d(-1, 0) : Eigen::Vector2d(0, -1);
  return {moved.dot(along), std::abs(moved.x() * along.y() - moved.y() * along.x())};
}

struct SetCase {
  const char* set;
  bool with_block;  // chapter 5's whole trial (training sets) or the object behaviours (novel sets)
  // Whether the dropped object must come to rest on the table: the sets that chapters 5 and 6
  // grasp and drop. Of the others, which no protocol grasps, the 30 cm flipped big buckets of
  // chapter 4 and the flipped yellow pail come to rest on the table's right edge (centre 1-2 cm
  // past it) or against the robot: a wide object swings out further to the right in the flip.
  bool lands_on_table;
};

class EveryShippedObject : public testing::TestWithParam<SetCase> {};

// One trial per object, each with its own seed (object k of a set: 7 + 100 k), as a session gives
// every trial its own: with one seed for the whole set every object drew the same placement
// offset, so a draw the grasp handles badly failed many objects at once (0-8 repeated grasps of
// 20 at set seeds 7-11). A failed object grasp repeats the trial with the next attempt's seed, as
// a session does (the protocols' grasp_retries; the thesis's robot repeated 63 of its 2000).
//
// What every object must do is checked on every object. Three outcomes that the physics makes
// now and then are counted instead, and so are the repeated grasps (measured with this layout
// at base seeds 7-13 on the shipped objects, session 20):
//   - the grasp reports held but the object stays on the table: over a flipped base the level
//     release leaves the block on top at times, and the fingers close on it (flipped flower pot,
//     car trash can, small purple bucket: at most 1 a set; none in a session's 100 trials, whose
//     release leans);
//   - the dropped object rolls off the table (at most 1 a set in ch5 and ch6; 1 of 100 in a
//     chapter-5 session at 5 trials per object);
//   - the block bounces out of an upright container dropped into over its centre (chapter 4's
//     shallow small white bowl, at most 1 a set);
//   - and grasps repeated: 0-4 a set of 20 (about 1.4 on average, 6.7 % of objects); more than
//     5 would happen by chance in about 1 set in 300, and a grasp that misses the rim repeats 21.
// A change that breaks a behaviour fails many objects and every bound; one that only moves the
// physics' draws does not.
TEST_P(EveryShippedObject, TakesTheBlockInWhenUprightAndIsGraspedMovedShakenFlippedAndDropped) {
  int count = 0, retries = 0, tip_outs_checked = 0, not_handled = 0, off_table = 0, bounced_out = 0;
  for (const sim::LabelledObject& lo : sim::load_shipped_object_set(GetParam().set)) {
    const sim::ObjectSpec& spec = lo.spec;
    SCOPED_TRACE(spec.name);
    const std::uint64_t seed = 7 + 100 * std::uint64_t(count++);
    Outcome o = run_behaviours(spec, GetParam().with_block, seed);
    for (int attempt = 1; attempt <= 2 && !o.grasped; ++attempt, ++retries)
      o = run_behaviours(spec, GetParam().with_block, seed + 1000 * std::uint64_t(attempt));
    if (GetParam().with_block) {
      EXPECT_TRUE(o.block_grasped) << spec.name << ": the block was not grasped";
      EXPECT_TRUE(o.block_released) << spec.name << ": drop_block did not let the block go";
      if (spec.pose == sim::Pose::Upright && spec.open_top) {
        if (!o.block_inside) {
          ++bounced_out;
          std::printf("%s: a block dropped over the centre did not stay inside\n", spec.name.c_str());
        }
      } else {
        EXPECT_FALSE(o.block_inside) << spec.name << ": a closed or flipped object held the block";
      }
    }
    EXPECT_TRUE(o.grasped) << spec.name << ": grasp reported failed";
    EXPECT_TRUE(o.released) << spec.name << ": the hand still reports a grasp after drop_object";
    if (o.lifted_z <= 0.10) {  // the hand closed on something else; nothing below can be checked
      ++not_handled;
      std::printf("%s: reported grasped but not lifted (z %.3f)\n", spec.name.c_str(), o.lifted_z);
      continue;
    }
    EXPECT_NEAR(o.after_move_dy, -0.20, 0.03) << spec.name << " did not move 20 cm right with the hand";
    EXPECT_GT(o.after_shake_z, 0.10) << spec.name << " fell during the shake";
    EXPECT_GT(o.turned_deg, 110.0) << spec.name << " was not turned over by the flip";
    if (o.block_inside_before_flip) {
      ++tip_outs_checked;
      EXPECT_FALSE(o.block_inside_after_flip) << spec.name << ": the flip did not tip the block out";
    }
    EXPECT_LT(o.dropped_z, o.held_z - 0.05) << spec.name << " was not let go";
    if (GetParam().lands_on_table && !o.on_table_after_drop) {
      ++off_table;
      std::printf("%s: did not land on the table: at %.3f %.3f %.3f\n", spec.name.c_str(), o.settled.x(),
                  o.settled.y(), o.settled.z());
    }
  }
  EXPECT_GT(count, 0);
  // The tip-out check ran: the upright containers still held the block when the flip began.
  if (GetParam().with_block) {
    EXPECT_GT(tip_outs_checked, 0);
  }
  EXPECT_LE(not_handled, 1) << "objects reported grasped but left on the table";
  EXPECT_LE(off_table, 1) << "dropped objects that rolled off the table";
  EXPECT_LE(bounced_out, 1) << "blocks dropped over an upright container's centre that did not stay inside";
  EXPECT_LE(retries, 5) << "object grasps repeated";
}

// Each object is pushed once, toward self or toward the right alternately down the set. The hand
// travels 10 cm past first contact; the object follows it 7.6-10.4 cm (ch4, two seeds, both
// directions: the light flipped bowls and small buckets least, the open hand's fingers yield).
TEST(EveryChapter4Object, IsPushedTenCentimetres) {
  int index = 0;
  for (const sim::LabelledObject& lo : sim::load_shipped_object_set("ch4")) {
    const PushDirection d = index++ % 2 == 0 ? PushDirection::TowardSelf : PushDirection::TowardRight;
    const Eigen::Vector2d m = push_object(lo.spec, d, 9);
    EXPECT_GT(m.x(), 0.06) << lo.spec.name << " moved only " << m.x() << " m";
    EXPECT_LT(m.x(), 0.13) << lo.spec.name << " pushed " << (d == PushDirection::TowardSelf ? "toward self" : "right")
                                   << ": moved " << m.x() << " m along, " << m.y() << " m across";
    EXPECT_LT(m.y(), 0.03) << lo.spec.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Sets, EveryShippedObject,
                         testing::Values(SetCase{"ch4", true, false}, SetCase{"ch5", true, true},
                                         SetCase{"ch6", true, true}, SetCase{"ch4_novel", false, false},
                                         SetCase{"ch5_novel", false, false}),
                         [](const testing::TestParamInfo<SetCase>& info) { return std::string(info.param.set); });

}  // namespace
}  // namespace grounded::hal
