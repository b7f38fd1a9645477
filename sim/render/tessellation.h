// Triangle meshes of the scene primitives, in the primitive's local frame.
//
// Boxes are exact (8 vertices, 12 triangles). Cylinders, spheres and capsules are "lathe" surfaces:
// rings of `segments` vertices around local z, closed by a pole vertex or a flat cap; their
// triangles are inscribed in the true surface (vertices lie on it). Every mesh is closed and
// convex, and every triangle is wound counter-clockwise seen from outside, i.e. its normal
// (v1 - v0) x (v2 - v0) points outwards; the rasteriser relies on that for back-face culling.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "sim/render/scene.h"

namespace grounded::sim {

struct TessellationOptions {
  int segments = 24;      // vertices per ring around the axis of cylinders, spheres and capsules (>= 3)
  int sphere_rings = 12;  // latitude bands of a sphere, pole to pole (>= 2; capsules use an even count)
};

struct LocalMesh {
  std::vector<Eigen::Vector3f> vertices;       // local frame, metres
  std::vector<std::array<int, 3>> triangles;   // indices into vertices, outward winding
};

// Unit templates for one set of options, built once and reused for every primitive of every frame.
// A template vertex is (rho cos t, rho sin t, z) plus a "side" in {-1, 0, +1}; a primitive's
// vertex is radius * (template xyz) + side * length / 2 along z (boxes: half_extents * xyz).
class ShapeTemplates {
 public:
  explicit ShapeTemplates(const TessellationOptions& options = {});

  // Fills `out` with the mesh of `primitive` in its local frame (out is cleared first).
  void tessellate(const Primitive& primitive, LocalMesh& out) const;

  // The allocation-free form the rasteriser uses: writes the local vertices into `vertices`
  // (cleared first) and returns the shape's triangles (owned by this object).
  const std::vector<std::array<int, 3>>& vertices(const Primitive& primitive,
                                                  std::vector<Eigen::Vector3f>& vertices) const;

  // Number of triangles `tessellate` produces for a shape (for budgeting and tests).
  int triangle_count(Primitive::Shape shape) const;

  const TessellationOptions& options() const { return options_; }

 private:
  struct Template {
    std::vector<Eigen::Vector3f> unit;  // xyz of the unit shape
    std::vector<float> side;            // -1, 0, +1: which half a vertex belongs to (axis shift)
    std::vector<std::array<int, 3>> triangles;
  };
  TessellationOptions options_;
  Template box_, cylinder_, sphere_, capsule_;
};

}  // namespace grounded::sim
