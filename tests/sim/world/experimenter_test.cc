// The experimenter: seeded resets at the marks, domain randomisation within its bounds, a block
// that left the table is reported and can be put back; ground truth and contact events.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/robot/robot.h"
#include "sim/world/experimenter.h"

namespace grounded::sim {
namespace {

WorldConfig bare_world() {
  WorldConfig c;
  c.with_robot = false;
  return c;
}

TEST(Experimenter, SameSeedSamePlacementAndNoiseWithinBounds) {
  World w(bare_world());
  Experimenter e(w);
  const ObjectSpec bucket = find_object(load_shipped_object_set("ch5"), "red_bucket").spec;
  const BlockSpec block = find_block(load_shipped_blocks(), "small_block");
  const TrialSetup a = e.reset(bucket, block, 11);
  const Eigen::Isometry3d pa = w.pose(e.object_id());
  const TrialSetup b = e.reset(bucket, block, 11);
  EXPECT_EQ(pa.translation(), w.pose(e.object_id()).translation());
  EXPECT_EQ(a.block.x, b.block.x);
  EXPECT_EQ(a.object_friction_scale, b.object_friction_scale);
  const TrialSetup c = e.reset(bucket, block, 12);
  EXPECT_NE(a.object.x, c.object.x);
  // Over many seeds: placement sd ~5 mm around the mark, spreads inside +-10 %.
  double sum = 0, sum2 = 0;
  const int n = 200;
  for (int s = 0; s < n; ++s) {
    const TrialSetup t = e.reset(bucket, block, 1000 + s);
    const double dx = t.object.x - 0.55;
    sum += dx;
    sum2 += dx * dx;
    EXPECT_LE(std::abs(t.block_mass_scale - 1), 0.1 + 1e-12);
    EXPECT_LE(std::abs(t.object_friction_scale - 1), 0.1 + 1e-12);
    EXPECT_LE(t.object_colour_jitter.cwiseAbs().maxCoeff(), 0.03f + 1e-6f);
  }
  const double sd = std::sqrt(sum2 / n - (sum / n) * (sum / n));
  EXPECT_NEAR(sd, 0.005, 0.0015);
  EXPECT_NEAR(sum / n, 0.0, 0.0015);
  EXPECT_EQ(w.body_count(), 2 * (n + 3));  // ids are never reused; old bodies are gone
  EXPECT_EQ(w.ground_truth().bodies.size(), 2u);
}

TEST(Experimenter, ReportsABlockThatLeftTheTableAndPutsItBack) {
  World w(bare_world());
  ExperimenterConfig cfg;
  cfg.randomise = false;
  Experimenter e(w, cfg);
  const ObjectSpec bucket = find_object(load_shipped_object_set("ch5"), "red_bucket").spec;
  e.reset(bucket, find_block(load_shipped_blocks(), "tennis_ball"), 1);
  w.step_for(0.2);
  EXPECT_FALSE(e.block_off_table());
  // Roll the ball off the robot's right edge of the table (y = -0.7).
  w.set_velocity(e.block_id(), Eigen::Vector3d(0, -1.5, 0), Eigen::Vector3d(1.5 / 0.0335, 0, 0));
  w.step_for(1.5);
  EXPECT_TRUE(e.block_off_table());
  EXPECT_LT(w.pose(e.block_id()).translation().z(), 0.0);
  e.replace_block();
  w.step_for(0.3);
  EXPECT_FALSE(e.block_off_table());
  EXPECT_NEAR(w.pose(e.block_id()).translation().x(), cfg.block_mark.x, 0.01);
}

TEST(ContactEvents, ImpactOnsetImpulseAndSilenceWhenNothingTouches) {
  World w(bare_world());
  const ObjectSpec bucket = find_object(load_shipped_object_set("ch5"), "metal_trash_can").spec;
  const BlockSpec block = find_block(load_shipped_blocks(), "small_block");
  const int obj = w.load_object(bucket, Placement{0.55, -0.1, 0});
  w.step_for(0.5);
  w.drain_contact_events();
  // Nothing but the resting can touches anything: no event carries more than its weight's impulse.
  w.step_for(0.1);
  for (const ContactEvent& e : w.drain_contact_events()) {
    EXPECT_EQ(e.body_a, -1);
    EXPECT_EQ(e.body_b, obj);
    EXPECT_LT(e.normal_impulse, bucket.mass * 9.81 * 0.001 * 1.5);
  }
  // Drop the block 0.3 m above the can's bottom: it hits at v = sqrt(2 g h).
  Placement p{0.55, -0.1, 0.0};
  p.lift = bucket.base + 0.30;
  const int blk = w.load_block(block, p);
  double first_time = -1, first_impulse = 0, drop_start = w.time();
  int before_impact = 0;
  for (int k = 0; k < 600; ++k) {
    w.step();
    for (const ContactEvent& e : w.drain_contact_events()) {
      if (e.body_a != obj && e.body_b != obj) continue;
      if (e.body_a != blk && e.body_b != blk) continue;
      if (first_time < 0) {
        first_time = e.time_s;
        first_impulse = e.normal_impulse;
        EXPECT_GE(e.time_s, w.time() - 2 * w.config().dt);
        EXPECT_LE(e.time_s, w.time());
        EXPECT_EQ(e.material_b.f0_hz, w.materials().get("plastic").sound.f0_hz);  // block is body_b
        EXPECT_EQ(e.material_a.damping, w.materials().get("metal").sound.damping);
      }
    }
    if (first_time < 0) ++before_impact;
  }
  ASSERT_GT(first_time, 0);
  const double fall = 0.30 - 0.02;  // block centre to its resting height
  EXPECT_NEAR(first_time - drop_start, std::sqrt(2 * fall / 9.81), 0.01);
  // Normal impulse of the first contact step: between m v (no bounce) and m v (1 + e).
  const double mv = block.mass * std::sqrt(2 * 9.81 * fall);
  EXPECT_GT(first_impulse, 0.3 * mv);
  const double e = std::min(w.materials().get("metal").restitution, w.materials().get("plastic").restitution);
  EXPECT_LT(first_impulse, (1 + e) * mv * 1.05);
  // Once it has stopped bouncing, ground truth sees the contact and the block inside.
  w.step_for(1.0);
  EXPECT_TRUE(w.block_inside(obj, blk));
  bool touching = false;
  for (const auto& c : w.ground_truth().contacts) touching |= (c.body_a == obj && c.body_b == blk);
  EXPECT_TRUE(touching);
}

TEST(GraspAssist, EngagesOnlyWhenEnabledAndIsLogged) {
  WorldConfig c;
  c.grasp_assist = true;
  World w(c);
  Experimenter e(w, ExperimenterConfig{.object_mark = {0.60, 0.20, 0}, .block_mark = {0.45, -0.30, 0}, .randomise = false});
  const TrialSetup s = e.reset(find_object(load_shipped_object_set("ch5"), "red_bucket").spec,
                               find_block(load_shipped_blocks(), "small_block"), 4);
  EXPECT_TRUE(s.grasp_assist_enabled);
  Arm& arm = w.robot().arm(0);
  auto go = [&](double z, double seconds) {
    Eigen::Isometry3d t(Eigen::Translation3d(0.45, -0.30, z));
    t.linear() = Arm::palm_down(0.0);
    arm.move_grasp_to(t);
    w.step_for(seconds);
  };
  go(0.25, 2.5);
  go(0.085, 1.5);
  EXPECT_FALSE(e.grasp_assist_engaged_this_trial());
  arm.hand().close();
  w.step_for(1.0);
  EXPECT_TRUE(e.grasp_assist_engaged_this_trial());
  EXPECT_TRUE(w.ground_truth().grasp_assist_engaged);
  go(0.30, 2.0);
  EXPECT_GT(w.pose(e.block_id()).translation().z(), 0.18);
  arm.hand().open();
  w.step_for(1.0);
  EXPECT_FALSE(w.ground_truth().grasp_assist_engaged);
  EXPECT_LT(w.pose(e.block_id()).translation().z(), 0.05);  // released, it fell
  e.reset(find_object(load_shipped_object_set("ch5"), "red_bucket").spec, find_block(load_shipped_blocks(), "small_block"), 5);
  EXPECT_FALSE(e.grasp_assist_engaged_this_trial());  // the flag is per trial
}

}  // namespace
}  // namespace grounded::sim
