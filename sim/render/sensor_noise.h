// Noise models of the simulated cameras, applied to noise-free rendered images.
//
// Colour (any 640x480 camera): per-frame lighting jitter (applied while rendering) and additive,
// zero-mean, approximately Gaussian pixel noise per channel. Depth (the ZCam, thesis section 3:
// "accurate to +-1-2 cm"): additive depth noise clamped to +-max_abs_m, and missing returns (0) at
// silhouette edges, where a time-of-flight pixel mixes a near and a far surface.
//
// Randomness: counter-based (counter_rng.h), keyed by (seed, frame_index, row or pixel), so a
// frame's noise does not depend on which frames were drawn before it or in what order. Same
// image + options + seed + frame index = bit-identical output. The objects hold only immutable
// noise tables: apply() is const and thread-safe.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace grounded::sim {

struct ColourNoiseOptions {
  double pixel_sigma = 2.0;    // std of the additive pixel noise, in 8-bit levels (per channel)
  double light_jitter = 0.05;  // relative std of the per-frame light and ambient gains
};

struct DepthNoiseOptions {
  double sigma_m = 0.006;       // std of the additive depth noise (m); ZCam "accurate to +-1-2 cm"
  double max_abs_m = 0.02;      // the noise is clamped to +-max_abs_m
  double edge_jump_m = 0.03;    // a 4-neighbour this much nearer/farther (or missing) marks an edge pixel
  double edge_dropout = 0.9;    // probability that an edge pixel reads 0 (missing)
  int edge_width_px = 1;        // width of the edge band on each side of a discontinuity (>= 1)
};

// Per-frame gains for the lights and the ambient term: 1 + light_jitter * N(0, 1) each (clamped
// to [0.5, 1.5]).
struct LightingGains {
  float light = 1, ambient = 1;
};
LightingGains lighting_jitter(const ColourNoiseOptions& options, std::uint64_t seed, std::uint64_t frame_index);

// Adds pixel noise to a CV_8UC3 image in place (saturating). Throws std::invalid_argument for a
// wrong image type or a negative/NaN sigma.
class ColourNoise {
 public:
  explicit ColourNoise(const ColourNoiseOptions& options, std::uint64_t seed);
  void apply(cv::Mat& bgr, std::uint64_t frame_index) const;
  // The same for one row of `bytes` = 3 * width bytes (row `row` of frame `frame_index`): apply()
  // is apply_row on every row, so a renderer may call it on each row as it writes it.
  void apply_row(std::uint8_t* bgr_row, int bytes, std::uint64_t frame_index, int row) const;

 private:
  // 64 Ki precomputed noise values (from `seed`); each row of each frame reads the table from a
  // random offset. Much cheaper than one random draw per channel, and a frame's rows still get
  // independent-looking noise.
  // Stored as the positive and negative parts of each value, so that applying it is two
  // saturating byte operations (the same result as clamp(p + n, 0, 255)).
  std::vector<std::uint8_t> plus_, minus_;
  std::uint64_t seed_;
  bool enabled_;
};

// The depth model. Throws std::invalid_argument for bad options.
class DepthNoise {
 public:
  DepthNoise(const DepthNoiseOptions& options, std::uint64_t seed);
  // Applies the model in place to a CV_32F depth image in metres (0 = missing). `clean` must be
  // the noise-free depth (edges are found on it before any pixel of `depth` changes, so both may
  // be the same image). Throws std::invalid_argument for wrong types or mismatched sizes.
  void apply(const cv::Mat& clean, cv::Mat& depth, std::uint64_t frame_index) const;
  // The same with the caller's scratch for the edge mask (reused across frames: no allocation).
  void apply(const cv::Mat& clean, cv::Mat& depth, std::uint64_t frame_index, cv::Mat& edges_scratch) const;

 private:
  // 64 Ki precomputed noise values (metres, clamped), read per row from a random offset as in
  // ColourNoise; the edge dropout draws one counter-based random number per edge pixel.
  std::vector<float> table_;
  DepthNoiseOptions options_;
  std::uint64_t seed_;
};

// One-off form of DepthNoise(options, seed).apply(clean, depth, frame_index).
void apply_depth_noise(const cv::Mat& clean, cv::Mat& depth, const DepthNoiseOptions& options, std::uint64_t seed,
                       std::uint64_t frame_index);

// The edge mask used by apply_depth_noise (CV_8U, 255 = within edge_width_px of a discontinuity).
cv::Mat depth_edges(const cv::Mat& clean, const DepthNoiseOptions& options);
// The same into `edges` (reallocated only when its size or type differs).
void depth_edges(const cv::Mat& clean, const DepthNoiseOptions& options, cv::Mat& edges);

}  // namespace grounded::sim
