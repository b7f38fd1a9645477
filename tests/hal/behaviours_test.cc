// The behaviours on the simulation, judged from the world's ground truth (here in the test only;
// the behaviours see only the HAL and the experimenter's marks).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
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

using testing_sim::physics_only;
using testing_sim::Trial;

// With the grasp assist, as every shipped protocol runs: by friction alone the hand loses the block
// on the way to the drop point in 2-4 of 20 seeds (sim/README.md).
TEST(Behaviours, GraspBlockLiftsItAndDropBlockLetsItFallIntoTheContainer) {
  Trial t("red_bucket", 21, true);
  const GraspResult g = grasp_block(*t.robot, t.block_mark());
  EXPECT_TRUE(g.grasped);
  EXPECT_EQ(g.span.name, "grasp_block");
  EXPECT_EQ(g.span.end_ns - g.span.start_ns, 7'000'000'000);  // 2.5 + 1.5 + 1 + 2 s
  EXPECT_GT(t.block().z(), 0.18) << "the block was not lifted";
  // Straight above the centre (s.d. 0): it must land inside.
  const PositionResult p = position_above(*t.robot, t.object_mark(), DropPointDistribution::ch5(0.24, 0.0));
  EXPECT_EQ(p.drop_point, t.object_mark());
  EXPECT_LT((t.robot->arm().grasp_pose().translation().head<2>() - p.drop_point).norm(), 0.01);
  EXPECT_NEAR(t.robot->arm().grasp_pose().translation().z(), 0.42, 0.01);
  EXPECT_GT(t.block().z(), 0.30) << "the block was lost on the way";
  drop_block(*t.robot);
  EXPECT_FALSE(t.robot->hand().grasp_succeeded());
  EXPECT_TRUE(t.world.block_inside(t.experimenter.object_id(), t.experimenter.block_id()));
}

// The ready pose holds the hand over the object's mark. Going out to the block must not touch the
// object: a joint-space move there swept the open fingers through the rim of chapter 4's big red
// bucket and knocked it over in 9 of 20 trials (these two seeds among them), and then the hand closed
// on the fallen bucket and reported a grasp.
TEST(Behaviours, GraspBlockLeavesTheObjectBesideItWhereItWas) {
  for (const auto& o : sim::load_shipped_object_set("ch4")) {
    for (const std::uint64_t seed : {1012u, 1013u}) {
      Trial t(o.spec, seed, true);
      const Eigen::Vector3d before = t.object();
      const Eigen::Vector3d axis_before = t.object_pose().linear().col(2);
      const GraspResult g = grasp_block(*t.robot, t.block_mark());
      SCOPED_TRACE(o.spec.name + ", seed " + std::to_string(seed));
      EXPECT_LT((t.object() - before).norm(), 0.005) << "the object was moved";
      EXPECT_GT(t.object_pose().linear().col(2).dot(axis_before), 0.999) << "the object was tipped";
      EXPECT_TRUE(g.grasped);
      EXPECT_GT(t.block().z(), 0.18) << "the block was not lifted";
    }
  }
}

TEST(Behaviours, GraspOnNothingIsReportedAsFailed) {
  sim::World world;
  SimRobot robot(world, physics_only());
  const GraspResult g = grasp_block(robot, Eigen::Vector2d(0.45, -0.35));
  EXPECT_FALSE(g.grasped);
}

// Chapter 5: "the small block fell inside the container during approximately 70% of all trials
// with containers". Round robin over the ch5 containers, one trial each per pass.
TEST(Behaviours, Chapter5DropLandsInsideAnUprightContainerAboutSeventyPercent) {
  const char* env = std::getenv("GROUNDED_HAL_DROP_TRIALS");  // more trials when measuring by hand
  const int trials = env ? std::atoi(env) : 10;
  const char* names[] = {"red_bucket", "green_bucket", "purple_bucket", "wicker_basket", "metal_trash_can",
                         "flower_pot", "styrofoam_bucket", "potpourri_basket", "car_trash_can", "bed_riser"};
  int inside = 0, grasped = 0;
  for (int i = 0; i < trials; ++i) {
    Trial t(names[i % 10], 100 + i);
    if (!grasp_block(*t.robot, t.block_mark()).grasped) continue;
    ++grasped;
    position_above(*t.robot, t.object_mark(), drop_points(DropPointSpec{}, t.spec), PositionAboveOptions{.seed = 7u + i});
    drop_block(*t.robot);
    inside += t.world.block_inside(t.experimenter.object_id(), t.experimenter.block_id()) ? 1 : 0;
  }
  // As the thesis, a trial whose grasp failed is repeated, not counted: the rate is over drops.
  const double rate = static_cast<double>(inside) / grasped;
  std::printf("ch5 drop: %d of %d drops inside (%d trials), rate %.2f\n", inside, grasped, trials, rate);
  EXPECT_GE(grasped, 0.9 * trials);
  EXPECT_GE(rate, 0.5);
  EXPECT_LE(rate, 0.9);
}

}  // namespace
}  // namespace grounded::hal

namespace grounded::hal {
namespace {

// Chapter 5's object behaviours on a rim-grasped bucket (the sim needs the grasp assist for it).
// The release's lean: drawn from the seed within +-release_tilt, about the fingers' closing
// direction; 0 keeps the palm level.
TEST(Behaviours, PositionAboveLeansThePalmByTheDrawnTilt) {
  const auto palm_lean = [](Robot& robot) {
    const Eigen::Vector3d palm_z = robot.arm().grasp_pose().linear().col(2);
    return std::acos(std::clamp(-palm_z.z(), -1.0, 1.0));
  };
  double tilts[2];
  for (int level = 0; level < 2; ++level) {
    Trial t("red_bucket", 31);
    ASSERT_TRUE(grasp_block(*t.robot, t.block_mark()).grasped);
    PositionAboveOptions o;
    o.seed = 5;
    if (level) o.release_tilt = 0;
    const PositionResult p = position_above(*t.robot, t.object_mark(), DropPointDistribution::ch5(0.24), o);
    tilts[level] = p.tilt;
    EXPECT_LE(std::abs(p.tilt), o.release_tilt);
    EXPECT_NEAR(palm_lean(*t.robot), std::abs(p.tilt), 0.03);
    EXPECT_GT(t.block().z(), 0.30) << "the block was lost on the way";
  }
  EXPECT_GT(std::abs(tilts[0]), 0.01) << "seed 5 drew no lean";
  EXPECT_EQ(tilts[1], 0.0);
  PositionAboveOptions again;
  again.seed = 5;
  Trial t("red_bucket", 31);
  ASSERT_TRUE(grasp_block(*t.robot, t.block_mark()).grasped);
  EXPECT_EQ(position_above(*t.robot, t.object_mark(), DropPointDistribution::ch5(0.24), again).tilt, tilts[0]);
}

// Where a leaning palm is out of reach (chapter 4's farthest drop points) the lean is halved or
// dropped, not refused: the same seed's lean in reach and at the edge of the workspace.
TEST(Behaviours, PositionAboveLeansLessWhereTheLeanIsOutOfReach) {
  const Eigen::Vector2d near(0.55, -0.10), far(0.72, 0.04);
  int reduced = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    double tilt[2];
    for (int i = 0; i < 2; ++i) {
      Trial t("red_bucket", 40);
      ASSERT_TRUE(grasp_block(*t.robot, t.block_mark()).grasped);
      PositionAboveOptions o;
      o.seed = seed;
      o.release_tilt = 1.0;
      tilt[i] = position_above(*t.robot, i ? far : near, DropPointDistribution::ch5(0.24, 0.0), o).tilt;
    }
    EXPECT_TRUE(tilt[1] == tilt[0] || tilt[1] == tilt[0] / 2 || tilt[1] == 0) << tilt[0] << " became " << tilt[1];
    reduced += tilt[1] != tilt[0];
  }
  EXPECT_GT(reduced, 0) << "every lean was in reach at the far point: the test does not test the fallback";
}

// Chapter 5's drop on the flipped objects: "during trials with non-containers the block fell on
// the table" (thesis section 5.3). Released at the default lean it mostly does (1 of these 10
// stays on top); released level, 5 of these 10 stay (20 of 30 in a longer probe), which fails here.
TEST(Behaviours, Chapter5DropOnAFlippedObjectMostlyEndsOnTheTable) {
  const char* names[] = {"red_bucket", "green_bucket", "purple_bucket", "wicker_basket", "metal_trash_can",
                         "flower_pot", "styrofoam_bucket", "potpourri_basket", "car_trash_can", "bed_riser"};
  int on_top = 0, drops = 0;
  for (int i = 0; i < 10; ++i) {
    Trial t(std::string(names[i]) + "/flipped", 300 + i);
    if (!grasp_block(*t.robot, t.block_mark()).grasped) continue;
    ++drops;
    // The session's draw over a flipped object (graphs/protocols/ch5.yaml: sd 0.25 of the width).
    position_above(*t.robot, t.object_mark(), drop_points(DropPointSpec{}, t.spec), PositionAboveOptions{.seed = 11u + i});
    drop_block(*t.robot);
    on_top += t.block().z() > 0.6 * t.spec.height ? 1 : 0;
  }
  std::printf("ch5 drop on flipped objects: %d of %d stayed on top\n", on_top, drops);
  EXPECT_GE(drops, 9);
  EXPECT_LE(on_top, 4);
}

TEST(Behaviours, GraspObjectMoveShakeFlipAndDropObject) {
  Trial t("red_bucket", 5, /*assist=*/true);
  const GraspResult g = grasp_object(*t.robot, t.object_mark(), t.spec.top.x(), t.spec.height);
  ASSERT_TRUE(g.grasped);
  EXPECT_GT(t.object().z(), 0.10) << "the bucket was not lifted";
  const Eigen::Vector3d before = t.object();
  const BehaviourSpan m = move_right(*t.robot);
  EXPECT_EQ(m.end_ns - m.start_ns, 3'000'000'000);
  EXPECT_NEAR(t.object().y() - before.y(), -0.20, 0.03);
  const BehaviourSpan s = shake(*t.robot);
  EXPECT_EQ(s.end_ns - s.start_ns, 4'000'000'000);
  EXPECT_GT(t.object().z(), 0.10) << "dropped while shaking";
  const Eigen::Matrix3d upright = t.world.pose(t.experimenter.object_id()).linear();
  flip(*t.robot);
  const Eigen::Matrix3d flipped = t.world.pose(t.experimenter.object_id()).linear();
  // The bucket's axis turned by a large angle, its opening now facing down.
  EXPECT_LT(upright.col(2).dot(flipped.col(2)), std::cos(0.8));
  EXPECT_LT(flipped.col(2).z(), -0.5);
  const double held_z = t.object().z();
  const BehaviourSpan d = drop_object(*t.robot);
  EXPECT_EQ(d.end_ns - d.start_ns, 1'000'000'000);
  EXPECT_FALSE(t.robot->hand().grasp_succeeded());
  EXPECT_LT(t.object().z(), held_z - 0.05) << "not dropped";
}

// A flip whose path the arm cannot follow (here every step moves a joint by more than the 1 mrad
// allowed) turns no further than the last step it could take, here none, and still lasts its
// 2 s; options that make no path are refused.
TEST(Behaviours, AFlipStopsWhereItsPathEnds) {
  Trial t("red_bucket", 5, /*assist=*/true);
  ASSERT_TRUE(grasp_object(*t.robot, t.object_mark(), t.spec.top.x(), t.spec.height).grasped);
  const Eigen::VectorXd before = t.robot->arm().joint_state().q;
  FlipOptions o;
  o.max_step_rad = 1e-3;
  const BehaviourSpan s = flip(*t.robot, o);
  EXPECT_EQ(s.end_ns - s.start_ns, 2'000'000'000);
  EXPECT_LT((t.robot->arm().joint_state().q - before).cwiseAbs().maxCoeff(), 0.02);
  EXPECT_THROW(flip(*t.robot, FlipOptions{.steps = 0}), std::invalid_argument);
  EXPECT_THROW(drop_object(*t.robot, DropObjectOptions{.duration_s = 0.5}), std::invalid_argument);  // 0.2 + 0.4 > 0.5
}

// The grasp-success report agrees with the ground truth: a held object, upright and flipped (the
// same grasp for both), and a grasp where the object is not (the experimenter's mark is 25 cm
// off), which must be reported as failed so that the protocol repeats the trial. (Without the
// grasp assist a rim grasp can slip out while the fingers stay stalled on the rim; the
// finger-stall detector then reports it held: sim/README.md.)
TEST(Behaviours, GraspObjectReportsWhetherItHoldsTheObject) {
  for (const char* name : {"red_bucket", "red_bucket/flipped", "bed_riser/flipped"}) {
    Trial t(name, 5, /*assist=*/true);
    const double upper = t.spec.pose == sim::Pose::Upright ? t.spec.top.x() : t.spec.bottom.x();
    const GraspResult g = grasp_object(*t.robot, t.object_mark(), upper, t.spec.height);
    EXPECT_TRUE(g.grasped) << name;
    EXPECT_GT(t.object().z(), 0.10) << name << " was not lifted";
  }
  Trial t("red_bucket", 5, /*assist=*/true);
  const GraspResult g = grasp_object(*t.robot, t.object_mark() + Eigen::Vector2d(-0.25, 0), t.spec.top.x(), t.spec.height);
  EXPECT_FALSE(g.grasped);
  EXPECT_LT(t.object().z(), 0.02);
}

// The experimenter puts an object down within a few millimetres of its mark (5 mm s.d.), and the
// grasp is planned from the mark: it must still hold when the object lies 12 mm (2.4 s.d.) further
// from the hand than marked, where the palm is nearest a flipped base's edge. With the rim inset
// of 1.5 cm this left the palm 3 mm from the edge and F3 closed on nothing.
TEST(Behaviours, GraspObjectHoldsAnObjectPlacedOffItsMark) {
  for (const char* name : {"wicker_basket/flipped", "green_bucket/flipped", "bed_riser/flipped", "red_bucket"}) {
    Trial t(name, 5, /*assist=*/true);
    Eigen::Isometry3d pose = t.object_pose();
    pose.translation() = Eigen::Vector3d(t.object_mark().x(), t.object_mark().y() + 0.012, pose.translation().z());
    t.world.set_pose(t.experimenter.object_id(), pose);
    t.robot->wait(0.2);  // settled where it was put
    const GraspResult g = grasp_object(*t.robot, t.object_mark(), grasp_width(t.spec), t.spec.height);  // as the session
    EXPECT_TRUE(g.grasped) << name;
    EXPECT_GT(t.object().z(), 0.10) << name << " was not lifted";
  }
}

// Without the grasp assist, friction alone does not hold a rim-grasped bucket (sim/README.md:
// the fingertips' point contacts cannot bear the moment of its weight about the rim), and the
// report must say so: the object slips out during the lift while the fingers are still closing
// short of their stop, which a test of finger position alone took for a hold.
TEST(Behaviours, GraspObjectWithoutTheAssistReportsWhatTheFingersHold) {
  for (std::uint64_t seed : {0, 1, 2}) {
    Trial t("red_bucket", seed, /*assist=*/false);
    const GraspResult g = grasp_object(*t.robot, t.object_mark(), t.spec.top.x(), t.spec.height);
    EXPECT_EQ(g.grasped, t.object().z() > 0.10) << "seed " << seed << ": object at z " << t.object().z();
  }
  // What friction does hold, the small block, is reported held.
  for (std::uint64_t seed : {0, 1, 2}) {
    Trial t("red_bucket", seed, /*assist=*/false);
    EXPECT_TRUE(grasp_block(*t.robot, t.block_mark()).grasped) << "seed " << seed;
    EXPECT_GT(t.block().z(), 0.2) << "seed " << seed;
  }
}

// Same seeds, same calls: the same world, bit for bit, after a whole behaviour sequence.
TEST(Behaviours, SequenceIsDeterministicForASeed) {
  auto run = [](std::uint64_t seed) {
    Trial t("green_bucket", seed);
    grasp_block(*t.robot, t.block_mark());
    position_above(*t.robot, t.object_mark(), DropPointDistribution::ch4(), PositionAboveOptions{.seed = seed});
    drop_block(*t.robot, DropBlockOptions{.settle_s = 0.5});
    double sum = 0;
    for (const ProprioSample& p : t.robot->proprioception().drain()) sum += p.q.sum() + p.tau.sum();
    return std::make_pair(t.world.state_hash(), sum);
  };
  const auto a = run(3), b = run(3), c = run(4);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
  EXPECT_NE(a.first, c.first);
}

}  // namespace
}  // namespace grounded::hal

namespace grounded::hal {
namespace {

// Chapter 4's push: the object moves about 10 cm in the pushed direction, not much across it.
TEST(Behaviours, PushMovesTheObjectTenCentimetresTowardSelfOrRight) {
  for (PushDirection d : {PushDirection::TowardSelf, PushDirection::TowardRight}) {
    Trial t("red_bucket", 8);
    const Eigen::Vector3d before = t.object();
    push(*t.robot, t.object_mark(), t.spec.top.x(), d);
    const Eigen::Vector2d moved = (t.object() - before).head<2>();
    const Eigen::Vector2d dir = d == PushDirection::TowardSelf ? Eigen::Vector2d(-1, 0) : Eigen::Vector2d(0, -1);
    std::printf("push %s: object moved (%.3f, %.3f) m\n", d == PushDirection::TowardSelf ? "toward self" : "toward right",
                moved.x(), moved.y());
    EXPECT_NEAR(moved.dot(dir), 0.10, 0.03) << "direction " << static_cast<int>(d) << ": moved " << moved.transpose();
    EXPECT_LT(std::abs(moved.x() * dir.y() - moved.y() * dir.x()), 0.03);
  }
  int self = 0;
  for (std::uint64_t s = 0; s < 1000; ++s) self += draw_push_direction(s) == PushDirection::TowardSelf;
  EXPECT_NEAR(self, 500, 60);
}

// Chapter 6's wave: the held object swings back and forth four times and is still held.
TEST(Behaviours, WaveSwingsTheHeldObjectFourTimes) {
  Trial t("red_bucket", 6, /*assist=*/true);
  ASSERT_TRUE(grasp_object(*t.robot, t.object_mark(), t.spec.top.x(), t.spec.height).grasped);
  const Eigen::Vector3d held = t.object();
  t.robot->proprioception().drain();
  const double j1 = t.robot->arm().joint_state().q[0];
  const BehaviourSpan w = wave(*t.robot);
  EXPECT_EQ(w.end_ns - w.start_ns, 3'400'000'000);  // 4 x 0.85 s
  // From the measured J1: four swings out and back, about +-0.25 rad. The arm lags its commands
  // (the last swing comes back after the behaviour returns), so read half a second on.
  t.robot->wait(0.5);
  int crossings = 0;
  double lo = 0, hi = 0, previous = 0;
  for (const ProprioSample& p : t.robot->proprioception().drain()) {
    const double d = p.q[0] - j1;
    lo = std::min(lo, d);
    hi = std::max(hi, d);
    if (previous < -0.05 && d >= -0.05) ++crossings;  // one upward crossing per cycle
    previous = d;
  }
  EXPECT_EQ(crossings, 4);
  EXPECT_GT(hi, 0.2);
  EXPECT_LT(lo, -0.2);
  EXPECT_LT((t.object() - held).norm(), 0.03) << "the object is not back where the wave started";
  EXPECT_GT(t.object().z(), 0.10) << "dropped while waving";
}

// Chapter 6's wave is brisk enough to throw a block off a flipped object's flat base, and the
// walls of an upright container keep one inside. The block is put there by hand (the test's
// experimenter), so the landing plays no part.
TEST(Behaviours, WaveThrowsABlockOffAFlatBaseButNotOutOfAContainer) {
  for (const bool flipped : {true, false}) {
    Trial t(flipped ? "red_bucket/flipped" : "red_bucket", 8, /*assist=*/true);
    const Eigen::Vector3d o = t.object();
    Eigen::Isometry3d on = Eigen::Isometry3d::Identity();
    // On top of the flipped bucket's base, or on the upright one's bottom (0.02 m: the block's half),
    // 3 cm to the left of the centre: on the right the open fingers land on it and the grasp fails.
    on.translation() = Eigen::Vector3d(o.x(), o.y() + 0.03, flipped ? t.spec.height + 0.021 : 0.03);
    t.world.set_pose(t.experimenter.block_id(), on);
    t.robot->wait(0.5);
    ASSERT_GT(t.block().z(), flipped ? t.spec.height : 0.0);
    ASSERT_TRUE(grasp_object(*t.robot, t.object_mark(), grasp_width(t.spec), t.spec.height).grasped);
    wave(*t.robot);
    t.robot->wait(0.5);
    if (flipped)
      EXPECT_LT(t.block().z(), 0.05) << "the block rode on the flipped base through the wave";
    else
      EXPECT_TRUE(t.world.block_inside(t.experimenter.object_id(), t.experimenter.block_id()))
          << "the wave threw the block out of the container";
  }
}

}  // namespace
}  // namespace grounded::hal
