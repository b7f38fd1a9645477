// Hollow shells from primitives (issue 5; sim-and-wam.md section 1.3): a container is one rigid
// body made of a bottom plate and wall boxes around the rim, never a triangle mesh.
//
// Round: bottom disc (a cylinder plus the square inscribed in it, so that the table sees a box
// with four contacts instead of a cylinder's two) and `wall_segments` wall boxes whose width
// 2 r tan(pi/N) + t makes neighbours overlap; tapered walls are tilted. Rectangular: a bottom box
// and four (tilted) wall boxes whose ends overlap at the corners. Walls sit on the bottom plate,
// so only the bottom touches the table when upright. A closed top adds a lid.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "sim/objects/object_spec.h"
#include "sim/render/scene.h"

namespace grounded::sim {

// The parts in the object's construction frame: origin at the centre of the underside of the
// bottom, z up through the open top. Colours are the spec's; body ids are left at -1.
std::vector<Primitive> build_shell(const ObjectSpec& spec);

// Where the construction frame sits relative to the resting frame (origin on the table under the
// object's centre, z up): identity upright; flipped = turned over about x and lifted by height.
Eigen::Isometry3d rest_from_construction(const ObjectSpec& spec);

// A box primitive (half extents, pose, colour); the building block of shells and robot links.
Primitive make_box(const Eigen::Vector3d& half, const Eigen::Isometry3d& pose, const Eigen::Vector3f& rgb);

// A block's single primitive, centred on its origin.
Primitive build_block(const BlockSpec& spec);

// Volume of a primitive (m^3), used to share a body's mass among its parts.
double primitive_volume(const Primitive& p);

}  // namespace grounded::sim
