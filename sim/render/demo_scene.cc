#include "sim/render/demo_scene.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace grounded::sim {
namespace {

Primitive box(const Eigen::Vector3d& centre, const Eigen::Vector3d& half, const Eigen::Vector3f& rgb, int body,
              const Eigen::Matrix3d& rot = Eigen::Matrix3d::Identity()) {
  Primitive p;
  p.shape = Primitive::Shape::Box;
  p.half_extents = half;
  p.world_from_local.linear() = rot;
  p.world_from_local.translation() = centre;
  p.rgb = rgb;
  p.body_id = body;
  return p;
}

// A capsule (or cylinder) from a to b.
Primitive segment(Primitive::Shape shape, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                  const Eigen::Vector3f& rgb, int body) {
  Primitive p;
  p.shape = shape;
  p.radius = radius;
  p.length = (b - a).norm();
  p.world_from_local.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), b - a).toRotationMatrix();
  p.world_from_local.translation() = 0.5 * (a + b);
  p.rgb = rgb;
  p.body_id = body;
  return p;
}

void add_arm(SceneView& s, double side, int body) {
  const Eigen::Vector3f link(0.85f, 0.85f, 0.82f), joint(0.2f, 0.2f, 0.22f);
  // A WAM-like chain reaching down towards the table, elbow out.
  const Eigen::Vector3d pts[] = {{0.0, side * 0.22, 1.20}, {0.05, side * 0.30, 1.15}, {0.15, side * 0.38, 1.05},
                                 {0.30, side * 0.40, 1.00}, {0.45, side * 0.34, 0.98}, {0.55, side * 0.26, 0.96},
                                 {0.62, side * 0.20, 0.93}, {0.66, side * 0.16, 0.90}};
  for (int i = 0; i + 1 < 8; ++i) {
    s.primitives.push_back(segment(Primitive::Shape::Capsule, pts[i], pts[i + 1], i < 4 ? 0.055 : 0.04, link, body));
    s.primitives.push_back(segment(Primitive::Shape::Cylinder, pts[i] - Eigen::Vector3d(0, 0, 0.03),
                                   pts[i] + Eigen::Vector3d(0, 0, 0.03), i < 4 ? 0.065 : 0.05, joint, body));
  }
  // Palm and three two-link fingers.
  const Eigen::Vector3d palm = pts[7] + Eigen::Vector3d(0.03, 0, -0.05);
  s.primitives.push_back(box(palm, {0.045, 0.045, 0.03}, joint, body));
  for (int f = 0; f < 3; ++f) {
    const double a = 2 * std::numbers::pi * f / 3;
    const Eigen::Vector3d base = palm + Eigen::Vector3d(0.03 * std::cos(a), 0.03 * std::sin(a), -0.03);
    const Eigen::Vector3d mid = base + Eigen::Vector3d(0.02 * std::cos(a), 0.02 * std::sin(a), -0.05);
    const Eigen::Vector3d tip = mid + Eigen::Vector3d(-0.005 * std::cos(a), -0.005 * std::sin(a), -0.045);
    s.primitives.push_back(segment(Primitive::Shape::Capsule, base, mid, 0.012, link, body));
    s.primitives.push_back(segment(Primitive::Shape::Capsule, mid, tip, 0.011, link, body));
  }
}

}  // namespace

Eigen::Isometry3d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
  const Eigen::Vector3d forward = target - eye;
  if (!(forward.norm() > 0)) throw std::invalid_argument("look_at: eye and target coincide");
  const Eigen::Vector3d z = forward.normalized();
  const Eigen::Vector3d x_raw = z.cross(up);
  if (!(x_raw.norm() > 1e-9)) throw std::invalid_argument("look_at: view direction is parallel to up");
  const Eigen::Vector3d x = x_raw.normalized();  // image right
  const Eigen::Vector3d y = z.cross(x);           // image down
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = x;
  t.linear().col(1) = y;
  t.linear().col(2) = z;
  t.translation() = eye;
  return t;
}

void add_round_shell(SceneView& s, const Eigen::Vector3d& base, double r0, double r1, double height, double wall,
                     int segments, const Eigen::Vector3f& rgb, int body, bool upside_down) {
  if (segments < 3) throw std::invalid_argument("add_round_shell: segments must be >= 3");
  const double flip = upside_down ? -1 : 1;
  // Bottom disc (the top when flipped).
  Primitive bottom;
  bottom.shape = Primitive::Shape::Cylinder;
  bottom.radius = r0;
  bottom.length = wall;
  bottom.world_from_local.translation() =
      base + Eigen::Vector3d(0, 0, upside_down ? height - 0.5 * wall : 0.5 * wall);
  bottom.rgb = rgb;
  bottom.body_id = body;
  s.primitives.push_back(bottom);
  // Wall boxes, tilted outwards by the taper; wide enough to close the gaps between them.
  const double tilt = std::atan2(r1 - r0, height);
  const double slant = std::hypot(r1 - r0, height);
  const double r_mid = 0.5 * (r0 + r1);
  const double half_width = (std::max(r0, r1) + 0.5 * wall) * std::tan(std::numbers::pi / segments);
  for (int k = 0; k < segments; ++k) {
    const double a = 2 * std::numbers::pi * k / segments;
    const Eigen::Matrix3d rot = (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(flip * tilt, Eigen::Vector3d::UnitY()))
                                    .toRotationMatrix();
    const Eigen::Vector3d centre = base + Eigen::Vector3d(r_mid * std::cos(a), r_mid * std::sin(a), 0.5 * height);
    s.primitives.push_back(box(centre, {0.5 * wall, half_width, 0.5 * slant}, rgb, body, rot));
  }
}

SceneView demo_tabletop_scene(const DemoSceneOptions& o) {
  SceneView s;
  s.lights.push_back({Eigen::Vector3d(0.3, -0.2, -1.0), 0.6f});
  s.lights.push_back({Eigen::Vector3d(-0.5, 0.6, -0.4), 0.25f});
  s.ambient = 0.3f;
  s.background_rgb = {0.78f, 0.78f, 0.80f};
  // Table: top 1.2 x 0.9 x 0.04 m at z = 0.75, four legs.
  const Eigen::Vector3f wood(0.50f, 0.33f, 0.18f);
  s.primitives.push_back(box({0.9, 0, 0.73}, {0.6, 0.45, 0.02}, wood, kDemoTable));
  for (int i = 0; i < 4; ++i) {
    const double x = 0.9 + ((i & 1) ? 0.55 : -0.55), y = (i & 2) ? 0.4 : -0.4;
    s.primitives.push_back(box({x, y, 0.355}, {0.025, 0.025, 0.355}, wood, kDemoTable));
  }
  // Containers: a red bucket (upright), a green tapered basket (upright), a blue bowl (flipped).
  add_round_shell(s, {0.75, -0.05, 0.75}, 0.11, 0.14, 0.22, 0.008, o.wall_segments, {0.75f, 0.08f, 0.06f},
                  kDemoBucket);
  add_round_shell(s, {0.95, 0.28, 0.75}, 0.09, 0.12, 0.12, 0.012, o.wall_segments, {0.25f, 0.55f, 0.15f},
                  kDemoBasket);
  add_round_shell(s, {1.05, -0.28, 0.75}, 0.13, 0.07, 0.09, 0.006, o.wall_segments, {0.15f, 0.25f, 0.70f}, kDemoBowl,
                  /*upside_down=*/true);
  // A yellow block beside the bucket and an orange ball.
  s.primitives.push_back(box({0.62, 0.16, 0.775}, {0.025, 0.025, 0.025}, {0.9f, 0.8f, 0.1f}, kDemoBlock,
                             Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix()));
  Primitive ball;
  ball.shape = Primitive::Shape::Sphere;
  ball.radius = 0.033;
  ball.world_from_local.translation() = Eigen::Vector3d(1.15, 0.05, 0.783);
  ball.rgb = {0.95f, 0.45f, 0.05f};
  ball.body_id = kDemoBall;
  s.primitives.push_back(ball);
  if (o.robot) {
    const Eigen::Vector3f grey(0.35f, 0.35f, 0.38f);
    s.primitives.push_back(box({-0.05, 0, 1.1}, {0.1, 0.18, 0.2}, grey, kDemoRobot));
    add_arm(s, 1, kDemoRobot + 1);
    add_arm(s, -1, kDemoRobot + 2);
  }
  return s;
}

Eigen::Isometry3d demo_head_camera_pose() { return look_at({0.05, 0, 1.55}, {0.85, 0, 0.75}); }

}  // namespace grounded::sim
