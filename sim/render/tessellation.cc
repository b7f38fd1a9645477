#include "sim/render/tessellation.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace grounded::sim {
namespace {

// One ring of a lathe surface: radius factor rho at height z (unit sphere coordinates), shifted
// by side * length / 2. rho == 0 marks a pole (a single vertex).
struct Ring {
  float rho, z, side;
};

// Evaluates a template vertex for representative dimensions (radius 1, length 1), used only
// to orient triangles outwards.
Eigen::Vector3f representative(const Eigen::Vector3f& unit, float side) {
  return unit + Eigen::Vector3f(0, 0, 0.5f * side);
}

void orient_outwards(std::vector<std::array<int, 3>>& triangles, const std::vector<Eigen::Vector3f>& unit,
                     const std::vector<float>& side) {
  // Every template is convex and centred on the origin, so a triangle faces outwards exactly
  // when its normal points away from the origin.
  for (auto& t : triangles) {
    const Eigen::Vector3f a = representative(unit[t[0]], side[t[0]]);
    const Eigen::Vector3f b = representative(unit[t[1]], side[t[1]]);
    const Eigen::Vector3f c = representative(unit[t[2]], side[t[2]]);
    if ((b - a).cross(c - a).dot(a + b + c) < 0) std::swap(t[1], t[2]);
  }
}

template <typename T>
T lathe(const std::vector<Ring>& rings, int segments) {
  T out;
  std::vector<int> first;  // index of each ring's first vertex
  for (const Ring& ring : rings) {
    first.push_back(static_cast<int>(out.unit.size()));
    const int n = ring.rho == 0 ? 1 : segments;
    for (int k = 0; k < n; ++k) {
      const double t = 2.0 * std::numbers::pi * k / segments;
      out.unit.emplace_back(static_cast<float>(ring.rho * std::cos(t)), static_cast<float>(ring.rho * std::sin(t)),
                            ring.z);
      out.side.push_back(ring.side);
    }
  }
  for (std::size_t r = 0; r + 1 < rings.size(); ++r) {
    const bool pole_a = rings[r].rho == 0, pole_b = rings[r + 1].rho == 0;
    for (int k = 0; k < segments; ++k) {
      const int k1 = (k + 1) % segments;
      const int a0 = first[r] + (pole_a ? 0 : k), a1 = first[r] + (pole_a ? 0 : k1);
      const int b0 = first[r + 1] + (pole_b ? 0 : k), b1 = first[r + 1] + (pole_b ? 0 : k1);
      if (!pole_a) out.triangles.push_back({a0, a1, b1});
      if (!pole_b) out.triangles.push_back({a0, b1, b0});
    }
  }
  orient_outwards(out.triangles, out.unit, out.side);
  return out;
}

}  // namespace

ShapeTemplates::ShapeTemplates(const TessellationOptions& options) : options_(options) {
  if (options.segments < 3 || options.segments > 1024)
    throw std::invalid_argument("tessellation.segments: must be in 3..1024, got " + std::to_string(options.segments));
  if (options.sphere_rings < 2 || options.sphere_rings > 512)
    throw std::invalid_argument("tessellation.sphere_rings: must be in 2..512, got " +
                                std::to_string(options.sphere_rings));
  // Box: corner i has x = bit 0, y = bit 1, z = bit 2 (set = +1).
  for (int i = 0; i < 8; ++i) {
    box_.unit.emplace_back((i & 1) ? 1.f : -1.f, (i & 2) ? 1.f : -1.f, (i & 4) ? 1.f : -1.f);
    box_.side.push_back(0);
  }
  box_.triangles = {{0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}, {0, 1, 5}, {0, 5, 4},
                    {2, 6, 7}, {2, 7, 3}, {0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}};
  orient_outwards(box_.triangles, box_.unit, box_.side);

  cylinder_ = lathe<Template>({{0, 0, 1}, {1, 0, 1}, {1, 0, -1}, {0, 0, -1}}, options.segments);

  std::vector<Ring> sphere, capsule;
  const int rings = options.sphere_rings;
  const int capsule_rings = rings + (rings % 2);  // even, so that the equator is a ring
  for (int i = 0; i <= rings; ++i) {
    const double phi = std::numbers::pi * i / rings;
    const float rho = (i == 0 || i == rings) ? 0.f : static_cast<float>(std::sin(phi));
    sphere.push_back({rho, static_cast<float>(std::cos(phi)), 0});
  }
  for (int i = 0; i <= capsule_rings; ++i) {
    const double phi = std::numbers::pi * i / capsule_rings;
    const float rho = (i == 0 || i == capsule_rings) ? 0.f : static_cast<float>(std::sin(phi));
    const float z = 2 * i == capsule_rings ? 0.f : static_cast<float>(std::cos(phi));
    if (2 * i == capsule_rings) {  // the equator, once for each hemisphere: the gap is the cylinder part
      capsule.push_back({1, 0, 1});
      capsule.push_back({1, 0, -1});
    } else {
      capsule.push_back({rho, z, 2 * i < capsule_rings ? 1.f : -1.f});
    }
  }
  sphere_ = lathe<Template>(sphere, options.segments);
  capsule_ = lathe<Template>(capsule, options.segments);
}

int ShapeTemplates::triangle_count(Primitive::Shape shape) const {
  switch (shape) {
    case Primitive::Shape::Box: return static_cast<int>(box_.triangles.size());
    case Primitive::Shape::Cylinder: return static_cast<int>(cylinder_.triangles.size());
    case Primitive::Shape::Sphere: return static_cast<int>(sphere_.triangles.size());
    case Primitive::Shape::Capsule: return static_cast<int>(capsule_.triangles.size());
  }
  return 0;
}

void ShapeTemplates::tessellate(const Primitive& p, LocalMesh& out) const {
  out.triangles = vertices(p, out.vertices);
}

const std::vector<std::array<int, 3>>& ShapeTemplates::vertices(const Primitive& p,
                                                                std::vector<Eigen::Vector3f>& out) const {
  out.clear();
  const Template* t = nullptr;
  switch (p.shape) {
    case Primitive::Shape::Box: t = &box_; break;
    case Primitive::Shape::Cylinder: t = &cylinder_; break;
    case Primitive::Shape::Sphere: t = &sphere_; break;
    case Primitive::Shape::Capsule: t = &capsule_; break;
  }
  if (p.shape == Primitive::Shape::Box) {
    const Eigen::Vector3f he = p.half_extents.cast<float>();
    for (const auto& u : t->unit) out.push_back(u.cwiseProduct(he));
  } else {
    const float r = static_cast<float>(p.radius);
    const float half = p.shape == Primitive::Shape::Sphere ? 0.f : static_cast<float>(0.5 * p.length);
    for (std::size_t i = 0; i < t->unit.size(); ++i) {
      // A cylinder's template has z = 0 on every ring: its height comes from the side shift alone.
      out.push_back(r * t->unit[i] + Eigen::Vector3f(0, 0, t->side[i] * half));
    }
  }
  return t->triangles;
}

}  // namespace grounded::sim
