// A self-contained table-top scene for the sensor tests, the benchmark and the PNG tool: a
// table, a round bucket and a tapered basket built as hollow shells of wall boxes, a flipped
// bowl, a block, a ball and a two-armed robot of capsules and boxes. The scenes of the real
// experiments come from sim/world; this one only has to look like them and be of their size.
//
// World frame: z up, x forward from the robot, y to its left, metres; table top at z = 0.75.
#pragma once

#include <Eigen/Geometry>

#include "sim/render/scene.h"

namespace grounded::sim {

struct DemoSceneOptions {
  int wall_segments = 48;  // wall boxes per container shell (48: about 200 primitives in all)
  bool robot = true;       // add the two arms, torso and head
};

// Body ids in the demo scene (ground truth for tests).
enum DemoBody : int { kDemoTable = 0, kDemoBucket = 1, kDemoBasket = 2, kDemoBowl = 3, kDemoBlock = 4, kDemoBall = 5,
                      kDemoRobot = 10 };

SceneView demo_tabletop_scene(const DemoSceneOptions& options = {});

// The head camera's pose looking at the table (OpenCV camera frame: x right, y down, z forward).
Eigen::Isometry3d demo_head_camera_pose();

// A camera pose at `eye` looking at `target`, with image "up" as close to `up` as possible.
// Throws std::invalid_argument when eye == target or the view direction is parallel to `up`.
Eigen::Isometry3d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                          const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

// Appends the wall boxes and bottom of an open round shell (a bucket: bottom_radius <
// top_radius tapers outwards), standing on z = base_z, axis along world z through (x, y).
void add_round_shell(SceneView& scene, const Eigen::Vector3d& base_centre, double bottom_radius, double top_radius,
                     double height, double wall, int segments, const Eigen::Vector3f& rgb, int body_id,
                     bool upside_down = false);

}  // namespace grounded::sim
