// What the HAL tests on the simulation share: a robot with its sensors off (physics only) and one
// trial's world, the experimenter having put an object and the small block at their marks.
// Ground truth (the world's poses) is read by the tests only.
#pragma once

#include <memory>
#include <string>

#include "hal/sim/sim_robot.h"
#include "sim/world/experimenter.h"

namespace grounded::hal::testing_sim {

inline SimRobotConfig physics_only() {
  SimRobotConfig c;
  c.rig.zcam = false;
  c.rig.head_cameras = false;
  c.rig.microphone = false;
  return c;
}

struct Trial {
  Trial(const sim::ObjectSpec& object, std::uint64_t seed, bool assist = false)
      : world(config(seed, assist)), experimenter(world), spec(object) {
    experimenter.reset(spec, sim::find_block(sim::load_shipped_blocks(), "small_block"), seed);
    robot = std::make_unique<SimRobot>(world, physics_only());
  }
  Trial(const std::string& object, std::uint64_t seed, bool assist = false, const std::string& set = "ch5")
      : Trial(sim::find_object(sim::load_shipped_object_set(set), object).spec, seed, assist) {}
  static sim::WorldConfig config(std::uint64_t seed, bool assist) {
    sim::WorldConfig c;
    c.seed = seed;
    c.grasp_assist = assist;
    return c;
  }
  // The experimenter's knowledge: where the marks are (not where the noisy reset put things).
  Eigen::Vector2d object_mark() const { return {0.55, -0.10}; }
  Eigen::Vector2d block_mark() const { return {0.45, -0.35}; }
  Eigen::Vector3d block() const { return world.pose(experimenter.block_id()).translation(); }
  Eigen::Vector3d object() const { return world.pose(experimenter.object_id()).translation(); }
  Eigen::Isometry3d object_pose() const { return world.pose(experimenter.object_id()); }
  sim::World world;
  sim::Experimenter experimenter;
  sim::ObjectSpec spec;
  std::unique_ptr<SimRobot> robot;
};

}  // namespace grounded::hal::testing_sim
