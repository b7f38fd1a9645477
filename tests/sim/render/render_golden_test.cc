// The renderer's exact output, pinned: every speed-up of sim/render must leave these bytes alone
// (issue 5, "make the simulation fast enough, honestly"). The hashes were recorded from the
// rasteriser of commit 169a281 (scalar span loops, full-size depth then subsampled) on Debian 12,
// g++ 12, x86-64; a change that moves pixels on purpose must say so in its commit and re-record
// them (the failure message prints the new value). Each case covers one path: ZCam one-pass
// (stride 2) and two-pass (other sizes), colour cameras, body ids, linear colour, the finest level
// of detail, near-plane clipping and image widths that are not a multiple of the SIMD width.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>

#include "sim/render/cameras.h"
#include "sim/render/demo_scene.h"
#include "sim/render/rasterizer.h"

namespace grounded::sim {
namespace {

// FNV-1a over the image bytes, rows in order, with type and size mixed in.
std::uint64_t hash_of(const cv::Mat& m, std::uint64_t h = 1469598103934665603ULL) {
  const auto mix = [&h](const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ULL;
  };
  const int header[3] = {m.rows, m.cols, m.type()};
  mix(header, sizeof header);
  for (int r = 0; r < m.rows; ++r) mix(m.ptr(r), m.cols * m.elemSize());
  return h;
}

TEST(RenderGolden, ZCamOnePassWithAndWithoutNoise) {
  const SceneView scene = demo_tabletop_scene();
  for (bool noise : {false, true}) {
    ZCamOptions o;
    o.add_noise = noise;
    o.seed = 5;
    ZCam cam(o);
    const RgbdFrame f = cam.capture(scene, demo_head_camera_pose(), 3);
    const std::uint64_t h = hash_of(f.depth, hash_of(f.colour));
    EXPECT_EQ(h, noise ? 0x629327d25c63ae01ULL : 0x1def883b8e17df89ULL) << std::hex << "noise " << noise << ": 0x" << h;
  }
}

TEST(RenderGolden, ZCamTwoPassAtAnotherDepthSize) {
  ZCamOptions o;
  o.depth_width = 300, o.depth_height = 200;  // not a divisor of 640x480: a separate depth pass
  o.seed = 11;
  ZCam cam(o);
  const RgbdFrame f = cam.capture(demo_tabletop_scene(), demo_head_camera_pose(), 7);
  const std::uint64_t h = hash_of(f.depth, hash_of(f.colour));
  EXPECT_EQ(h, 0x36401f1c706327c6ULL) << std::hex << "0x" << h;
}

TEST(RenderGolden, HeadColourCameras) {
  const SceneView scene = demo_tabletop_scene();
  ColourCameraOptions o;
  o.seed = 21;
  ColourCamera cam(o);
  const Eigen::Isometry3d left = look_at({-0.06, 0.05, 1.45}, {0.55, -0.1, 0.75});
  const std::uint64_t h = hash_of(cam.capture(scene, left, 2), hash_of(cam.capture(scene, demo_head_camera_pose(), 1)));
  EXPECT_EQ(h, 0xf92389d81764405bULL) << std::hex << "0x" << h;
}

TEST(RenderGolden, AllOutputsLinearFinestDetailOddSize) {
  // A camera low over the table, close to the bucket: the table and walls cross the near plane.
  CameraModel cam;
  cam.width = 333, cam.height = 251, cam.fx = 300, cam.fy = 310, cam.cx = 160.25, cam.cy = 130.5;
  cam.world_from_camera = look_at({0.25, -0.02, 0.80}, {0.6, 0.1, 0.74});
  RenderOptions ro;
  ro.body_ids = true;
  ro.srgb = false;
  ro.lod_pixels_per_segment = 0;
  ro.light_scale = 1.1f;
  ro.ambient_scale = 0.9f;
  Rasterizer r;
  const RenderedImages img = r.render(demo_tabletop_scene(), cam, ro);
  // The view is not trivial: the table (clipped at the near plane) and the bucket are both in it.
  EXPECT_GT(cv::countNonZero(img.body_id == kDemoTable), 1000);
  EXPECT_GT(cv::countNonZero(img.body_id == kDemoBucket), 1000);
  EXPECT_GT(r.last_stats().triangles_drawn, 500);
  const std::uint64_t h = hash_of(img.body_id, hash_of(img.depth, hash_of(img.colour)));
  EXPECT_EQ(h, 0x7e4d2d73afdf6701ULL) << std::hex << "0x" << h;
}

TEST(RenderGolden, DepthOnlyAndIdsOnlyPasses) {
  CameraModel cam;
  cam.width = 317, cam.height = 239, cam.fx = cam.fy = 262.5, cam.cx = 158.5, cam.cy = 119.5;
  cam.world_from_camera = demo_head_camera_pose();
  Rasterizer r;
  RenderOptions depth_only;
  depth_only.colour = false;
  const std::uint64_t h = hash_of(render_body_ids(r, demo_tabletop_scene(), cam),
                                  hash_of(r.render(demo_tabletop_scene(), cam, depth_only).depth));
  EXPECT_EQ(h, 0xd44c72aef4af62c0ULL) << std::hex << "0x" << h;
}

TEST(RenderGolden, RecycledFrameMemoryLeavesNoTrace) {
  // Frames reuse the memory of released ones (frame_pool.h): every byte must be rewritten.
  ZCamOptions o;
  o.seed = 5;
  ZCam cam(o);
  const SceneView scene = demo_tabletop_scene();
  SceneView other = demo_tabletop_scene({.wall_segments = 12, .robot = false});
  other.background_rgb = {0.1f, 0.9f, 0.2f};
  std::uint64_t first = 0;
  for (int round = 0; round < 3; ++round) {
    const RgbdFrame a = cam.capture(scene, demo_head_camera_pose(), 3);
    const std::uint64_t h = hash_of(a.depth, hash_of(a.colour));
    if (round == 0) first = h;
    EXPECT_EQ(h, first) << "round " << round;
    EXPECT_EQ(h, 0x629327d25c63ae01ULL);  // the ZCamOnePass value
    cam.capture(other, look_at({0.3, 0.4, 1.1}, {0.6, 0, 0.75}), 9);  // released at once: its memory is next
  }
}

TEST(RenderGolden, CamerasSharingOneRasterizerGiveTheirOwnFrames) {
  // The rig's three cameras draw with one Rasterizer: interleaved captures must equal those of
  // cameras with their own.
  const SceneView scene = demo_tabletop_scene();
  const Eigen::Isometry3d left = look_at({-0.06, 0.05, 1.45}, {0.55, -0.1, 0.75});
  ZCamOptions zo;
  zo.seed = 5;
  ColourCameraOptions co;
  co.seed = 21;
  ZCam own_zcam(zo);
  ColourCamera own_head(co);
  auto shared = std::make_shared<Rasterizer>();
  ZCam zcam(zo, shared);
  ColourCamera head(co, shared);
  for (std::uint64_t frame : {3u, 4u}) {
    const cv::Mat h = head.capture(scene, left, frame);
    const RgbdFrame z = zcam.capture(scene, demo_head_camera_pose(), frame);
    EXPECT_EQ(hash_of(h), hash_of(own_head.capture(scene, left, frame))) << frame;
    const RgbdFrame want = own_zcam.capture(scene, demo_head_camera_pose(), frame);
    EXPECT_EQ(hash_of(z.depth, hash_of(z.colour)), hash_of(want.depth, hash_of(want.colour))) << frame;
  }
  const RgbdFrame again = zcam.capture(scene, demo_head_camera_pose(), 3);
  EXPECT_EQ(hash_of(again.depth, hash_of(again.colour)), 0x629327d25c63ae01ULL);  // the ZCamOnePass value
}

}  // namespace
}  // namespace grounded::sim
