// A chapter-5 trial (grasp the block, position above the container, drop the block) run end to
// end through the wam binding: behaviours -> HAL wam -> driver -> CAN frames on the virtual bus ->
// puck emulator -> the ODE world (SimWorldPlant), and compared with the same trial on the sim
// binding. Stated tolerances: the lifted block and the block held over the container within 3 cm
// of the sim binding's, and the drop lands inside the container on both (where inside it lands
// is chaotic: the block bounces off the bottom and the wall).
#include <gtest/gtest.h>

#include <cstdio>

#include "hal/behaviours/block_behaviours.h"
#include "hal/behaviours/drop_points.h"
#include "hal/sim/sim_robot.h"
#include "hal/wam/sim_world_plant.h"
#include "hal/wam/wam_robot.h"
#include "sim/robot/robot.h"
#include "sim/world/experimenter.h"
#include "tests/hal/wam/rig.h"

namespace grounded::hal::wam {
namespace {

constexpr std::uint64_t kSeed = 21;
const Eigen::Vector2d kObjectMark(0.55, -0.10), kBlockMark(0.45, -0.35);  // the experimenter's marks

struct Scene {
  sim::World world{config()};
  sim::Experimenter experimenter{world};
  Scene() {
    const sim::ObjectSpec spec = sim::find_object(sim::load_shipped_object_set("ch5"), "red_bucket").spec;
    experimenter.reset(spec, sim::find_block(sim::load_shipped_blocks(), "small_block"), kSeed);
  }
  static sim::WorldConfig config() {
    sim::WorldConfig c;
    c.seed = kSeed;
    // The block's friction pinch is marginal in the sim (F1 rests on the block's face): the
    // emulated arm's 500 Hz torque control shakes it loose where the sim's servo does not, so
    // both runs hold it with the sim's grasp assist (reported, as every ch5 session does).
    c.grasp_assist = true;
    return c;
  }
  Eigen::Vector3d block() const { return world.pose(experimenter.block_id()).translation(); }
  bool inside() const { return world.block_inside(experimenter.object_id(), experimenter.block_id()); }
};

struct Outcome {
  bool grasped = false, inside = false;
  Eigen::Vector3d lifted, above, landed;  // block positions after grasp, over the object, at the end
};

Outcome trial(Robot& robot, const Scene& scene) {
  Outcome o;
  o.grasped = grasp_block(robot, kBlockMark).grasped;
  o.lifted = scene.block();
  position_above(robot, kObjectMark, DropPointDistribution::ch5(0.24, 0.0));
  o.above = scene.block();
  drop_block(robot);
  o.landed = scene.block();
  o.inside = scene.inside();
  return o;
}

TEST(WamTrial, Chapter5DropThroughTheBusMatchesTheSimBinding) {
  Scene on_sim;
  SimRobotConfig c;
  c.rig.zcam = c.rig.head_cameras = c.rig.microphone = false;
  SimRobot sim_robot(on_sim.world, c);
  const Outcome s = trial(sim_robot, on_sim);

  Scene on_wam;
  VirtualCanBus bus;
  SimWorldPlant plant(on_wam.world);
  PuckEmulator emulator(bus, plant, {}, &plant);
  std::vector<testing::SentFrame> sent;
  bus.set_monitor([&](const CanFrame& f, int sender, std::int64_t t) {
    if (sender == VirtualCanBus::kHostSender) sent.push_back({t, f});
  });
  WamRobot wam(bus);
  emulator.shift_activate();
  ASSERT_TRUE(wam.wait_for_activation(0.1));
  const Outcome w = trial(wam, on_wam);

  std::printf("block over the object: sim (%.3f %.3f %.3f), wam (%.3f %.3f %.3f)\n", s.above.x(), s.above.y(), s.above.z(),
              w.above.x(), w.above.y(), w.above.z());
  std::printf("block landed: sim (%.3f %.3f %.3f) inside %d, wam (%.3f %.3f %.3f) inside %d\n", s.landed.x(), s.landed.y(),
              s.landed.z(), s.inside, w.landed.x(), w.landed.y(), w.landed.z(), w.inside);
  EXPECT_TRUE(s.grasped);
  EXPECT_TRUE(w.grasped);
  EXPECT_GT(w.lifted.z(), 0.18) << "the block was not lifted through the bus";
  EXPECT_LT((w.above - s.above).norm(), 0.03);
  EXPECT_TRUE(s.inside);
  EXPECT_TRUE(w.inside);
  EXPECT_LT((w.lifted - s.lifted).norm(), 0.03);
  EXPECT_FALSE(wam.driver().fault().has_value());
  EXPECT_EQ(emulator.safety_mode(), safety_mode::ACTIVE);
  // Every torque frame of the whole trial within the limits.
  testing::Rig check_only;  // reuse the assertion: hand it this trial's frames
  check_only.host_frames = sent;
  check_only.expect_every_torque_frame_within_limits(wam.driver());
}

TEST(WamTrial, FactoryOverACallersWorldMovesItsArm) {
  Scene scene;
  std::unique_ptr<Robot> robot = make_emulated_wam_robot(scene.world);
  Eigen::VectorXd q = sim::WamModel::ready_pose();
  q[0] += 0.2;
  robot->arm().move_joints(q, 1.0);
  ASSERT_TRUE(robot->wait_until_arrived(2.0));
  robot->wait(0.2);
  // The world's own arm went there too (through the emulator's plant and the sim's servo).
  EXPECT_LT((scene.world.robot().arm(0).joint_positions() - sim::Vector7d(q)).cwiseAbs().maxCoeff(), 0.01);
}

}  // namespace
}  // namespace grounded::hal::wam
