#include "sim/render/cameras.h"

#include <stdexcept>
#include <string>

namespace grounded::sim {
namespace {

// Streams of a camera's seed: colour noise and depth noise must not share random numbers.
constexpr std::uint64_t kColourSeedSalt = 0x636f6c6f7572ULL, kDepthSeedSalt = 0x6465707468ULL;

cv::Mat render_colour(Rasterizer& rasterizer, const SceneView& scene, const CameraModel& camera,
                      const ColourNoiseOptions& noise, const ColourNoise& pixel_noise, bool add_noise,
                      std::uint64_t seed, std::uint64_t frame) {
  RenderOptions ro;
  ro.depth = false;
  if (add_noise) {
    const LightingGains g = lighting_jitter(noise, seed, frame);
    ro.light_scale = g.light;
    ro.ambient_scale = g.ambient;
  }
  if (add_noise)
    ro.colour_row_filter = [&](int row, std::uint8_t* bgr) { pixel_noise.apply_row(bgr, 3 * camera.width, frame, row); };
  return rasterizer.render(scene, camera, ro).colour;
}

// The camera's rasteriser: the shared one if given, else its own.
std::shared_ptr<Rasterizer> own_or(std::shared_ptr<Rasterizer> shared, const TessellationOptions& tessellation) {
  return shared ? std::move(shared) : std::make_shared<Rasterizer>(tessellation);
}

}  // namespace

ColourCamera::ColourCamera(const ColourCameraOptions& options, std::shared_ptr<Rasterizer> shared)
    : options_(options),
      rasterizer_(own_or(std::move(shared), options.tessellation)),
      noise_(options.noise, options.seed ^ kColourSeedSalt) {
  validate_camera(options.camera, "colour_camera.camera");
}

cv::Mat ColourCamera::capture(const SceneView& scene, std::uint64_t frame) {
  return capture(scene, options_.camera.world_from_camera, frame);
}

cv::Mat ColourCamera::capture(const SceneView& scene, const Eigen::Isometry3d& pose, std::uint64_t frame) {
  CameraModel cam = options_.camera;
  cam.world_from_camera = pose;
  return render_colour(*rasterizer_, scene, cam, options_.noise, noise_, options_.add_noise,
                       options_.seed ^ kColourSeedSalt, frame);
}

ZCam::ZCam(const ZCamOptions& options, std::shared_ptr<Rasterizer> shared)
    : options_(options),
      rasterizer_(own_or(std::move(shared), options.tessellation)),
      colour_noise_(options.colour_noise, options.seed ^ kColourSeedSalt),
      depth_noise_(options.depth_noise, options.seed ^ kDepthSeedSalt) {
  validate_camera(options.colour, "zcam.colour");
  if (options.depth_width <= 0 || options.depth_width > options.colour.width)
    throw std::invalid_argument("zcam.depth_width: must be in 1..colour.width, got " +
                                std::to_string(options.depth_width));
  if (options.depth_height <= 0 || options.depth_height > options.colour.height)
    throw std::invalid_argument("zcam.depth_height: must be in 1..colour.height, got " +
                                std::to_string(options.depth_height));
}

int ZCam::depth_stride() const {
  const CameraModel& c = options_.colour;
  const int k = c.width / options_.depth_width;
  return k * options_.depth_width == c.width && k * options_.depth_height == c.height ? k : 0;
}

CameraModel ZCam::depth_camera(const Eigen::Isometry3d& pose) const {
  const CameraModel& c = options_.colour;
  CameraModel d = c;
  d.width = options_.depth_width;
  d.height = options_.depth_height;
  d.world_from_camera = pose;
  if (const int k = depth_stride()) {
    // Depth pixel (u, v) is colour pixel (k u, k v): the same ray, sampled from one z-buffer.
    d.fx = c.fx / k;
    d.fy = c.fy / k;
    d.cx = c.cx / k;
    d.cy = c.cy / k;
    return d;
  }
  const double sx = static_cast<double>(options_.depth_width) / c.width;
  const double sy = static_cast<double>(options_.depth_height) / c.height;
  d.fx = c.fx * sx;
  d.fy = c.fy * sy;
  // Pixel centres at integer coordinates: the edge of the image (-0.5) must stay the edge.
  d.cx = (c.cx + 0.5) * sx - 0.5;
  d.cy = (c.cy + 0.5) * sy - 0.5;
  return d;
}

RgbdFrame ZCam::capture(const SceneView& scene, std::uint64_t frame) {
  return capture(scene, options_.colour.world_from_camera, frame);
}

RgbdFrame ZCam::capture(const SceneView& scene, const Eigen::Isometry3d& pose, std::uint64_t frame) {
  RgbdFrame out;
  CameraModel colour_cam = options_.colour;
  colour_cam.world_from_camera = pose;
  RenderOptions ro;
  if (options_.add_noise) {
    const LightingGains g = lighting_jitter(options_.colour_noise, options_.seed ^ kColourSeedSalt, frame);
    ro.light_scale = g.light;
    ro.ambient_scale = g.ambient;
    const int row_bytes = 3 * colour_cam.width;
    ro.colour_row_filter = [this, row_bytes, frame](int row, std::uint8_t* bgr) {
      colour_noise_.apply_row(bgr, row_bytes, frame, row);
    };
  }
  cv::Mat clean;
  if (const int k = depth_stride()) {
    // One pass: the depth image is the colour pass's z-buffer at every k-th pixel.
    ro.depth_stride = k;
    RenderedImages img = rasterizer_->render(scene, colour_cam, ro);
    out.colour = img.colour;
    clean = img.depth;
  } else {
    ro.depth = false;
    out.colour = rasterizer_->render(scene, colour_cam, ro).colour;
    RenderOptions depth_only;
    depth_only.colour = false;
    clean = rasterizer_->render(scene, depth_camera(pose), depth_only).depth;
  }
  // The colour noise was added row by row as the image was written (colour_row_filter).
  if (options_.add_noise) depth_noise_.apply(clean, clean, frame, edges_);  // in place: edges are found first
  out.depth = clean;
  return out;
}

cv::Mat render_body_ids(Rasterizer& rasterizer, const SceneView& scene, const CameraModel& camera) {
  RenderOptions ro;
  ro.colour = false;
  ro.depth = false;
  ro.body_ids = true;
  return rasterizer.render(scene, camera, ro).body_id;
}

}  // namespace grounded::sim
