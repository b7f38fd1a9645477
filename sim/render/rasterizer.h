// Headless, deterministic software rasteriser for the simulated cameras (issue 5, "Sensors").
//
// Draws a SceneView through a pinhole CameraModel into OpenCV images, without a GPU:
//   - primitives are tessellated (boxes exactly, curved shapes as fine polygons, tessellation.h);
//   - triangles are clipped against the near plane (and a guard band), back faces culled, and
//     covered pixels found exactly with integer edge functions on a 1/256-pixel grid with a
//     consistent tie rule, so that shared edges have neither gaps nor double coverage;
//   - visibility by a z-buffer of 1/z (exact for perspective), first-drawn wins on ties;
//   - Lambert shading with ambient, one colour per triangle (flat shading):
//       I = ambient + sum_k intensity_k * max(0, -n . direction_k),  colour = rgb * I, clamped.
// A pixel is sampled at its centre; pixel (u, v) has its centre at image coordinates (u, v), the
// OpenCV convention, so a camera-frame point (x, y, z) lands at (fx x / z + cx, fy y / z + cy).
//
// Determinism: the output depends only on the inputs (bit-identical across runs and processes).
// Thread-safety: a Rasterizer keeps scratch buffers; use one per thread. The returned images are
// owned by the caller; their memory comes from the rasteriser's FramePool (frame_pool.h), so
// frames the caller has released are reused for later ones.
// Cost (one core, sim/README.md "Measured"): per primitive a bounding-sphere cull and a transform
// of its template vertices; per triangle an exact integer setup; per covered pixel a 4-wide SSE2
// depth test with branch-free selects into a packed colour buffer, written out as BGR once; the
// depth read-out touches only the pixels the depth image keeps.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <opencv2/core.hpp>
#include <vector>

#include "sim/render/frame_pool.h"
#include "sim/render/scene.h"
#include "sim/render/tessellation.h"

namespace grounded::sim {

struct RenderOptions {
  bool colour = true;     // fill RenderedImages::colour: CV_8UC3, BGR
  bool depth = true;      // fill RenderedImages::depth: CV_32F, metres along the optical axis (z), 0 = missing
  bool body_ids = false;  // fill RenderedImages::body_id: CV_32S, Primitive::body_id, -1 = background
  bool srgb = true;       // encode the linear shaded colour as sRGB (what a camera delivers); else linear * 255
  float light_scale = 1;    // multiplies every Light::intensity (per-frame lighting jitter)
  float ambient_scale = 1;  // multiplies SceneView::ambient
  // Level of detail for curved shapes: about one ring segment per this many pixels of projected
  // circumference, between 8 segments and TessellationOptions::segments. 0 = always the finest.
  double lod_pixels_per_segment = 6;
  // Depth read-out at every k-th pixel: RenderedImages::depth is ceil(h / k) x ceil(w / k) and
  // depth pixel (u, v) is the z-buffer at image pixel (k u, k v), the same value a full-size
  // depth image holds there (the ZCam's registered 320x240 depth from its 640x480 pass: k = 2).
  int depth_stride = 1;
  // Called on each colour row right after it is written, while it is still in cache, with the
  // row index and its 3 * width BGR bytes (the cameras add their pixel noise here, saving a pass
  // over the image). Empty: none.
  std::function<void(int row, std::uint8_t* bgr)> colour_row_filter;
};

struct RenderedImages {
  cv::Mat colour;   // empty unless RenderOptions::colour
  cv::Mat depth;    // empty unless RenderOptions::depth; 0 where nothing lies within [near_m, far_m];
                    // (h / depth_stride) x (w / depth_stride), rounded up
  cv::Mat body_id;  // empty unless RenderOptions::body_ids (ground truth for tests only)
};

struct RenderStats {
  std::int64_t triangles_in = 0;     // triangles of all primitives that survived primitive culling
  std::int64_t triangles_drawn = 0;  // triangles that reached the rasteriser (front-facing, in view)
};

namespace raster_detail {
struct ScreenVertex {
  std::int64_t x, y;  // image position in 1/256 pixel
  double inv_z;
};
}  // namespace raster_detail

class Rasterizer {
 public:
  explicit Rasterizer(const TessellationOptions& tessellation = {});

  // Throws std::invalid_argument naming the offending field (e.g. "scene.primitives[3].radius")
  // for NaN/inf poses or sizes, negative sizes, zero light directions and bad camera intrinsics.
  RenderedImages render(const SceneView& scene, const CameraModel& camera, const RenderOptions& options = {});

  // The pool the returned images come from (the cameras take their other frames from it too).
  FramePool& frame_pool() { return frames_; }

  const RenderStats& last_stats() const { return stats_; }
  // The finest tessellation (TessellationOptions as given).
  const ShapeTemplates& templates() const { return levels_.back(); }

 private:
  std::vector<ShapeTemplates> levels_;      // coarse to fine; the last is the options as given
  FramePool frames_;                        // memory of the returned images
  RenderStats stats_;
  std::vector<float> inverse_depth_;        // z-buffer of 1/z, row-major
  std::vector<std::uint32_t> colour_;       // colour buffer, B | G << 8 | R << 16, row-major
  std::vector<std::int32_t> ids_;           // body-id buffer, row-major
  std::vector<Eigen::Vector3f> local_;      // scratch: one primitive's local vertices
  std::vector<Eigen::Vector3f> camera_;     // scratch: the same in the camera frame
  std::vector<unsigned> codes_;             // scratch: per-vertex clip outcodes
  std::vector<raster_detail::ScreenVertex> screen_;  // scratch: per-vertex projection (when in front)
};

// Checks the scene and camera as render() does (throws std::invalid_argument).
void validate_scene(const SceneView& scene);
void validate_camera(const CameraModel& camera, const char* name = "camera");

}  // namespace grounded::sim
