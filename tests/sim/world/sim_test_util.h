// Helpers shared by the physics tests: scripted (kinematic) motion of a body along a path.
#pragma once

#include <Eigen/Geometry>
#include <functional>

#include "sim/world/world.h"

namespace grounded::sim::testing {

// Drives body `id` (made kinematic) along world_from_frame = path(t) for t in [0, duration],
// stepping the world; velocities are recomputed each step from the pose error, so it never drifts.
inline void drive_kinematic(World& world, int id, const std::function<Eigen::Isometry3d(double)>& path,
                            double duration) {
  world.set_kinematic(id, true);
  const double dt = world.config().dt;
  const int steps = static_cast<int>(duration / dt + 0.5);
  for (int k = 0; k < steps; ++k) {
    const Eigen::Isometry3d now = world.pose(id), next = path((k + 1) * dt);
    const Eigen::Vector3d v = (next.translation() - now.translation()) / dt;
    const Eigen::AngleAxisd d(next.rotation() * now.rotation().transpose());
    world.set_velocity(id, v, d.axis() * d.angle() / dt);
    world.step();
  }
  world.set_velocity(id, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
}

inline Eigen::Isometry3d translated(const Eigen::Isometry3d& p, const Eigen::Vector3d& d) {
  Eigen::Isometry3d out = p;
  out.translation() += d;
  return out;
}

}  // namespace grounded::sim::testing
