// What the renderer needs to know of the world at one instant (issue 5, "Sensors").
//
// Shared interface between the physics world (sim/world, which fills these structs from ODE
// bodies every frame) and the sensors (sim/render). Plain data only: no ODE, no engine.
// Units: metres, radians; colours are linear RGB in 0..1.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace grounded::sim {

// One rigid visual primitive. Box is centred on its local origin; cylinder and capsule are
// centred on the local origin with their axis along local z (the ODE convention).
struct Primitive {
  enum class Shape { Box, Cylinder, Sphere, Capsule };  // cylinder/capsule axis = local z
  Shape shape = Shape::Box;
  Eigen::Vector3d half_extents{0, 0, 0};  // Box only (metres)
  double radius = 0, length = 0;  // Cylinder/Capsule: radius and full length of the axis part; Sphere: radius
  Eigen::Isometry3d world_from_local = Eigen::Isometry3d::Identity();
  Eigen::Vector3f rgb{0.5f, 0.5f, 0.5f};  // linear colour 0..1
  int body_id = -1;                       // which body it belongs to (ground-truth masks)
};

// Directional light: direction_world is the direction the light travels (towards the scene),
// so a light from above is (0, 0, -1). Need not be normalised (the renderer normalises it).
struct Light {
  Eigen::Vector3d direction_world{0, 0, -1};
  float intensity = 0.8f;
};

struct SceneView {
  std::vector<Primitive> primitives;  // everything visible: table, robot links, objects, blocks
  std::vector<Light> lights;
  float ambient = 0.3f;
  Eigen::Vector3f background_rgb{0.8f, 0.8f, 0.8f};
};

struct CameraModel {  // pinhole; camera frame: x right, y down, z forward (OpenCV convention)
  int width = 640, height = 480;
  double fx = 525, fy = 525, cx = 319.5, cy = 239.5;
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
  double near_m = 0.1, far_m = 5.0;
};

}  // namespace grounded::sim
