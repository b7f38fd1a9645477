// One rigid body of the world as the rest of sim/ sees it: its ODE body and geoms, its visual
// primitives and its material. Owned by World; referred to elsewhere by its integer id.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "sim/objects/object_spec.h"
#include "sim/render/scene.h"
#include "sim/sound/contact_event.h"
#include "sim/world/ground_truth.h"
#include "sim/world/materials.h"
#include "sim/world/ode_handles.h"

namespace grounded::sim {

enum class BodyKind { Table, Object, Block, RobotLink };

// How a body's mass is given: either shared among its parts by volume (objects, blocks) or
// explicitly (robot links: libbarrett's mass, centre of mass and principal inertia in the frame).
struct MassModel {
  double mass = 1.0;
  bool explicit_inertia = false;
  Eigen::Vector3d com_in_frame = Eigen::Vector3d::Zero();
  Eigen::Vector3d inertia_diag = Eigen::Vector3d::Constant(1e-3);  // about the COM, frame axes
};

struct SimBody {
  int id = -1;
  std::string name;
  BodyKind kind = BodyKind::Object;
  BodyPtr body;                       // null for static geometry
  std::vector<GeomPtr> geoms;
  std::vector<Primitive> visuals;     // in the body frame (origin at the centre of mass)
  const Material* material = nullptr;
  double size_m = 0.1;                // characteristic size for sound
  Eigen::Isometry3d body_from_frame = Eigen::Isometry3d::Identity();  // caller's frame in the body
  int arm = -1;                       // robot links: which arm (hand parts included)
  bool hand_part = false;
  bool kinematic = false;
  bool is_object = false;             // loaded from an ObjectSpec (kept for block_inside)
  ObjectSpec object;
  // Resting (WorldConfig::rest_objects): steps the body has been still, touching only the table;
  // while asleep, its ODE body is disabled and `resting` holds what it pressed on the table with.
  int still_steps = 0;
  bool asleep = false;
  std::vector<ContactPairState> resting_pairs;
  std::vector<ContactEvent> resting_events;
};

}  // namespace grounded::sim
