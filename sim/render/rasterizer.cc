#include "sim/render/rasterizer.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace grounded::sim {
namespace {

constexpr int kSubpixelBits = 8;  // vertex positions snap to 1/256 pixel
constexpr std::int64_t kSubpixel = 1 << kSubpixelBits;
constexpr double kGuardBandPx = 4096;  // triangles reaching beyond this are clipped in 3D first
constexpr std::size_t kSpanPad = 4;      // buffer entries after the last row (fill_span's last group)

std::int64_t floor_div(std::int64_t n, std::int64_t d) {  // d > 0
  std::int64_t q = n / d;
  if ((n % d != 0) && (n < 0)) --q;
  return q;
}

[[noreturn]] void fail(const std::string& field, const std::string& what) {
  throw std::invalid_argument(field + ": " + what);
}

bool finite(const Eigen::Isometry3d& t) { return t.matrix().allFinite(); }

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void check_non_negative(const std::string& field, double v) {
  if (!std::isfinite(v)) fail(field, "not finite (" + number(v) + ")");
  if (v < 0) fail(field, "negative (" + number(v) + ")");
}

// sRGB transfer function (IEC 61966-2-1), tabulated over [0, 1] on 4096 steps.
struct SrgbTable {
  std::array<std::uint8_t, 4097> srgb{}, linear{};
  SrgbTable() {
    for (int i = 0; i <= 4096; ++i) {
      const double c = i / 4096.0;
      const double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
      srgb[i] = static_cast<std::uint8_t>(std::lround(std::clamp(s, 0.0, 1.0) * 255));
      linear[i] = static_cast<std::uint8_t>(std::lround(c * 255));
    }
  }
};
const SrgbTable& srgb_table() {
  static const SrgbTable table;  // immutable after construction (thread-safe static init)
  return table;
}

std::uint8_t encode(float linear_value, bool srgb) {
  const int i = static_cast<int>(std::clamp(linear_value, 0.f, 1.f) * 4096.f + 0.5f);
  return srgb ? srgb_table().srgb[i] : srgb_table().linear[i];
}

// A clipping plane in the camera frame: keep points with n . p + d >= 0.
struct Plane {
  Eigen::Vector3f n;
  float d;
  float eval(const Eigen::Vector3f& p) const { return n.dot(p) + d; }
};

// Sutherland-Hodgman against one plane; polygons here have at most 3 + number of planes vertices.
int clip_polygon(const Eigen::Vector3f* in, int count, const Plane& plane, Eigen::Vector3f* out) {
  int m = 0;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3f& a = in[i];
    const Eigen::Vector3f& b = in[(i + 1) % count];
    const float da = plane.eval(a), db = plane.eval(b);
    if (da >= 0) out[m++] = a;
    if ((da >= 0) != (db >= 0)) out[m++] = a + (b - a) * (da / (da - db));
  }
  return m;
}

using raster_detail::ScreenVertex;

// Everything the span loop needs about one triangle's destination: row-major buffers of
// width x height (the colour is packed B | G << 8 | R << 16 and written out as BGR at the end).
struct Target {
  int width, height;
  float* inverse_depth;
  std::uint32_t* colour;  // nullptr: no colour
  std::int32_t* ids;      // nullptr: no mask
  std::uint32_t bgr;
  std::int32_t body_id;
};

std::uint32_t pack_bgr(const std::array<std::uint8_t, 3>& bgr) {
  return bgr[0] | (static_cast<std::uint32_t>(bgr[1]) << 8) | (static_cast<std::uint32_t>(bgr[2]) << 16);
}

// One span of a row, columns lo..hi: where w = base + gx * col is nearer than the z-buffer
// (w > z, so the first-drawn surface wins ties), store w and the triangle's colour and id. The
// SSE2 loop does exactly the scalar loop's float operations (a product, then a sum; the column
// as an exact float), so both give the same bits. It runs whole groups of four with the lanes
// past `hi` masked off (they store back what they loaded; the buffers have kSpanPad entries of
// padding after the last row), and all selects are branch-free.
template <bool kColour, bool kIds>
inline void fill_span(float* z, std::uint32_t* c, std::int32_t* id, std::int64_t lo, std::int64_t hi, float base,
                      float gx, std::uint32_t bgr, std::int32_t body) {
#if defined(__SSE2__)
  const __m128 vgx = _mm_set1_ps(gx), vbase = _mm_set1_ps(base), four = _mm_set1_ps(4.f);
  const float c0 = static_cast<float>(lo);
  __m128 vcol = _mm_setr_ps(c0, c0 + 1, c0 + 2, c0 + 3);  // exact: columns are < 2^24
  const __m128 last = _mm_set1_ps(static_cast<float>(hi));
  const __m128i vbgr = _mm_set1_epi32(static_cast<int>(bgr)), vid = _mm_set1_epi32(body);
  for (std::int64_t col = lo; col <= hi; col += 4, vcol = _mm_add_ps(vcol, four)) {
    const __m128 w = _mm_add_ps(vbase, _mm_mul_ps(vgx, vcol));
    const __m128 old = _mm_loadu_ps(z + col);
    const __m128 nearer = _mm_and_ps(_mm_cmpgt_ps(w, old), _mm_cmple_ps(vcol, last));
    _mm_storeu_ps(z + col, _mm_or_ps(_mm_and_ps(nearer, w), _mm_andnot_ps(nearer, old)));
    const __m128i mask = _mm_castps_si128(nearer);
    if constexpr (kColour) {
      auto* p = reinterpret_cast<__m128i*>(c + col);
      _mm_storeu_si128(p, _mm_or_si128(_mm_and_si128(mask, vbgr), _mm_andnot_si128(mask, _mm_loadu_si128(p))));
    }
    if constexpr (kIds) {
      auto* p = reinterpret_cast<__m128i*>(id + col);
      _mm_storeu_si128(p, _mm_or_si128(_mm_and_si128(mask, vid), _mm_andnot_si128(mask, _mm_loadu_si128(p))));
    }
  }
#else
  for (std::int64_t col = lo; col <= hi; ++col) {
    const float w = base + gx * static_cast<float>(col);
    if (w > z[col]) {
      z[col] = w;
      if constexpr (kColour) c[col] = bgr;
      if constexpr (kIds) id[col] = body;
    }
  }
#endif
}

// floor(n / d) for d > 0 and |n| < 2^53, without an integer division: the truncated double
// quotient is off by at most two, and the remainder checks correct it exactly.
inline void floor_div_rem(std::int64_t n, std::int64_t d, std::int64_t& q, std::int64_t& r) {
  q = static_cast<std::int64_t>(static_cast<double>(n) / static_cast<double>(d));  // truncates
  r = n - q * d;
  while (r < 0) {
    --q;
    r += d;
  }
  while (r >= d) {
    ++q;
    r -= d;
  }
}

// Incremental exact floor(N_j / D) for N_j = N_0 + j * S (D > 0).
struct FloorStepper {
  std::int64_t q, r, sq, sr, d;
  void init(std::int64_t n0, std::int64_t s, std::int64_t divisor) {
    d = divisor;
    floor_div_rem(n0, d, q, r);
    floor_div_rem(s, d, sq, sr);
  }
  void step() {  // branch-free: the carry is as often taken as not
    q += sq;
    r += sr;
    const std::int64_t carry = -static_cast<std::int64_t>(r >= d);
    r -= d & carry;
    q -= carry;
  }
};

// The span loop for one triangle with kLower edges bounding columns from below and kUpper from
// above (1 + 1, 1 + 2 or 2 + 1: the edges' A coefficients sum to zero).
template <bool kColour, bool kIds, int kLower, int kUpper>
void draw_rows(FloorStepper* lower, FloorStepper* upper, std::int64_t row_begin, std::int64_t row_end,
               std::int64_t col_begin, std::int64_t col_end, double g0, double gy, float gx, const Target& t) {
  for (std::int64_t row = row_begin; row <= row_end; ++row) {
    std::int64_t lo = std::max(col_begin, lower[0].q), hi = std::min(col_end, upper[0].q);
    if constexpr (kLower == 2) lo = std::max(lo, lower[1].q);
    if constexpr (kUpper == 2) hi = std::min(hi, upper[1].q);
    for (int k = 0; k < kLower; ++k) lower[k].step();
    for (int k = 0; k < kUpper; ++k) upper[k].step();
    if (lo > hi) continue;
    const float base = static_cast<float>(g0 + gy * static_cast<double>(row));
    const std::int64_t offset = row * t.width;
    fill_span<kColour, kIds>(t.inverse_depth + offset, kColour ? t.colour + offset : nullptr,
                             kIds ? t.ids + offset : nullptr, lo, hi, base, gx, t.bgr, t.body_id);
  }
}

template <bool kColour, bool kIds>
void draw_triangle(ScreenVertex v0, ScreenVertex v1, ScreenVertex v2, const Target& t) {
  std::int64_t area = (v1.x - v0.x) * (v2.y - v0.y) - (v1.y - v0.y) * (v2.x - v0.x);
  if (area == 0) return;
  if (area < 0) {
    std::swap(v1, v2);
    area = -area;
  }
  const std::int64_t min_y = std::min({v0.y, v1.y, v2.y}), max_y = std::max({v0.y, v1.y, v2.y});
  const std::int64_t min_x = std::min({v0.x, v1.x, v2.x}), max_x = std::max({v0.x, v1.x, v2.x});
  std::int64_t row_begin = std::max<std::int64_t>(0, -floor_div(-min_y, kSubpixel));
  std::int64_t row_end = std::min<std::int64_t>(t.height - 1, floor_div(max_y, kSubpixel));
  const std::int64_t col_begin = std::max<std::int64_t>(0, -floor_div(-min_x, kSubpixel));
  const std::int64_t col_end = std::min<std::int64_t>(t.width - 1, floor_div(max_x, kSubpixel));
  if (row_begin > row_end || col_begin > col_end) return;

  // Edge functions E(X, Y) = A X + B Y + C >= bias, one per edge, bias from the tie rule: a
  // pixel centre exactly on an edge belongs to the triangle whose edge has A > 0, or A == 0 and
  // B > 0, so exactly one of two triangles sharing the edge draws it. Per row j (Y = 256 j) an
  // edge with A > 0 bounds the column from below, A < 0 from above; A == 0 bounds the rows.
  FloorStepper lower[2], upper[2];
  int n_lower = 0, n_upper = 0;
  const ScreenVertex* vs[3] = {&v0, &v1, &v2};
  for (int e = 0; e < 3; ++e) {
    const ScreenVertex& a = *vs[e];
    const ScreenVertex& b = *vs[(e + 1) % 3];
    const std::int64_t A = a.y - b.y, B = b.x - a.x, C = -A * a.x - B * a.y;
    const std::int64_t bias = (A > 0 || (A == 0 && B > 0)) ? 0 : 1;
    const std::int64_t ks = B * kSubpixel;  // K_j = ks * j + C
    if (A > 0) {  // column >= ceil((bias - K) / (256 A))
      const std::int64_t d = A * kSubpixel;
      lower[n_lower++].init(bias - (ks * row_begin + C) + d - 1, -ks, d);
    } else if (A < 0) {  // column <= floor((K - bias) / (-256 A))
      upper[n_upper++].init(ks * row_begin + C - bias, ks, -A * kSubpixel);
    } else if (ks > 0) {  // ks * j + C >= bias  <=>  j >= ceil((bias - C) / ks)
      row_begin = std::max(row_begin, -floor_div(C - bias, ks));
    } else {  // ks < 0: j <= floor((C - bias) / -ks)
      row_end = std::min(row_end, floor_div(C - bias, -ks));
    }
  }
  if (row_begin > row_end) return;
  // A horizontal edge may have moved row_begin: restart the steppers there.
  if (n_lower + n_upper < 3) {
    n_lower = n_upper = 0;
    for (int e = 0; e < 3; ++e) {
      const ScreenVertex& a = *vs[e];
      const ScreenVertex& b = *vs[(e + 1) % 3];
      const std::int64_t A = a.y - b.y, B = b.x - a.x, C = -A * a.x - B * a.y;
      const std::int64_t bias = (A > 0 || (A == 0 && B > 0)) ? 0 : 1;
      const std::int64_t ks = B * kSubpixel;
      if (A > 0) lower[n_lower++].init(bias - (ks * row_begin + C) + A * kSubpixel - 1, -ks, A * kSubpixel);
      if (A < 0) upper[n_upper++].init(ks * row_begin + C - bias, ks, -A * kSubpixel);
    }
  }

  // 1/z is affine in image coordinates; its plane from the snapped vertex positions.
  const double ax = static_cast<double>(v1.x - v0.x), ay = static_cast<double>(v1.y - v0.y);
  const double bx = static_cast<double>(v2.x - v0.x), by = static_cast<double>(v2.y - v0.y);
  const double dz1 = v1.inv_z - v0.inv_z, dz2 = v2.inv_z - v0.inv_z;
  const double inv_area = 1.0 / static_cast<double>(area);
  const double gx = (dz1 * by - dz2 * ay) * inv_area * kSubpixel;  // d(1/z)/du per pixel
  const double gy = (dz2 * ax - dz1 * bx) * inv_area * kSubpixel;  // d(1/z)/dv per pixel
  const double g0 =
      v0.inv_z - gx * (static_cast<double>(v0.x) / kSubpixel) - gy * (static_cast<double>(v0.y) / kSubpixel);
  const float gx_f = static_cast<float>(gx);
  if (n_lower == 1 && n_upper == 1) {
    draw_rows<kColour, kIds, 1, 1>(lower, upper, row_begin, row_end, col_begin, col_end, g0, gy, gx_f, t);
  } else if (n_lower == 2) {
    draw_rows<kColour, kIds, 2, 1>(lower, upper, row_begin, row_end, col_begin, col_end, g0, gy, gx_f, t);
  } else {
    draw_rows<kColour, kIds, 1, 2>(lower, upper, row_begin, row_end, col_begin, col_end, g0, gy, gx_f, t);
  }
}

using DrawFn = void (*)(ScreenVertex, ScreenVertex, ScreenVertex, const Target&);

void fill_floats(float* p, std::size_t n, float v) {
  std::size_t i = 0;
#if defined(__SSE2__)
  const __m128 vv = _mm_set1_ps(v);
  for (; i + 4 <= n; i += 4) _mm_storeu_ps(p + i, vv);
#endif
  for (; i < n; ++i) p[i] = v;
}

// Packed B | G << 8 | R << 16 pixels to 3-byte BGR, the background where nothing was drawn
// (1/z still 1 / far_m): a 4-byte store per pixel whose fourth byte the next pixel overwrites;
// the last pixel is stored in 3 bytes.
void write_bgr(const std::uint32_t* packed, const float* inverse_depth, float far_inv, std::uint32_t background,
               std::size_t n, std::uint8_t* bgr) {
  static_assert(std::endian::native == std::endian::little, "write_bgr stores the packed bytes as they lie in memory");
  const auto pixel = [&](std::size_t i) { return inverse_depth[i] > far_inv ? packed[i] : background; };
  if (n == 0) return;
  std::size_t i = 0;
#if defined(__SSE2__)
  // Four pixels at a time: select, then pack 4 x 3 bytes into one 8-byte and one 4-byte store.
  const __m128 far = _mm_set1_ps(far_inv);
  const __m128i bg = _mm_set1_epi32(static_cast<int>(background));
  for (; i + 4 <= n; i += 4) {
    const __m128i drawn = _mm_castps_si128(_mm_cmpgt_ps(_mm_loadu_ps(inverse_depth + i), far));
    const __m128i v = _mm_or_si128(_mm_and_si128(drawn, _mm_loadu_si128(reinterpret_cast<const __m128i*>(packed + i))),
                                   _mm_andnot_si128(drawn, bg));
    const auto lo = static_cast<std::uint64_t>(_mm_cvtsi128_si64(v));                       // p0 | p1 << 32
    const auto hi = static_cast<std::uint64_t>(_mm_cvtsi128_si64(_mm_unpackhi_epi64(v, v)));  // p2 | p3 << 32
    const std::uint64_t first8 = (lo & 0xffffffu) | ((lo >> 32) << 24) | (hi << 48);
    const auto last4 = static_cast<std::uint32_t>(((hi >> 16) & 0xffu) | ((hi >> 32) << 8));
    std::memcpy(bgr + 3 * i, &first8, 8);
    std::memcpy(bgr + 3 * i + 8, &last4, 4);
  }
#endif
  for (; i + 1 < n; ++i) {
    const std::uint32_t v = pixel(i);
    std::memcpy(bgr + 3 * i, &v, 4);
  }
  if (i < n) {
    const std::uint32_t v = pixel(n - 1);
    std::memcpy(bgr + 3 * (n - 1), &v, 3);
  }
}

// Depth in metres (0 = nothing nearer than far) at every k-th z-buffer entry of a row.
void read_depth(const float* inverse_depth, int k, int n, float far_inv, float* depth) {
  int c = 0;
#if defined(__SSE2__)
  if (k == 1) {  // the same correctly rounded division and compare as the scalar loop
    const __m128 one = _mm_set1_ps(1.f), far = _mm_set1_ps(far_inv);
    for (; c + 4 <= n; c += 4) {
      const __m128 z = _mm_loadu_ps(inverse_depth + c);
      _mm_storeu_ps(depth + c, _mm_and_ps(_mm_cmpgt_ps(z, far), _mm_div_ps(one, z)));
    }
  } else if (k == 2) {  // the ZCam: every other entry (reads at most one past the row: padding)
    const __m128 one = _mm_set1_ps(1.f), far = _mm_set1_ps(far_inv);
    for (; c + 4 <= n; c += 4) {
      const __m128 z = _mm_shuffle_ps(_mm_loadu_ps(inverse_depth + 2 * c), _mm_loadu_ps(inverse_depth + 2 * c + 4),
                                      _MM_SHUFFLE(2, 0, 2, 0));
      _mm_storeu_ps(depth + c, _mm_and_ps(_mm_cmpgt_ps(z, far), _mm_div_ps(one, z)));
    }
  }
#endif
  for (; c < n; ++c) {
    const float z = inverse_depth[static_cast<std::size_t>(k) * c];
    depth[c] = z > far_inv ? 1.f / z : 0.f;
  }
}

double bounding_radius(const Primitive& p) {
  switch (p.shape) {
    case Primitive::Shape::Box: return p.half_extents.norm();
    case Primitive::Shape::Cylinder: return std::hypot(p.radius, 0.5 * p.length);
    case Primitive::Shape::Sphere: return p.radius;
    case Primitive::Shape::Capsule: return p.radius + 0.5 * p.length;
  }
  return 0;
}

}  // namespace

void validate_camera(const CameraModel& c, const char* name) {
  const std::string n = name;
  if (c.width <= 0 || c.width > 16384) fail(n + ".width", "must be in 1..16384, got " + std::to_string(c.width));
  if (c.height <= 0 || c.height > 16384) fail(n + ".height", "must be in 1..16384, got " + std::to_string(c.height));
  if (!(std::isfinite(c.fx) && c.fx > 0)) fail(n + ".fx", "must be a positive focal length, got " + number(c.fx));
  if (!(std::isfinite(c.fy) && c.fy > 0)) fail(n + ".fy", "must be a positive focal length, got " + number(c.fy));
  if (!std::isfinite(c.cx)) fail(n + ".cx", "not finite");
  if (!std::isfinite(c.cy)) fail(n + ".cy", "not finite");
  if (!(std::isfinite(c.near_m) && c.near_m > 0)) fail(n + ".near_m", "must be > 0, got " + number(c.near_m));
  if (!(std::isfinite(c.far_m) && c.far_m > c.near_m))
    fail(n + ".far_m", "must be finite and > near_m, got " + number(c.far_m));
  if (!finite(c.world_from_camera)) fail(n + ".world_from_camera", "not finite");
}

void validate_scene(const SceneView& s) {
  for (std::size_t i = 0; i < s.primitives.size(); ++i) {
    const Primitive& p = s.primitives[i];
    const auto f = [i](const char* field) { return "scene.primitives[" + std::to_string(i) + "]." + field; };
    if (!finite(p.world_from_local)) fail(f("world_from_local"), "not finite");
    const auto size = [&](const char* field, double v) {
      if (!(std::isfinite(v) && v >= 0)) check_non_negative(f(field), v);  // builds the message only on failure
    };
    switch (p.shape) {
      case Primitive::Shape::Box:
        size("half_extents[0]", p.half_extents.x());
        size("half_extents[1]", p.half_extents.y());
        size("half_extents[2]", p.half_extents.z());
        break;
      case Primitive::Shape::Cylinder:
      case Primitive::Shape::Capsule:
        size("length", p.length);
        [[fallthrough]];
      case Primitive::Shape::Sphere:
        size("radius", p.radius);
        break;
      default:
        fail(f("shape"), "unknown shape " + std::to_string(static_cast<int>(p.shape)));
    }
    if (!p.rgb.allFinite()) fail(f("rgb"), "not finite");
  }
  for (std::size_t i = 0; i < s.lights.size(); ++i) {
    const std::string f = "scene.lights[" + std::to_string(i) + "]";
    const double norm = s.lights[i].direction_world.norm();
    if (!std::isfinite(norm) || norm == 0) fail(f + ".direction_world", "must be a finite non-zero vector");
    if (!std::isfinite(s.lights[i].intensity)) fail(f + ".intensity", "not finite");
  }
  if (!std::isfinite(s.ambient)) fail("scene.ambient", "not finite");
  if (!s.background_rgb.allFinite()) fail("scene.background_rgb", "not finite");
}

Rasterizer::Rasterizer(const TessellationOptions& tessellation) {
  // Coarser levels of detail for small or distant curved primitives, then the requested one.
  for (int segments : {8, 12, 16}) {
    if (segments >= tessellation.segments) break;
    TessellationOptions coarse = tessellation;
    coarse.segments = segments;
    coarse.sphere_rings = std::max(2, tessellation.sphere_rings * segments / tessellation.segments);
    levels_.emplace_back(coarse);
  }
  levels_.emplace_back(tessellation);
}

RenderedImages Rasterizer::render(const SceneView& scene, const CameraModel& cam, const RenderOptions& options) {
  validate_camera(cam);
  validate_scene(scene);
  if (!(std::isfinite(options.light_scale) && std::isfinite(options.ambient_scale)))
    fail("render_options.light_scale/ambient_scale", "not finite");
  if (!(std::isfinite(options.lod_pixels_per_segment) && options.lod_pixels_per_segment >= 0))
    fail("render_options.lod_pixels_per_segment", "must be >= 0");
  if (options.depth_stride < 1 || options.depth_stride > 64)
    fail("render_options.depth_stride", "must be in 1..64, got " + std::to_string(options.depth_stride));
  stats_ = {};
  const int w = cam.width, h = cam.height;
  const std::size_t pixels = static_cast<std::size_t>(w) * h;
  const float far_inv = static_cast<float>(1.0 / cam.far_m);
  // Only the z-buffer is cleared: a pixel was drawn this frame exactly when its 1/z exceeds
  // 1 / far_m, so the colour buffer needs no clear (write_bgr puts the background elsewhere).
  inverse_depth_.resize(pixels + kSpanPad);
  fill_floats(inverse_depth_.data(), inverse_depth_.size(), far_inv);  // farther than far_m never wins
  if (options.colour) colour_.resize(pixels + kSpanPad);
  if (options.body_ids) ids_.assign(pixels + kSpanPad, -1);

  RenderedImages out;
  const Eigen::Isometry3d camera_from_world = cam.world_from_camera.inverse(Eigen::Isometry);
  std::vector<std::pair<Eigen::Vector3f, float>> lights;  // travel direction in camera frame, intensity
  for (const Light& l : scene.lights)
    lights.emplace_back((camera_from_world.linear() * l.direction_world.normalized()).cast<float>(),
                        l.intensity * options.light_scale);

  // Frustum planes through the outer pixel edges, in the camera frame (scaled, unnormalised).
  const float fx = static_cast<float>(cam.fx), fy = static_cast<float>(cam.fy);
  const float cx = static_cast<float>(cam.cx), cy = static_cast<float>(cam.cy);
  const auto side_planes = [&](float margin) {
    return std::array<Plane, 4>{Plane{{fx, 0, cx + 0.5f + margin}, 0}, Plane{{-fx, 0, w - 0.5f - cx + margin}, 0},
                                Plane{{0, fy, cy + 0.5f + margin}, 0}, Plane{{0, -fy, h - 0.5f - cy + margin}, 0}};
  };
  const std::array<Plane, 4> view = side_planes(0);
  const std::array<Plane, 4> guard = side_planes(static_cast<float>(kGuardBandPx));
  const Plane near_plane{{0, 0, 1}, static_cast<float>(-cam.near_m)};
  const Plane far_plane{{0, 0, -1}, static_cast<float>(cam.far_m)};
  constexpr unsigned kNear = 1u, kGuard = 0xfu << 6;  // outcode bits that force clipping

  Target target{w, h, inverse_depth_.data(), options.colour ? colour_.data() : nullptr,
                options.body_ids ? ids_.data() : nullptr, 0, -1};
  DrawFn draw = options.colour ? (options.body_ids ? &draw_triangle<true, true> : &draw_triangle<true, false>)
                               : (options.body_ids ? &draw_triangle<false, true> : &draw_triangle<false, false>);

  const auto project = [&](const Eigen::Vector3f& p) {
    const double iz = 1.0 / static_cast<double>(p.z());
    const double u = (cam.fx * p.x() * iz + cam.cx) * kSubpixel, v = (cam.fy * p.y() * iz + cam.cy) * kSubpixel;
    // Round half away from zero; |u|, |v| are bounded by the guard band.
    return ScreenVertex{static_cast<std::int64_t>(u + (u >= 0 ? 0.5 : -0.5)),
                        static_cast<std::int64_t>(v + (v >= 0 ? 0.5 : -0.5)), iz};
  };
  const auto shade = [&](const Eigen::Vector3f& p0, const Eigen::Vector3f& p1, const Eigen::Vector3f& p2,
                         const Eigen::Vector3f& rgb) {
    const Eigen::Vector3f n = (p1 - p0).cross(p2 - p0).normalized();
    float intensity = scene.ambient * options.ambient_scale;
    for (const auto& [dir, strength] : lights) intensity += strength * std::max(0.f, -n.dot(dir));
    const Eigen::Vector3f c = rgb * intensity;
    return pack_bgr({encode(c.z(), options.srgb), encode(c.y(), options.srgb), encode(c.x(), options.srgb)});
  };

  for (const Primitive& prim : scene.primitives) {
    const Eigen::Isometry3d camera_from_local = camera_from_world * prim.world_from_local;
    // Cull whole primitives by their bounding sphere.
    const Eigen::Vector3f centre = camera_from_local.translation().cast<float>();
    const float radius = static_cast<float>(bounding_radius(prim));
    bool outside = near_plane.eval(centre) < -radius || far_plane.eval(centre) < -radius;
    for (const Plane& p : view) outside = outside || p.eval(centre) < -radius * p.n.norm();
    if (outside) continue;

    // Level of detail: enough segments for about one per lod_pixels_per_segment of the projected
    // circumference (deterministic: a function of the geometry only).
    const ShapeTemplates* level = &levels_.back();
    if (prim.shape != Primitive::Shape::Box && options.lod_pixels_per_segment > 0) {
      const double nearest = std::max(cam.near_m, static_cast<double>(centre.z()) - radius);
      const double circumference_px = 2 * std::numbers::pi * std::max(cam.fx, cam.fy) * prim.radius / nearest;
      for (const ShapeTemplates& l : levels_) {
        level = &l;
        if (l.options().segments * options.lod_pixels_per_segment >= circumference_px) break;
      }
    }
    const auto& triangles = level->vertices(prim, local_);
    const Eigen::Matrix3f rot = camera_from_local.linear().cast<float>();
    const std::size_t nv = local_.size();
    camera_.resize(nv);
    codes_.resize(nv);
    screen_.resize(nv);
    for (std::size_t i = 0; i < nv; ++i) {
      const Eigen::Vector3f p = rot * local_[i] + centre;
      camera_[i] = p;
      // Outcode: bit k set when the vertex is outside plane k (near, far, 4 view sides, 4 guard sides).
      unsigned code = 0;
      if (near_plane.eval(p) < 0) code |= kNear;
      if (far_plane.eval(p) < 0) code |= 2u;
      for (int k = 0; k < 4; ++k) {
        if (view[k].eval(p) < 0) code |= 4u << k;
        if (guard[k].eval(p) < 0) code |= 64u << k;
      }
      codes_[i] = code;
      if (!(code & (kNear | kGuard))) screen_[i] = project(p);
    }
    stats_.triangles_in += static_cast<std::int64_t>(triangles.size());
    target.body_id = prim.body_id;

    for (const auto& tri : triangles) {
      const unsigned c0 = codes_[tri[0]], c1 = codes_[tri[1]], c2 = codes_[tri[2]];
      if (c0 & c1 & c2) continue;  // entirely outside one plane
      if (!((c0 | c1 | c2) & (kNear | kGuard))) {
        // Fast path: all three vertices projected. Front faces wind clockwise on the y-down
        // image (negative signed area); the test is exact on the snapped positions.
        const ScreenVertex& s0 = screen_[tri[0]];
        const ScreenVertex& s1 = screen_[tri[1]];
        const ScreenVertex& s2 = screen_[tri[2]];
        if ((s1.x - s0.x) * (s2.y - s0.y) - (s1.y - s0.y) * (s2.x - s0.x) >= 0) continue;
        ++stats_.triangles_drawn;
        if (options.colour) target.bgr = shade(camera_[tri[0]], camera_[tri[1]], camera_[tri[2]], prim.rgb);
        draw(s0, s2, s1, target);
        continue;
      }
      // Slow path: back-face test in 3D (the camera sits at the origin), then clip.
      const Eigen::Vector3f& p0 = camera_[tri[0]];
      const Eigen::Vector3f& p1 = camera_[tri[1]];
      const Eigen::Vector3f& p2 = camera_[tri[2]];
      if ((p1 - p0).cross(p2 - p0).dot(p0) >= 0) continue;
      ++stats_.triangles_drawn;
      if (options.colour) target.bgr = shade(p0, p1, p2, prim.rgb);
      const unsigned any = c0 | c1 | c2;
      Eigen::Vector3f poly_a[12], poly_b[12];
      poly_a[0] = p0, poly_a[1] = p1, poly_a[2] = p2;
      int n = 3;
      Eigen::Vector3f* cur = poly_a;
      Eigen::Vector3f* nxt = poly_b;
      if (any & kNear) {
        n = clip_polygon(cur, n, near_plane, nxt);
        std::swap(cur, nxt);
      }
      for (int k = 0; k < 4 && n >= 3; ++k) {
        if (!(any & (64u << k))) continue;
        n = clip_polygon(cur, n, guard[k], nxt);
        std::swap(cur, nxt);
      }
      if (n < 3) continue;
      const ScreenVertex s0 = project(cur[0]);
      ScreenVertex prev = project(cur[1]);
      for (int k = 2; k < n; ++k) {
        const ScreenVertex next = project(cur[k]);
        draw(s0, prev, next, target);
        prev = next;
      }
    }
  }

  if (options.colour) {
    const Eigen::Vector3f& bg = scene.background_rgb;
    const std::uint32_t background =
        pack_bgr({encode(bg.z(), options.srgb), encode(bg.y(), options.srgb), encode(bg.x(), options.srgb)});
    out.colour = frames_.make(h, w, CV_8UC3);
    if (options.colour_row_filter) {
      for (int r = 0; r < h; ++r) {
        const std::size_t at = static_cast<std::size_t>(r) * w;
        std::uint8_t* row = out.colour.ptr<std::uint8_t>(r);
        write_bgr(colour_.data() + at, inverse_depth_.data() + at, far_inv, background, static_cast<std::size_t>(w), row);
        options.colour_row_filter(r, row);
      }
    } else {
      write_bgr(colour_.data(), inverse_depth_.data(), far_inv, background, pixels, out.colour.ptr<std::uint8_t>());
    }
  }
  if (options.body_ids) {
    out.body_id = frames_.make(h, w, CV_32S);
    std::memcpy(out.body_id.ptr<std::int32_t>(), ids_.data(), pixels * sizeof(std::int32_t));
  }
  if (options.depth) {
    const int k = options.depth_stride;
    out.depth = frames_.make((h + k - 1) / k, (w + k - 1) / k, CV_32F);
    for (int r = 0; r < out.depth.rows; ++r)
      read_depth(inverse_depth_.data() + static_cast<std::size_t>(k) * r * w, k, out.depth.cols, far_inv,
                 out.depth.ptr<float>(r));
  }
  return out;
}

}  // namespace grounded::sim
