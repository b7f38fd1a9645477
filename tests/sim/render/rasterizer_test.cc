// The software rasteriser against hand-computed projections (pinhole camera at the origin,
// looking along +z, so a camera-frame point (x, y, z) lands at (fx x / z + cx, fy y / z + cy)).
#include "sim/render/rasterizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "sim/render/demo_scene.h"

namespace grounded::sim {
namespace {

Primitive make_box(const Eigen::Vector3d& centre, const Eigen::Vector3d& half, int id,
                   const Eigen::Vector3f& rgb = {0.5f, 0.5f, 0.5f}) {
  Primitive p;
  p.half_extents = half;
  p.world_from_local.translation() = centre;
  p.body_id = id;
  p.rgb = rgb;
  return p;
}

RenderOptions all_outputs() {
  RenderOptions o;
  o.body_ids = true;
  return o;
}

cv::Rect mask_box(const cv::Mat& ids, int id) { return cv::boundingRect(ids == id); }

TEST(Rasterizer, BoxLandsAtProjectedPixelsWithExactDepth) {
  SceneView scene;
  scene.primitives.push_back(make_box({0.1, -0.05, 2.0}, {0.1, 0.1, 0.1}, 7));
  CameraModel cam;  // 640x480, fx = fy = 525, cx = 319.5, cy = 239.5, at the origin
  Rasterizer r;
  const RenderedImages img = r.render(scene, cam, all_outputs());
  // Front face z = 1.9, x in [0, 0.2], y in [-0.15, 0.05]; the camera sees neither side nor top.
  // u from 319.5 to 319.5 + 525 * 0.2 / 1.9 = 374.76 -> columns 320..374;
  // v from 239.5 - 525 * 0.15 / 1.9 = 198.05 to 239.5 + 525 * 0.05 / 1.9 = 253.32 -> rows 199..253.
  const cv::Rect box = mask_box(img.body_id, 7);
  EXPECT_EQ(box.x, 320);
  EXPECT_EQ(box.x + box.width - 1, 374);
  EXPECT_EQ(box.y, 199);
  EXPECT_EQ(box.y + box.height - 1, 253);
  EXPECT_EQ(cv::countNonZero(img.body_id == 7), box.area());  // a full rectangle, no holes
  for (int row = box.y; row < box.y + box.height; ++row)
    for (int col = box.x; col < box.x + box.width; ++col) ASSERT_NEAR(img.depth.at<float>(row, col), 1.9f, 2e-6f);
  EXPECT_EQ(img.depth.at<float>(100, 100), 0.f);  // background: missing
  EXPECT_EQ(img.body_id.at<int>(100, 100), -1);
}

TEST(Rasterizer, PlaneDepthFollowsTheRayThroughEachPixel) {
  // A floor 0.5 m below the camera (y is down) reaching from behind the camera to 4 m: the
  // rasteriser must clip it at the near plane. Along pixel row v the floor is at z = 0.5 fy / (v - cy).
  SceneView scene;
  scene.primitives.push_back(make_box({0, 0.55, 1.5}, {3, 0.05, 2.5}, 1));
  CameraModel cam;
  Rasterizer r;
  const RenderedImages img = r.render(scene, cam, all_outputs());
  for (int v : {310, 340, 380, 479}) {
    const double z = 0.5 * cam.fy / (v - cam.cy);
    for (int u : {0, 200, 639}) EXPECT_NEAR(img.depth.at<float>(v, u), z, 1e-5 * z) << "row " << v << " col " << u;
  }
  // Rows above the floor's far edge (z = 4 -> v = 239.5 + 525 * 0.5 / 4 = 305.1) see nothing.
  EXPECT_EQ(img.body_id.at<int>(306, 320), 1);
  EXPECT_EQ(img.body_id.at<int>(305, 320), -1);
}

TEST(Rasterizer, NearerSurfaceOccludesRegardlessOfOrder) {
  for (bool near_first : {true, false}) {
    SceneView scene;
    const Primitive far_box = make_box({0, 0, 3.0}, {0.5, 0.5, 0.1}, 1);
    const Primitive near_box = make_box({0, 0, 1.5}, {0.05, 0.05, 0.05}, 2);
    scene.primitives = near_first ? std::vector<Primitive>{near_box, far_box} : std::vector<Primitive>{far_box, near_box};
    Rasterizer r;
    const RenderedImages img = r.render(scene, CameraModel{}, all_outputs());
    EXPECT_EQ(img.body_id.at<int>(240, 320), 2);
    EXPECT_NEAR(img.depth.at<float>(240, 320), 1.45f, 1e-5f);
    EXPECT_EQ(img.body_id.at<int>(240, 400), 1);  // beside the near box: the far one
    EXPECT_NEAR(img.depth.at<float>(240, 400), 2.9f, 1e-5f);
  }
}

TEST(Rasterizer, LambertShadingWithAmbient) {
  SceneView scene;
  scene.ambient = 0.3f;
  scene.lights = {{Eigen::Vector3d(0, 0, 1), 0.5f}};  // travels along +z: hits the front face head on
  scene.primitives.push_back(make_box({0, 0, 2}, {0.2, 0.2, 0.2}, 1, {1.0f, 0.5f, 0.25f}));
  RenderOptions o;
  o.srgb = false;  // linear: colour = rgb * (ambient + intensity)
  Rasterizer r;
  const cv::Vec3b c = r.render(scene, CameraModel{}, o).colour.at<cv::Vec3b>(240, 320);
  EXPECT_EQ(c, cv::Vec3b(51, 102, 204));  // BGR of (1, 0.5, 0.25) * 0.8 * 255
  // A light from behind the face contributes nothing: ambient alone.
  scene.lights = {{Eigen::Vector3d(0, 0, -1), 0.5f}};
  const cv::Vec3b a = r.render(scene, CameraModel{}, o).colour.at<cv::Vec3b>(240, 320);
  EXPECT_EQ(a, cv::Vec3b(19, 38, 77));  // (1, 0.5, 0.25) * 0.3 * 255, rounded
  // Background colour where nothing is drawn.
  scene.background_rgb = {0.0f, 1.0f, 0.0f};
  EXPECT_EQ(r.render(scene, CameraModel{}, o).colour.at<cv::Vec3b>(5, 5), cv::Vec3b(0, 255, 0));
}

TEST(Rasterizer, CurvedShapesHaveTheirSilhouetteAreaAndNoHoles) {
  // A cylinder seen along its axis is a disc of radius fx * r / z (minus the polygon's inscribed
  // loss: area factor sin(2 pi / n) n / (2 pi) for n segments); a sphere likewise.
  CameraModel cam;
  for (auto shape : {Primitive::Shape::Cylinder, Primitive::Shape::Sphere, Primitive::Shape::Capsule}) {
    SceneView scene;
    Primitive p;
    p.shape = shape;
    p.radius = 0.2;
    p.length = 0.3;
    p.world_from_local.translation() = Eigen::Vector3d(0, 0, 2.0);
    p.body_id = 3;
    scene.primitives.push_back(p);
    Rasterizer r;
    const cv::Mat ids = r.render(scene, cam, all_outputs()).body_id;
    // Silhouette radius: the near rim of a cylinder (z = 1.85); the tangent cone of a sphere of
    // centre distance d (d = 2, or 1.85 for the capsule's near cap): fx r / sqrt(d^2 - r^2).
    double radius_px = cam.fx * 0.2 / 1.85;
    if (shape == Primitive::Shape::Sphere) radius_px = cam.fx * 0.2 / std::sqrt(4.0 - 0.04);
    if (shape == Primitive::Shape::Capsule) radius_px = cam.fx * 0.2 / std::sqrt(1.85 * 1.85 - 0.04);
    const int n = r.templates().options().segments;
    const double polygon = std::sin(2 * std::numbers::pi / n) * n / (2 * std::numbers::pi);
    const double expected = std::numbers::pi * radius_px * radius_px * polygon;
    EXPECT_NEAR(cv::countNonZero(ids == 3), expected, 0.04 * expected) << static_cast<int>(shape);
    // No holes: every pixel within 95 % of the radius is covered.
    for (int v = 0; v < 480; ++v)
      for (int u = 0; u < 640; ++u)
        if (std::hypot(u - cam.cx, v - cam.cy) < 0.95 * radius_px) {
          ASSERT_EQ(ids.at<int>(v, u), 3) << u << "," << v;
        }
  }
}

TEST(Rasterizer, SharedEdgesAreWatertight) {
  // A grid of 10 x 10 touching boxes, rotated 0.3 rad about the view axis so edges are slanted:
  // their union has no background pixel inside.
  SceneView scene;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      Primitive p = make_box({-0.45 + 0.1 * i, -0.45 + 0.1 * j, 3.0}, {0.05, 0.05, 0.05}, i * 10 + j);
      p.world_from_local.translation() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) * p.world_from_local.translation();
      p.world_from_local.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      scene.primitives.push_back(p);
    }
  Rasterizer r;
  const cv::Mat ids = r.render(scene, CameraModel{}, all_outputs()).body_id;
  // The inner square of the grid (half-size 0.4 m at z = 2.95 -> 71 px, rotated) must be covered.
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u)
      if (std::hypot(u - 319.5, v - 239.5) < 70) {
        ASSERT_GE(ids.at<int>(v, u), 0) << u << "," << v;
      }
}

TEST(Rasterizer, CameraPoseAndLookAt) {
  // A camera 1 m above a block, looking straight down: the block's top face is 0.95 m away and
  // centred in the image.
  SceneView scene;
  scene.primitives.push_back(make_box({0.3, 0.2, 0.025}, {0.025, 0.025, 0.025}, 4));
  CameraModel cam;
  cam.world_from_camera = look_at({0.3, 0.2, 1.0}, {0.3, 0.2, 0.0}, Eigen::Vector3d::UnitX());
  Rasterizer r;
  const RenderedImages img = r.render(scene, cam, all_outputs());
  const cv::Rect box = mask_box(img.body_id, 4);
  EXPECT_NEAR(box.x + 0.5 * (box.width - 1), 319.5, 0.51);
  EXPECT_NEAR(box.y + 0.5 * (box.height - 1), 239.5, 0.51);
  EXPECT_NEAR(box.width, 525 * 0.05 / 0.95, 1.0);
  EXPECT_NEAR(img.depth.at<float>(240, 320), 0.95f, 1e-5f);
  // Image right is world -y when looking down with image-up = +x: a point at larger world y
  // lands at a smaller column.
  scene.primitives[0].world_from_local.translation().y() += 0.1;
  const cv::Rect moved = mask_box(r.render(scene, cam, all_outputs()).body_id, 4);
  EXPECT_LT(moved.x, box.x - 40);
}

TEST(Rasterizer, NearAndFarPlanesClip) {
  SceneView scene;
  scene.primitives.push_back(make_box({0, 0, 6.0}, {1, 1, 0.1}, 1));   // beyond far_m = 5
  scene.primitives.push_back(make_box({0, 0, 0.05}, {1, 1, 0.01}, 2));  // closer than near_m = 0.1
  Rasterizer r;
  const RenderedImages img = r.render(scene, CameraModel{}, all_outputs());
  EXPECT_EQ(cv::countNonZero(img.body_id != -1), 0);
  EXPECT_EQ(cv::countNonZero(img.depth), 0);
}

TEST(Rasterizer, DemoSceneIsDeterministicAndShowsItsBodies) {
  const SceneView scene = demo_tabletop_scene();
  EXPECT_GE(scene.primitives.size(), 180u);
  CameraModel cam;
  cam.world_from_camera = demo_head_camera_pose();
  Rasterizer a, b;
  const RenderedImages x = a.render(scene, cam, all_outputs());
  const RenderedImages y = b.render(scene, cam, all_outputs());
  a.render(demo_tabletop_scene({.wall_segments = 12}), cam, all_outputs());  // dirty the scratch buffers
  const RenderedImages z = a.render(scene, cam, all_outputs());
  for (const RenderedImages* o : {&y, &z}) {
    EXPECT_EQ(cv::norm(x.colour, o->colour, cv::NORM_INF), 0);
    EXPECT_EQ(cv::norm(x.depth, o->depth, cv::NORM_INF), 0);
    EXPECT_EQ(cv::norm(x.body_id, o->body_id, cv::NORM_INF), 0);
  }
  for (int body : {kDemoTable, kDemoBucket, kDemoBasket, kDemoBowl, kDemoBlock, kDemoBall})
    EXPECT_GT(cv::countNonZero(x.body_id == body), 100) << "body " << body;
}

TEST(Rasterizer, RejectsBadInputNamingTheField) {
  SceneView scene;
  scene.primitives.push_back(make_box({0, 0, 2}, {0.1, 0.1, 0.1}, 1));
  Primitive s;
  s.shape = Primitive::Shape::Sphere;
  s.radius = std::nan("");
  scene.primitives.push_back(s);
  Rasterizer r;
  try {
    r.render(scene, CameraModel{});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("scene.primitives[1].radius"), std::string::npos) << e.what();
  }
  scene.primitives.pop_back();
  scene.primitives[0].half_extents.y() = -1;
  EXPECT_THROW(r.render(scene, CameraModel{}), std::invalid_argument);
  scene.primitives[0].half_extents.y() = 0.1;
  CameraModel cam;
  cam.far_m = 0.05;
  EXPECT_THROW(r.render(scene, cam), std::invalid_argument);
  scene.lights = {{Eigen::Vector3d::Zero(), 1.f}};
  EXPECT_THROW(r.render(scene, CameraModel{}), std::invalid_argument);
}

}  // namespace
}  // namespace grounded::sim
