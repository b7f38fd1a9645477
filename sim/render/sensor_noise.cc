#include "sim/render/sensor_noise.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "sim/render/counter_rng.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace grounded::sim {
namespace {

// Stream ids: each noise source draws from its own stream of the seed.
constexpr std::uint64_t kStreamLighting = 1, kStreamColourRows = 2, kStreamColourTable = 3, kStreamDepth = 4,
                        kStreamDropout = 5, kStreamDepthRows = 6;
constexpr std::size_t kTableSize = 1 << 16;

void check(bool ok, const std::string& field, const std::string& what) {
  if (!ok) throw std::invalid_argument(field + ": " + what);
}

}  // namespace

LightingGains lighting_jitter(const ColourNoiseOptions& o, std::uint64_t seed, std::uint64_t frame) {
  check(std::isfinite(o.light_jitter) && o.light_jitter >= 0, "colour_noise.light_jitter", "must be >= 0");
  const auto gain = [&](std::uint64_t which) {
    const double n = approx_normal(stream_key(seed, kStreamLighting, 2 * frame + which));
    return static_cast<float>(std::clamp(1.0 + o.light_jitter * n, 0.5, 1.5));
  };
  return {gain(0), gain(1)};
}

ColourNoise::ColourNoise(const ColourNoiseOptions& o, std::uint64_t seed) : seed_(seed) {
  check(std::isfinite(o.pixel_sigma) && o.pixel_sigma >= 0, "colour_noise.pixel_sigma", "must be >= 0");
  check(o.pixel_sigma <= 30, "colour_noise.pixel_sigma", "must be <= 30 levels");
  enabled_ = o.pixel_sigma > 0;
  if (!enabled_) return;
  plus_.resize(kTableSize);
  minus_.resize(kTableSize);
  for (std::size_t i = 0; i < kTableSize; ++i) {
    const long v = std::clamp<long>(std::lround(o.pixel_sigma * approx_normal(stream_key(seed, kStreamColourTable, i))),
                                    -127, 127);
    plus_[i] = static_cast<std::uint8_t>(std::max(0L, v));
    minus_[i] = static_cast<std::uint8_t>(std::max(0L, -v));
  }
}

void ColourNoise::apply(cv::Mat& bgr, std::uint64_t frame) const {
  check(bgr.type() == CV_8UC3, "colour image", "must be CV_8UC3");
  for (int r = 0; r < bgr.rows; ++r) apply_row(bgr.ptr<std::uint8_t>(r), bgr.cols * 3, frame, r);
}

void ColourNoise::apply_row(std::uint8_t* p, int n, std::uint64_t frame, int row) const {
  if (!enabled_) return;
  check(n >= 0 && static_cast<std::size_t>(n) < kTableSize / 2, "colour image", "too wide for the noise table");
  const std::uint64_t bits = stream_key(seed_, kStreamColourRows, frame * 65536u + static_cast<std::uint64_t>(row));
  const std::size_t offset = bits % (kTableSize - static_cast<std::size_t>(n));
  const std::uint8_t* plus = plus_.data() + offset;
  const std::uint8_t* minus = minus_.data() + offset;
  int i = 0;
#if defined(__SSE2__)
  for (; i + 16 <= n; i += 16) {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + i));
    const __m128i up = _mm_adds_epu8(v, _mm_loadu_si128(reinterpret_cast<const __m128i*>(plus + i)));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p + i),
                     _mm_subs_epu8(up, _mm_loadu_si128(reinterpret_cast<const __m128i*>(minus + i))));
  }
#endif
  for (; i < n; ++i) {
    const int up = std::min(255, p[i] + plus[i]);
    p[i] = static_cast<std::uint8_t>(std::max(0, up - minus[i]));
  }
}

cv::Mat depth_edges(const cv::Mat& clean, const DepthNoiseOptions& o) {
  cv::Mat edges;
  depth_edges(clean, o, edges);
  return edges;
}

void depth_edges(const cv::Mat& clean, const DepthNoiseOptions& o, cv::Mat& edges) {
  check(clean.type() == CV_32F, "depth image", "must be CV_32F");
  check(o.edge_width_px >= 1 && o.edge_width_px <= 16, "depth_noise.edge_width_px", "must be in 1..16");
  check(std::isfinite(o.edge_jump_m) && o.edge_jump_m > 0, "depth_noise.edge_jump_m", "must be > 0");
  const int h = clean.rows, w = clean.cols;
  const float jump = static_cast<float>(o.edge_jump_m);
  edges.create(h, w, CV_8U);  // no new memory when `edges` already has this size
  edges.setTo(cv::Scalar(0));
  // Mark both pixels of every horizontal and vertical neighbour pair that straddles a
  // discontinuity (or a valid/missing boundary).
  // Branch-free (a mark is 0 or 255, OR-ed in, so the order of the pairs does not matter); the
  // SSE2 loops compute the same float comparisons four pairs at a time.
  const auto differs = [jump](float a, float b) -> std::uint8_t {
    return static_cast<std::uint8_t>(-static_cast<int>(((a == 0) != (b == 0)) | (std::fabs(a - b) > jump)));
  };
#if defined(__SSE2__)
  const __m128 zero = _mm_setzero_ps(), sign = _mm_set1_ps(-0.f), vjump = _mm_set1_ps(jump);
  const auto differs4 = [&](const float* a, const float* b) {  // 4 marks as bytes of an int
    const __m128 va = _mm_loadu_ps(a), vb = _mm_loadu_ps(b);
    const __m128 zeros = _mm_xor_ps(_mm_cmpeq_ps(va, zero), _mm_cmpeq_ps(vb, zero));
    const __m128 far = _mm_cmpgt_ps(_mm_andnot_ps(sign, _mm_sub_ps(va, vb)), vjump);
    const __m128i m = _mm_castps_si128(_mm_or_ps(zeros, far));
    const __m128i words = _mm_packs_epi32(m, m);
    return static_cast<std::uint32_t>(_mm_cvtsi128_si32(_mm_packs_epi16(words, words)));
  };
  const auto mark4 = [](std::uint8_t* e, std::uint32_t marks) {
    std::uint32_t v;
    std::memcpy(&v, e, 4);
    v |= marks;
    std::memcpy(e, &v, 4);
  };
#endif
  for (int r = 0; r < h; ++r) {
    const float* d = clean.ptr<float>(r);
    std::uint8_t* e = edges.ptr<std::uint8_t>(r);
    int c = 0;  // horizontal pairs (c, c + 1)
#if defined(__SSE2__)
    // Pixel p is marked by pair (p - 1, p) or (p, p + 1): one store per four pixels (two
    // overlapping ones would stall on store-to-load forwarding).
    std::uint32_t carry = 0;  // the mark the last pair of the previous group puts on pixel c
    for (; c + 5 <= w; c += 4) {
      const std::uint32_t m = differs4(d + c, d + c + 1);
      mark4(e + c, m | (m << 8) | carry);
      carry = m >> 24;
    }
    if (carry) e[c] |= static_cast<std::uint8_t>(carry);  // the loop ran: c < w
#endif
    for (; c + 1 < w; ++c) {
      const std::uint8_t m = differs(d[c], d[c + 1]);
      e[c] |= m;
      e[c + 1] |= m;
    }
    if (r + 1 == h) break;
    const float* below = clean.ptr<float>(r + 1);
    std::uint8_t* e_below = edges.ptr<std::uint8_t>(r + 1);
    c = 0;  // vertical pairs (r, r + 1)
#if defined(__SSE2__)
    for (; c + 4 <= w; c += 4) {
      const std::uint32_t m = differs4(d + c, below + c);
      mark4(e + c, m);
      mark4(e_below + c, m);
    }
#endif
    for (; c < w; ++c) {
      const std::uint8_t m = differs(d[c], below[c]);
      e[c] |= m;
      e_below[c] |= m;
    }
  }
  if (o.edge_width_px > 1) {
    const int k = 2 * (o.edge_width_px - 1) + 1;
    cv::Mat grown(h, w, CV_8U, cv::Scalar(0));
    // Square dilation, written out to keep sim/render free of imgproc-specific border rules.
    for (int r = 0; r < h; ++r)
      for (int c = 0; c < w; ++c) {
        if (!edges.at<std::uint8_t>(r, c)) continue;
        for (int dr = -(k / 2); dr <= k / 2; ++dr)
          for (int dc = -(k / 2); dc <= k / 2; ++dc) {
            const int rr = r + dr, cc = c + dc;
            if (rr >= 0 && rr < h && cc >= 0 && cc < w) grown.at<std::uint8_t>(rr, cc) = 255;
          }
      }
    edges = grown;
  }
}

DepthNoise::DepthNoise(const DepthNoiseOptions& o, std::uint64_t seed) : options_(o), seed_(seed) {
  check(std::isfinite(o.sigma_m) && o.sigma_m >= 0, "depth_noise.sigma_m", "must be >= 0");
  check(std::isfinite(o.max_abs_m) && o.max_abs_m >= 0, "depth_noise.max_abs_m", "must be >= 0");
  check(o.edge_dropout >= 0 && o.edge_dropout <= 1, "depth_noise.edge_dropout", "must be in [0, 1]");
  check(o.edge_width_px >= 1 && o.edge_width_px <= 16, "depth_noise.edge_width_px", "must be in 1..16");
  check(std::isfinite(o.edge_jump_m) && o.edge_jump_m > 0, "depth_noise.edge_jump_m", "must be > 0");
  table_.resize(kTableSize);
  for (std::size_t i = 0; i < kTableSize; ++i)
    table_[i] = static_cast<float>(
        std::clamp(o.sigma_m * approx_normal(stream_key(seed, kStreamDepth, i)), -o.max_abs_m, o.max_abs_m));
}

void DepthNoise::apply(const cv::Mat& clean, cv::Mat& depth, std::uint64_t frame) const {
  cv::Mat edges;
  apply(clean, depth, frame, edges);
}

void DepthNoise::apply(const cv::Mat& clean, cv::Mat& depth, std::uint64_t frame, cv::Mat& edges) const {
  check(depth.type() == CV_32F, "depth image", "must be CV_32F");
  check(clean.size() == depth.size(), "clean depth image", "must have the size of the depth image");
  const int h = depth.rows, w = depth.cols;
  check(static_cast<std::size_t>(w) < kTableSize / 2, "depth image", "too wide for the noise table");
  depth_edges(clean, options_, edges);
  const std::uint64_t frame_base = frame * static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h);
  const std::uint64_t dropout_stream = stream_base(seed_, kStreamDropout);
  const auto noisy_pixel = [&](float* d, const std::uint8_t* e, const float* noise, int c, std::uint64_t row_base) {
    if (d[c] == 0) return;  // nothing to measure: stays missing
    if (e[c] && unit_double(mix64(dropout_stream ^ (row_base + static_cast<std::uint64_t>(c)))) < options_.edge_dropout) {
      d[c] = 0;
      return;
    }
    d[c] = std::max(1e-4f, d[c] + noise[c]);
  };
  for (int r = 0; r < h; ++r) {
    float* d = depth.ptr<float>(r);
    const std::uint8_t* e = edges.ptr<std::uint8_t>(r);
    const std::uint64_t bits = stream_key(seed_, kStreamDepthRows, frame * 65536u + static_cast<std::uint64_t>(r));
    const float* noise = table_.data() + bits % (kTableSize - static_cast<std::size_t>(w));
    const std::uint64_t row_base = frame_base + static_cast<std::uint64_t>(r) * w;  // pixel index of column 0
    int c = 0;
#if defined(__SSE2__)
    // Groups of four without an edge pixel: the scalar loop's operations, branch-free (a missing
    // pixel keeps its value; max(x, 1e-4) picks 1e-4 unless x > 1e-4, as std::max(1e-4f, x)).
    const __m128 zero = _mm_setzero_ps(), floor_m = _mm_set1_ps(1e-4f);
    for (; c + 4 <= w; c += 4) {
      std::uint32_t marks;
      std::memcpy(&marks, e + c, 4);
      if (marks) {
        for (int k = c; k < c + 4; ++k) noisy_pixel(d, e, noise, k, row_base);
        continue;
      }
      const __m128 v = _mm_loadu_ps(d + c);
      const __m128 present = _mm_cmpneq_ps(v, zero);
      const __m128 n = _mm_max_ps(_mm_add_ps(v, _mm_loadu_ps(noise + c)), floor_m);
      _mm_storeu_ps(d + c, _mm_or_ps(_mm_and_ps(present, n), _mm_andnot_ps(present, v)));
    }
#endif
    for (; c < w; ++c) noisy_pixel(d, e, noise, c, row_base);
  }
}

void apply_depth_noise(const cv::Mat& clean, cv::Mat& depth, const DepthNoiseOptions& options, std::uint64_t seed,
                       std::uint64_t frame) {
  DepthNoise(options, seed).apply(clean, depth, frame);
}

}  // namespace grounded::sim
