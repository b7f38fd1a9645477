// Physical tests on the shipped objects (issue 5, "Done means"), on a world without the robot:
// a block dropped over the centre of each upright container lands inside and stays there while
// the container is shaken; over a flipped one it does not stay on the object and ends on the
// table; a container moved with the block inside carries it; flipping it makes the block fall out.
// Objects are moved kinematically along scripted paths (what the robot's hand would do).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/objects/object_spec.h"
#include "tests/sim/world/sim_test_util.h"

namespace grounded::sim {
namespace {

using testing::drive_kinematic;
using testing::translated;

WorldConfig bare_world() {
  WorldConfig c;
  c.with_robot = false;
  c.seed = 7;
  return c;
}

const Placement kMark{0.55, -0.1, 0.0};

// Drops the block from 8 cm above the object's top, over its centre, and lets it settle.
int drop_block(World& w, const ObjectSpec& object, const BlockSpec& block) {
  Placement p = kMark;
  p.lift = object.height + 0.08;
  p.yaw = 0.3;
  const int id = w.load_block(block, p);
  w.step_for(1.0);
  return id;
}

// Shake in place: +-3 cm along x at 3 Hz with a 1 cm vertical bounce at 6 Hz (peak accelerations
// 10.7 and 7.1 m/s^2), faded in over 0.2 s, 1.5 s in all.
void shake(World& w, int id) {
  const Eigen::Isometry3d start = w.pose(id);
  drive_kinematic(
      w, id,
      [&](double t) {
        const double fade = std::min(1.0, t / 0.2);
        const double x = 0.03 * fade * std::sin(2 * std::numbers::pi * 3 * t);
        const double z = 0.005 * fade * (1 - std::cos(2 * std::numbers::pi * 6 * t));
        return translated(start, Eigen::Vector3d(x, 0, z));
      },
      1.5);
}

std::vector<LabelledObject> all_sets() {
  std::vector<LabelledObject> all;
  for (const char* set : {"ch4", "ch5", "ch6"})
    for (auto& o : load_shipped_object_set(set)) all.push_back(o);
  return all;
}

TEST(Containment, BlockDroppedIntoEveryUprightContainerStaysWhileShaken) {
  const BlockSpec block = find_block(load_shipped_blocks(), "small_block");
  int tested = 0;
  for (const auto& o : all_sets()) {
    if (o.label != Label::Container) continue;
    World w(bare_world());
    const int obj = w.load_object(o.spec, kMark);
    const int blk = drop_block(w, o.spec, block);
    EXPECT_TRUE(w.block_inside(obj, blk)) << o.spec.set << "/" << o.spec.name << " after the drop";
    shake(w, obj);
    w.step_for(0.3);
    EXPECT_TRUE(w.block_inside(obj, blk)) << o.spec.set << "/" << o.spec.name << " after shaking";
    // Resting on the inside of the bottom, not wedged in a wall.
    EXPECT_LT(w.pose(blk).translation().z(), 0.02 + 0.02 + o.spec.base + 0.02) << o.spec.name;
    ++tested;
  }
  EXPECT_EQ(tested, 25);
}

TEST(Containment, BlockDroppedOverFlippedObjectEndsOnTheTable) {
  // A block can come to rest on a flipped object's flat bottom; when the object is then tipped by
  // 40 degrees (as grasping and moving it does) the block slides off onto the table, which no
  // container lets happen. Chapter 6's blocks are included.
  const auto blocks = load_shipped_blocks();
  int tested = 0;
  for (const auto& o : all_sets()) {
    if (o.label != Label::NonContainer) continue;
    const BlockSpec& block = find_block(blocks, tested % 3 == 0 ? "tennis_ball" : "small_block");
    World w(bare_world());
    const int obj = w.load_object(o.spec, kMark);
    const int blk = drop_block(w, o.spec, block);
    EXPECT_FALSE(w.block_inside(obj, blk)) << o.spec.name;
    const Eigen::Isometry3d start = w.pose(obj);
    // Lift 2 cm clear of the table, then tip by 40 degrees about the rim edge on the +x side.
    const double r = 0.5 * o.spec.top.maxCoeff();
    drive_kinematic(
        w, obj,
        [&](double t) {
          const double lift = 0.02 * std::min(1.0, t / 0.3);
          const double a = 40.0 * std::numbers::pi / 180 * std::clamp((t - 0.3) / 0.8, 0.0, 1.0);
          Eigen::Isometry3d p = Eigen::Translation3d(start.translation() + Eigen::Vector3d(0, 0, lift)) *
                                Eigen::Translation3d(r, 0, 0) * Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()) *
                                Eigen::Translation3d(-r, 0, 0);
          return p;
        },
        1.5);
    w.step_for(1.0);
    const Eigen::Vector3d b = w.pose(blk).translation();
    EXPECT_FALSE(w.block_inside(obj, blk)) << o.spec.name;
    EXPECT_LT(b.z(), 0.5 * block.size.maxCoeff() + 0.01) << o.spec.name << ": block at " << b.transpose();
    ++tested;
  }
  EXPECT_EQ(tested, 25);
}

TEST(Containment, MovingAContainerCarriesTheBlock) {
  const auto set = load_shipped_object_set("ch5");
  const BlockSpec block = find_block(load_shipped_blocks(), "small_block");
  for (const char* name : {"red_bucket", "metal_trash_can", "wicker_basket"}) {
    const ObjectSpec& o = find_object(set, name).spec;
    World w(bare_world());
    const int obj = w.load_object(o, kMark);
    const int blk = drop_block(w, o, block);
    ASSERT_TRUE(w.block_inside(obj, blk)) << name;
    const Eigen::Vector3d b0 = w.pose(blk).translation();
    const Eigen::Isometry3d start = w.pose(obj);
    const Eigen::Vector3d move(0.05, -0.30, 0.15);  // up and to the robot's right
    drive_kinematic(
        w, obj,
        [&](double t) {
          const double s = 0.5 - 0.5 * std::cos(std::numbers::pi * std::min(1.0, t / 2.0));
          return translated(start, s * move);
        },
        2.5);
    const Eigen::Vector3d moved = w.pose(blk).translation() - b0;
    EXPECT_TRUE(w.block_inside(obj, blk)) << name;
    EXPECT_LT((moved - move).norm(), 0.05) << name << ": block moved " << moved.transpose();
  }
}

TEST(Containment, FlippingAContainerMakesTheBlockFallOut) {
  const auto set = load_shipped_object_set("ch5");
  const BlockSpec block = find_block(load_shipped_blocks(), "small_block");
  for (const char* name : {"red_bucket", "flower_pot", "styrofoam_bucket"}) {
    const ObjectSpec& o = find_object(set, name).spec;
    World w(bare_world());
    const int obj = w.load_object(o, kMark);
    const int blk = drop_block(w, o, block);
    ASSERT_TRUE(w.block_inside(obj, blk)) << name;
    const Eigen::Isometry3d start = w.pose(obj);
    // Lift 30 cm, then turn it over about x in one second and hold.
    drive_kinematic(
        w, obj,
        [&](double t) {
          const double lift = 0.30 * std::min(1.0, t / 0.8);
          const double a = std::numbers::pi * std::clamp((t - 0.8) / 1.0, 0.0, 1.0);
          Eigen::Isometry3d p = translated(start, Eigen::Vector3d(0, 0, lift + 0.5 * o.height));
          p.rotate(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()));
          p.translate(Eigen::Vector3d(0, 0, -0.5 * o.height));
          return p;
        },
        2.5);
    w.step_for(1.0);
    EXPECT_FALSE(w.block_inside(obj, blk)) << name;
    EXPECT_LT(w.pose(blk).translation().z(), 0.03) << name << ": block should lie on the table";
  }
}

}  // namespace
}  // namespace grounded::sim
