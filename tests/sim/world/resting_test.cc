// Objects at rest leave the solve (WorldConfig::rest_objects): an object that stands still on the
// table, touching nothing else, falls asleep where it stands and stays exactly there, still
// pressing on the table (contact state; an unchanged impulse, so the microphone hears no new
// impact when it wakes); anything that touches or moves it wakes it, and then it moves as physics
// says. Blocks never sleep.
#include <gtest/gtest.h>

#include <ode/ode.h>

#include "sim/objects/object_spec.h"
#include "tests/sim/world/sim_test_util.h"

namespace grounded::sim {
namespace {

WorldConfig bare_world(bool rest) {
  WorldConfig c;
  c.with_robot = false;
  c.seed = 7;
  c.rest_objects = rest;
  return c;
}

const Placement kMark{0.55, -0.1, 0.0};

ObjectSpec spec(const char* set, const char* name) {
  for (const auto& o : load_shipped_object_set(set))
    if (o.spec.name == name) return o.spec;
  throw std::runtime_error(std::string("no object ") + name);
}

bool touches_table(const World& w, int id) {
  for (const ContactPairState& p : w.touching())
    if (p.body_a == -1 && p.body_b == id) return true;
  return false;
}

TEST(Resting, AnObjectAloneOnTheTableFallsAsleepWhereItStandsAndStillRestsOnIt) {
  World w(bare_world(true));
  const int obj = w.load_object(spec("ch5", "red_bucket/flipped"), kMark);
  w.step_for(0.1);
  EXPECT_FALSE(w.body(obj).asleep);  // settling
  w.step_for(0.5);
  ASSERT_TRUE(w.body(obj).asleep);
  const Eigen::Isometry3d at = w.pose(obj);
  w.drain_contact_events();
  w.step_for(2.0);
  EXPECT_TRUE(w.pose(obj).isApprox(at, 0.0));  // not a nanometre of creep
  EXPECT_TRUE(touches_table(w, obj));
  // Its weight goes on pressing on the table: one event a step for the pair, as when awake.
  const auto events = w.drain_contact_events();
  ASSERT_EQ(events.size(), 2000u);
  for (const ContactEvent& e : events) {
    EXPECT_EQ(e.body_b, obj);
    EXPECT_NEAR(e.normal_impulse, w.body(obj).object.mass * 9.81 * 0.001, 0.2 * w.body(obj).object.mass * 9.81 * 0.001);
    EXPECT_EQ(e.sliding_speed, 0.0);
  }
}

TEST(Resting, WithoutRestObjectsNothingSleeps) {
  World w(bare_world(false));
  const int obj = w.load_object(spec("ch5", "red_bucket/flipped"), kMark);
  w.step_for(1.0);
  EXPECT_FALSE(w.body(obj).asleep);
}

// A block dropped on a sleeping flipped bucket wakes it when it touches, and what follows is the
// physics of a bucket that was awake all along: the same rebound from the same place (the
// bucket's creep while resting is below a micrometre, so the two runs part only slowly).
TEST(Resting, ABlockThatLandsOnASleepingObjectWakesItAndLandsAsOnAnAwakeOne) {
  const BlockSpec block = find_block(load_shipped_blocks(), "small_block");
  const ObjectSpec bucket = spec("ch5", "red_bucket/flipped");
  Eigen::Vector3d landed[2];
  for (const bool rest : {false, true}) {
    World w(bare_world(rest));
    const int obj = w.load_object(bucket, kMark);
    w.step_for(1.0);
    EXPECT_EQ(w.body(obj).asleep, rest);
    Placement p = kMark;
    p.x += 0.03;
    p.lift = bucket.height + 0.10;
    const int blk = w.load_block(block, p);
    bool woke = false;
    for (int k = 0; k < 300; ++k) {
      w.step();
      woke = woke || !w.body(obj).asleep;
    }
    EXPECT_TRUE(woke);
    landed[rest] = w.pose(blk).translation();
  }
  EXPECT_LT((landed[1] - landed[0]).norm(), 0.005) << landed[0].transpose() << " / " << landed[1].transpose();
}

TEST(Resting, MovingASleepingObjectWakesIt) {
  World w(bare_world(true));
  const int obj = w.load_object(spec("ch5", "red_bucket"), kMark);
  w.step_for(1.0);
  ASSERT_TRUE(w.body(obj).asleep);
  Eigen::Isometry3d lifted = w.pose(obj);
  lifted.translation().z() += 0.05;
  w.set_pose(obj, lifted);
  EXPECT_FALSE(w.body(obj).asleep);
  w.step_for(0.3);  // it falls back onto the table
  EXPECT_LT(w.pose(obj).translation().z(), 0.01);
  // A kinematic pusher (the tests' scripted hand) wakes it too.
  w.step_for(1.0);
  ASSERT_TRUE(w.body(obj).asleep);
  Placement p = kMark;
  p.x -= 0.25;
  p.lift = 0.05;
  const int pusher = w.load_block(find_block(load_shipped_blocks(), "purple_block"), p);
  const Eigen::Isometry3d start = w.pose(pusher);
  testing::drive_kinematic(w, pusher, [&](double t) { return testing::translated(start, Eigen::Vector3d(0.3 * t, 0, 0)); }, 1.0);
  EXPECT_GT(w.pose(obj).translation().x(), kMark.x + 0.02);  // pushed along
}

// A joint made to a sleeping object (the grasp assist's kind) makes ODE solve it again; the world
// then counts it awake, so it gets its table contacts back instead of falling through the table.
TEST(Resting, AJointToASleepingObjectWakesIt) {
  World w(bare_world(true));
  const int obj = w.load_object(spec("ch5", "red_bucket"), kMark);
  w.step_for(1.0);
  ASSERT_TRUE(w.body(obj).asleep);
  Placement p = kMark;
  p.lift = spec("ch5", "red_bucket").height + 0.05;
  const int blk = w.load_block(find_block(load_shipped_blocks(), "small_block"), p);
  dJointID j = dJointCreateFixed(w.ode_world(), nullptr);
  dJointAttach(j, w.body(blk).body.get(), w.body(obj).body.get());
  dJointSetFixed(j);
  w.step_for(0.01);
  EXPECT_FALSE(w.body(obj).asleep);
  w.step_for(1.0);
  EXPECT_GT(w.pose(obj).translation().z(), -0.01);  // still on the table top
  dJointDestroy(j);
}

}  // namespace
}  // namespace grounded::sim
