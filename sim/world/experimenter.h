// The experimenter of the thesis's trials (issue 5): before each trial puts the object and the
// block at their marked places on the table, with seeded placement noise, and reports a block that
// left the table. Also draws the trial's domain randomisation (placement, colour and lighting
// jitter for the renderer, friction and mass spread) from the same seed.
//
// Determinism: everything drawn comes from std::mt19937_64 seeded with the trial seed, in a fixed
// order; the world's ODE generator is reseeded with the same seed (World::reset).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "sim/objects/object_spec.h"
#include "sim/render/scene.h"
#include "sim/world/world.h"

namespace grounded::sim {

struct DomainRandomisation {
  double placement_sigma_m = 0.005;  // Gaussian sd of x and y at each mark
  double yaw_sigma_rad = 0.05;       // Gaussian sd of the yaw at each mark
  double colour_jitter = 0.03;       // uniform +- per colour channel, per body
  double light_intensity_jitter = 0.10;  // uniform relative +- per light
  double light_direction_jitter = 0.10;  // uniform +- added to each component of each light's direction
  double ambient_jitter = 0.05;      // uniform +- on the ambient term
  double friction_spread = 0.10;     // uniform relative +- on the object's and the block's mu
  double mass_spread = 0.10;         // uniform relative +- on their masses
};

struct ExperimenterConfig {
  Placement object_mark{0.55, -0.10, 0.0};
  Placement block_mark{0.45, -0.35, 0.0};  // within the right arm's reach, clear of the object
  bool randomise = true;                   // false: exact marks, nominal everything
  DomainRandomisation randomisation{};
};

// What one reset drew (logged with the trial).
struct TrialSetup {
  std::uint64_t seed = 0;
  Placement object, block;
  double object_friction_scale = 1, block_friction_scale = 1;
  double object_mass_scale = 1, block_mass_scale = 1;
  Eigen::Vector3f object_colour_jitter{0, 0, 0}, block_colour_jitter{0, 0, 0};
  std::vector<Light> lights;
  float ambient = 0.3f;
  bool grasp_assist_enabled = false;  // WorldConfig.grasp_assist, logged per trial
};

class Experimenter {
 public:
  explicit Experimenter(World& world, ExperimenterConfig config = {});
  // Starts a trial: removes the previous object and block, resets the robot to its ready pose,
  // reseeds the world and places `object` and `block` at their marks with seeded noise.
  TrialSetup reset(const ObjectSpec& object, const BlockSpec& block, std::uint64_t seed);
  int object_id() const { return object_id_; }
  int block_id() const { return block_id_; }
  // The block fell off the table: below its top surface or outside its extent.
  bool block_off_table() const;
  // Puts the block back at its mark (chapter 4's experimenter did; chapter 5 left it off).
  void replace_block();
  // Whether the grasp assist engaged at any time since the last reset.
  bool grasp_assist_engaged_this_trial() const;
  const TrialSetup& setup() const { return setup_; }

 private:
  World& world_;
  ExperimenterConfig config_;
  TrialSetup setup_;
  BlockSpec block_spec_;
  int object_id_ = -1, block_id_ = -1;
};

}  // namespace grounded::sim
