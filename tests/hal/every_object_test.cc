// Issue 6, "each behaviour runs on every shipped object": the object behaviours of chapters 5 and
// 6 (grasp, move right, shake, flip, drop) on every object of every shipped set, upright and
// flipped, one trial each with the protocols' grasp assist, judged from the world's ground truth
// (here in the test only). The behaviours get only what the session gives them: the object's
// mark, its height and hal::grasp_width (the experimenter's measures).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "hal/behaviours/object_behaviours.h"
#include "hal/session/protocol.h"
#include "hal/sim/sim_robot.h"
#include "sim/world/experimenter.h"

namespace grounded::hal {
namespace {

SimRobotConfig physics_only() {
  SimRobotConfig c;
  c.rig.zcam = false;
  c.rig.head_cameras = false;
  c.rig.microphone = false;
  return c;
}

struct Outcome {
  bool grasped = false;
  double lifted_z = 0, after_move_dy = 0, after_shake_z = 0, turned_deg = 0, held_z = 0, dropped_z = 0;
  bool released = false;
};

Outcome run_object_behaviours(const sim::ObjectSpec& spec, std::uint64_t seed) {
  sim::WorldConfig wc;
  wc.seed = seed;
  wc.grasp_assist = true;  // as graphs/protocols/ch5.yaml and ch6.yaml
  sim::World world(wc);
  sim::Experimenter experimenter(world);
  experimenter.reset(spec, sim::find_block(sim::load_shipped_blocks(), "small_block"), seed);
  SimRobot robot(world, physics_only());
  const auto object = [&] { return world.pose(experimenter.object_id()); };
  Outcome o;
  o.grasped = grasp_object(robot, {0.55, -0.10}, grasp_width(spec), spec.height).grasped;
  o.lifted_z = object().translation().z();
  const double y0 = object().translation().y();
  move_right(robot);
  o.after_move_dy = object().translation().y() - y0;
  shake(robot);
  o.after_shake_z = object().translation().z();
  const Eigen::Vector3d axis_before = object().linear().col(2);
  flip(robot);
  o.turned_deg = std::acos(std::clamp(axis_before.dot(object().linear().col(2)), -1.0, 1.0)) * 180 / M_PI;
  o.held_z = object().translation().z();
  drop_object(robot);
  o.released = !robot.hand().grasp_succeeded();
  o.dropped_z = object().translation().z();
  return o;
}

class EveryShippedObject : public testing::TestWithParam<std::string> {};

TEST_P(EveryShippedObject, IsGraspedHeldThroughMoveAndShakeTurnedByFlipAndDropped) {
  int count = 0;
  for (const sim::LabelledObject& lo : sim::load_shipped_object_set(GetParam())) {
    const sim::ObjectSpec& spec = lo.spec;
    SCOPED_TRACE(spec.name);
    const Outcome o = run_object_behaviours(spec, 7);
    EXPECT_TRUE(o.grasped) << spec.name << ": grasp reported failed";
    EXPECT_GT(o.lifted_z, 0.10) << spec.name << " was not lifted";
    EXPECT_NEAR(o.after_move_dy, -0.20, 0.03) << spec.name << " did not move 20 cm right with the hand";
    EXPECT_GT(o.after_shake_z, 0.10) << spec.name << " fell during the shake";
    EXPECT_GT(o.turned_deg, 45.0) << spec.name << " was not turned over by the flip";
    EXPECT_TRUE(o.released) << spec.name << ": the hand still reports a grasp after drop_object";
    EXPECT_LT(o.dropped_z, o.held_z - 0.05) << spec.name << " was not let go";
    ++count;
  }
  EXPECT_GT(count, 0);
}

INSTANTIATE_TEST_SUITE_P(Sets, EveryShippedObject, testing::Values("ch4", "ch4_novel", "ch5", "ch5_novel", "ch6"),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace grounded::hal
