// Ground truth of the simulated world (issue 5): a separate output type, for tests and evaluation
// only, never fed to a behaviour or a learner.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace grounded::sim {

struct BodyState {
  int id = -1;
  std::string name;
  int kind = 0;  // BodyKind as int (sim/world/body.h)
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // frame pose (see World::pose)
  Eigen::Vector3d linear_velocity{0, 0, 0}, angular_velocity{0, 0, 0};
};

struct ContactPairState {
  int body_a = -1, body_b = -1;  // body_a < body_b; -1 = table
  int contacts = 0;              // contact points this step
  double normal_impulse = 0;     // N*s this step
  double sliding_speed = 0;      // m/s, largest over the pair's points
};

struct GroundTruth {
  double time_s = 0;
  std::vector<BodyState> bodies;
  std::vector<ContactPairState> contacts;
  bool grasp_assist_engaged = false;
};

}  // namespace grounded::sim
