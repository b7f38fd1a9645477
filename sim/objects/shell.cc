#include "sim/objects/shell.h"

#include <cmath>
#include <numbers>

namespace grounded::sim {
Primitive make_box(const Eigen::Vector3d& half, const Eigen::Isometry3d& pose, const Eigen::Vector3f& rgb) {
  Primitive p;
  p.shape = Primitive::Shape::Box;
  p.half_extents = half;
  p.world_from_local = pose;
  p.rgb = rgb;
  return p;
}

namespace {

// One wall slab whose mid-surface runs from radius r0 at z0 to radius r1 at z1 along direction
// theta (about z); `width` is its extent along the rim.
Primitive wall(double theta, double r0, double r1, double z0, double z1, double t, double width,
               const Eigen::Vector3f& rgb) {
  const double slant = std::hypot(z1 - z0, r1 - r0);
  const double tilt = std::atan2(r1 - r0, z1 - z0);  // > 0 leans outwards (a bucket)
  const double rm = 0.5 * (r0 + r1);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translate(Eigen::Vector3d(rm * std::cos(theta), rm * std::sin(theta), 0.5 * (z0 + z1)));
  pose.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  pose.rotate(Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()));
  return make_box(Eigen::Vector3d(0.5 * t, 0.5 * width, 0.5 * slant), pose, rgb);
}

}  // namespace

std::vector<Primitive> build_shell(const ObjectSpec& s) {
  std::vector<Primitive> parts;
  const double t = s.wall, b = s.base, h = s.height;
  const Eigen::Isometry3d base_pose(Eigen::Translation3d(0, 0, 0.5 * b));
  if (s.profile == Profile::Round) {
    const double rb = 0.5 * s.bottom.x(), rt = 0.5 * s.top.x();
    Primitive disc;
    disc.shape = Primitive::Shape::Cylinder;
    disc.radius = rb;
    disc.length = b;
    disc.world_from_local = base_pose;
    disc.rgb = s.rgb;
    parts.push_back(disc);
    const double side = rb * std::numbers::sqrt2 * 0.98;
    parts.push_back(make_box(Eigen::Vector3d(0.5 * side, 0.5 * side, 0.5 * b), base_pose, s.rgb));
    const int n = s.wall_segments;
    const double r0 = rb - 0.5 * t, r1 = rt - 0.5 * t;
    const double width = 2 * std::max(r0, r1) * std::tan(std::numbers::pi / n) + t;
    for (int i = 0; i < n; ++i)
      parts.push_back(wall(2 * std::numbers::pi * i / n, r0, r1, b, h, t, width, s.rgb));
    if (!s.open_top) {
      Primitive lid = disc;
      lid.radius = rt;
      lid.world_from_local = Eigen::Translation3d(0, 0, h - 0.5 * b) * Eigen::Isometry3d::Identity();
      parts.push_back(lid);
    }
  } else {
    const Eigen::Vector2d hb = 0.5 * s.bottom, ht = 0.5 * s.top;
    parts.push_back(make_box(Eigen::Vector3d(hb.x(), hb.y(), 0.5 * b), base_pose, s.rgb));
    // Walls facing +-x span the full y extent (and +-y walls the full x extent) so corners overlap.
    for (int axis = 0; axis < 2; ++axis) {
      const int other = 1 - axis;
      const double r0 = hb[axis] - 0.5 * t, r1 = ht[axis] - 0.5 * t;
      const double width = 2 * std::max(hb[other], ht[other]);
      for (int sign = 0; sign < 2; ++sign) {
        const double theta = axis * 0.5 * std::numbers::pi + sign * std::numbers::pi;
        parts.push_back(wall(theta, r0, r1, b, h, t, width, s.rgb));
      }
    }
    if (!s.open_top)
      parts.push_back(make_box(Eigen::Vector3d(ht.x(), ht.y(), 0.5 * b),
                          Eigen::Translation3d(0, 0, h - 0.5 * b) * Eigen::Isometry3d::Identity(), s.rgb));
  }
  return parts;
}

Eigen::Isometry3d rest_from_construction(const ObjectSpec& s) {
  if (s.pose == Pose::Upright) return Eigen::Isometry3d::Identity();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(0, 0, s.height));
  t.rotate(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()));
  return t;
}

Primitive build_block(const BlockSpec& s) {
  Primitive p;
  p.rgb = s.rgb;
  if (s.shape == BlockShape::Box) {
    p.shape = Primitive::Shape::Box;
    p.half_extents = 0.5 * s.size;
  } else {
    p.shape = Primitive::Shape::Sphere;
    p.radius = 0.5 * s.size.x();
  }
  return p;
}

double primitive_volume(const Primitive& p) {
  switch (p.shape) {
    case Primitive::Shape::Box: return 8 * p.half_extents.prod();
    case Primitive::Shape::Cylinder: return std::numbers::pi * p.radius * p.radius * p.length;
    case Primitive::Shape::Sphere: return 4.0 / 3.0 * std::numbers::pi * std::pow(p.radius, 3);
    case Primitive::Shape::Capsule:
      return std::numbers::pi * p.radius * p.radius * (p.length + 4.0 / 3.0 * p.radius);
  }
  return 0;
}

}  // namespace grounded::sim
