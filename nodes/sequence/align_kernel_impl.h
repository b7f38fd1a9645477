// Body of the all-pairs kernels, included once by each ISA's .cc file after
// its standard headers and inside its `#pragma GCC target` region. It defines
// only internal-linkage functions (anonymous namespace), so the differently
// targeted copies cannot be merged by the linker, plus the one entry point
// named by ALIGN_KERNEL_NAME.
//
// Needs: ALIGN_KERNEL_BYTES (vector size), ALIGN_KERNEL_ROWS (rows per strip),
// ALIGN_KERNEL_NAME (entry point), and align_kernel.h.
//
// Cache plan: the DP runs over column blocks of Bc target positions; inside a
// block, over a batch of Q queries; inside a query, over strips of R query
// rows walked as a skewed wavefront (row r lags row r−1 by one column), so the
// R cells of one step are independent and the add→min dependency chain of a
// row no longer bounds the speed. Per block the working set is the profile
// block (m·Bc·W floats), the Q boundary columns and one row of Bc vectors.

namespace {

constexpr int kLanes = ALIGN_KERNEL_BYTES / 4;
typedef float Vec __attribute__((vector_size(ALIGN_KERNEL_BYTES)));

inline Vec vmin(Vec a, Vec b) { return a < b ? a : b; }  // min is exact: any tie gives the same bits
inline Vec broadcast(float x) { return Vec{} + x; }
inline Vec load(const float* p) { return *reinterpret_cast<const Vec*>(p); }

// Rows i0 .. i0+R−1 of one query over one column block of bc columns.
// prow[r] points at the profile of row r's state at the block's first column.
// hrow[t] (t = 1..bc) holds row i0−1 on entry and row i0+R−1 on exit;
// bnd[i] holds H[i][block start − 1] on entry and H[i][block end] on exit for
// the strip's rows; carry holds H[i0−1][block start − 1] and is advanced.
template <int R>
void strip(const float* const* prow, Vec* hrow, Vec* bnd, int i0, Vec& carry, int bc, Vec g) {
  Vec h[R];
  Vec d[R];
#pragma GCC unroll 16
  for (int r = 0; r < R; ++r) h[r] = bnd[i0 + r];
  d[0] = carry;
#pragma GCC unroll 16
  for (int r = 1; r < R; ++r) d[r] = h[r - 1];
  carry = h[R - 1];

  // Prologue and epilogue steps: only rows r_lo..r_hi are inside the block.
  auto edge_step = [&](int t) {
    const int r_lo = t - bc > 0 ? t - bc : 0;
    const int r_hi = t - 1 < R - 1 ? t - 1 : R - 1;
    const Vec up0 = t <= bc ? hrow[t] : Vec{};
#pragma GCC unroll 16
    for (int r = R - 1; r >= 0; --r) {
      if (r < r_lo || r > r_hi) continue;
      const int j = t - r;
      const Vec up = r > 0 ? h[r - 1] : up0;
      const Vec cell = vmin(vmin(d[r] + load(prow[r] + (j - 1) * kLanes), up + g), h[r] + g);
      d[r] = up;
      h[r] = cell;
      if (j == bc) bnd[i0 + r] = cell;
    }
    if (r_hi == R - 1) hrow[t - (R - 1)] = h[R - 1];  // row R−1 is inside: it wrote column t − R + 1
  };

  if (bc < R) {  // too narrow for a full step: every step is an edge step
    for (int t = 1; t <= bc + R - 1; ++t) edge_step(t);
    return;
  }
  for (int t = 1; t < R; ++t) edge_step(t);
  int t = R;
  for (; t <= bc; ++t) {
    // Every row is inside the block. e[r] = h[r] + g is row r's left+gap and
    // row r+1's up+gap: the same sum, computed once.
    Vec e[R];
#pragma GCC unroll 16
    for (int r = 0; r < R; ++r) e[r] = h[r] + g;
    const Vec up0 = hrow[t];
    const Vec e_up0 = up0 + g;
#pragma GCC unroll 16
    for (int r = R - 1; r >= 0; --r) {
      const Vec up = r > 0 ? h[r - 1] : up0;
      const Vec e_up = r > 0 ? e[r - 1] : e_up0;
      const Vec cell = vmin(vmin(d[r] + load(prow[r] + (t - r - 1) * kLanes), e_up), e[r]);
      d[r] = up;
      h[r] = cell;
    }
    hrow[t - R + 1] = h[R - 1];
  }
  bnd[i0] = h[0];  // row 0 reached column bc at the last full step
  for (int k = 1; k < R; ++k) edge_step(bc + k);
}

// Rows i0..la of one query over one block: strips of R rows, then the
// remainder with R−1, R−2, ... (at most one strip each).
template <int R>
void query_rows(const int* a, int la, int i0, const float* profile, int width, int jb, int bc, Vec* hrow,
                Vec* bnd, Vec& carry, Vec g) {
  const float* prow[R];
  for (; i0 + R - 1 <= la; i0 += R) {
#pragma GCC unroll 16
    for (int r = 0; r < R; ++r) {
      prow[r] = profile + (static_cast<long>(a[i0 - 1 + r]) * width + (jb - 1)) * kLanes;
    }
    strip<R>(prow, hrow, bnd, i0, carry, bc, g);
  }
  if constexpr (R > 1) {
    if (i0 <= la) query_rows<R - 1>(a, la, i0, profile, width, jb, bc, hrow, bnd, carry, g);
  }
}

}  // namespace

namespace grounded::sequence::detail {

void ALIGN_KERNEL_NAME(const GroupJob& job) {
  const Vec g = broadcast(job.gap);
  const int width = job.width;
  const int bc_max = job.block;
  int max_len = 0;
  for (int q = 0; q < job.query_count; ++q) max_len = job.query_length[q] > max_len ? job.query_length[q] : max_len;
  Vec* hrow = reinterpret_cast<Vec*>(job.scratch);
  Vec* bnd_all = hrow + (bc_max + 1);
  const long bnd_stride = max_len + 1;

  for (int q0 = 0; q0 < job.query_count; q0 += job.batch) {
    const int nb = job.query_count - q0 < job.batch ? job.query_count - q0 : job.batch;
    for (int b = 0; b < nb; ++b) {
      Vec* bnd = bnd_all + b * bnd_stride;
      for (int i = 1; i <= job.query_length[q0 + b]; ++i) bnd[i] = broadcast(job.gap_run[i]);
    }
    for (int jb = 1; jb <= width; jb += bc_max) {
      const int bc = width - jb + 1 < bc_max ? width - jb + 1 : bc_max;
      for (int b = 0; b < nb; ++b) {
        const int q = q0 + b;
        Vec* bnd = bnd_all + b * bnd_stride;
        for (int t = 1; t <= bc; ++t) hrow[t] = broadcast(job.gap_run[jb - 1 + t]);
        // Row 0 of a block column is the top boundary, not computed by strips.
        Vec carry = broadcast(job.gap_run[jb - 1]);
        query_rows<ALIGN_KERNEL_ROWS>(job.queries[q], job.query_length[q], 1, job.profile, width, jb, bc, hrow,
                                      bnd, carry, g);
        for (int k = 0; k < kLanes; ++k) {
          const int lb = job.lane_length[k];
          if (lb >= jb && lb < jb + bc) job.out[static_cast<long>(q) * kLanes + k] = hrow[lb - jb + 1][k];
        }
      }
    }
  }
}

}  // namespace grounded::sequence::detail
