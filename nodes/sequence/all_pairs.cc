#include "nodes/sequence/all_pairs.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <new>
#include <numeric>
#include <stdexcept>
#include <string>
#include <thread>

#include "nodes/sequence/align_kernel.h"

namespace grounded::sequence {

namespace {

using detail::GroupJob;
using Kernel = void (*)(const GroupJob&);

// Working-set budgets (bytes) for one core's L2: the profile block of one
// target group and the boundary columns of a batch of queries. Measured on
// the bench (bench/align); they change speed only, never results.
constexpr std::size_t kProfileBlockBytes = 512 * 1024;
constexpr std::size_t kBoundaryBytes = 192 * 1024;
constexpr int kQueriesPerItem = 64;  // work item = one group × up to this many queries

int lanes_of(Isa isa) {
  switch (isa) {
    case Isa::kAvx512: return 16;
    case Isa::kAvx2: return 8;
    default: return 4;
  }
}

Kernel kernel_of(Isa isa) {
  switch (isa) {
    case Isa::kAvx512: return detail::run_group_avx512;
    case Isa::kAvx2: return detail::run_group_avx2;
    default: return detail::run_group_sse2;
  }
}

// 64-byte aligned float buffer that only grows (reused across work items).
class AlignedFloats {
 public:
  AlignedFloats() = default;
  AlignedFloats(const AlignedFloats&) = delete;
  AlignedFloats& operator=(const AlignedFloats&) = delete;
  ~AlignedFloats() { release(); }
  float* reserve(std::size_t n) {
    if (n > capacity_) {
      release();
      data_ = static_cast<float*>(::operator new[](n * sizeof(float), std::align_val_t(64)));
      capacity_ = n;
    }
    return data_;
  }

 private:
  void release() {
    if (data_ != nullptr) ::operator delete[](data_, std::align_val_t(64));
    data_ = nullptr;
    capacity_ = 0;
  }
  float* data_ = nullptr;
  std::size_t capacity_ = 0;
};

// Runs work(item) for item = 0..count−1 on `threads` threads (the caller's
// included), each item exactly once; rethrows the first exception.
void parallel_items(std::size_t count, int threads, const std::function<void(std::size_t, int)>& work) {
  std::atomic<std::size_t> next{0};
  const int n_threads = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads), std::max<std::size_t>(count, 1)));
  std::vector<std::exception_ptr> errors(n_threads);
  auto run = [&](int worker) {
    try {
      for (std::size_t k = next++; k < count; k = next++) work(k, worker);
    } catch (...) {
      errors[worker] = std::current_exception();
      next = count;
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < n_threads; ++w) pool.emplace_back(run, w);
  run(0);
  for (auto& t : pool) t.join();
  for (auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

struct WorkItem {
  int group;
  int query_begin;  // sorted positions of the queries
  int query_end;
  double cells;
};

struct Plan {
  int lanes = 0;
  std::vector<int> order;  // sorted position → original index (non-empty sequences, by length then index)
  std::vector<const int*> data;
  std::vector<int> length;
  std::vector<float> gap_run;
  std::vector<WorkItem> items;
  int block = 0;
  int batch = 0;
  int max_length = 0;
};

Plan make_plan(std::span<const std::vector<int>> sequences, int symbols, float gap, int lanes) {
  Plan plan;
  plan.lanes = lanes;
  for (std::size_t i = 0; i < sequences.size(); ++i) {
    if (!sequences[i].empty()) plan.order.push_back(static_cast<int>(i));
  }
  std::stable_sort(plan.order.begin(), plan.order.end(),
                   [&](int x, int y) { return sequences[x].size() < sequences[y].size(); });
  for (int i : plan.order) {
    plan.data.push_back(sequences[i].data());
    plan.length.push_back(static_cast<int>(sequences[i].size()));
  }
  plan.max_length = plan.length.empty() ? 0 : plan.length.back();
  plan.gap_run.resize(static_cast<std::size_t>(plan.max_length) + 1);
  plan.gap_run[0] = 0.0f;
  for (int k = 1; k <= plan.max_length; ++k) plan.gap_run[k] = plan.gap_run[k - 1] + gap;

  const std::size_t lane_bytes = static_cast<std::size_t>(lanes) * sizeof(float);
  plan.block = static_cast<int>(std::max<std::size_t>(8, kProfileBlockBytes / (lane_bytes * symbols)));
  plan.batch = static_cast<int>(
      std::clamp<std::size_t>(kBoundaryBytes / (lane_bytes * (plan.max_length + 1)), 1, kQueriesPerItem));

  const int n = static_cast<int>(plan.order.size());
  for (int g = 0; g * lanes < n; ++g) {
    const int end = std::min(n, (g + 1) * lanes);
    const double width = plan.length[end - 1];
    for (int q = 0; q < end; q += kQueriesPerItem) {
      const int qe = std::min(end, q + kQueriesPerItem);
      double cells = 0;
      for (int k = q; k < qe; ++k) cells += plan.length[k] * width;
      plan.items.push_back({g, q, qe, cells});
    }
  }
  // Largest first, so that the last items to be claimed are small.
  std::stable_sort(plan.items.begin(), plan.items.end(),
                   [](const WorkItem& x, const WorkItem& y) { return x.cells > y.cells; });
  return plan;
}

void validate(std::span<const std::vector<int>> sequences, const SubstitutionTable& table,
              const AllPairsOptions& options) {
  check_gap(options.gap);
  if (options.threads < 1) {
    throw std::invalid_argument("threads: must be at least 1, got " + std::to_string(options.threads));
  }
  if (!isa_supported(options.isa)) {
    throw std::invalid_argument(std::string("isa: this CPU does not support ") + isa_name(options.isa));
  }
  check_table(table);
  for (std::size_t i = 0; i < sequences.size(); ++i) {
    check_states(sequences[i], table.symbols, "sequences: sequence " + std::to_string(i));
    if (sequences[i].size() > (1u << 24)) {
      throw std::invalid_argument("sequences: sequence " + std::to_string(i) + " is longer than 2^24 states");
    }
  }
}

void scalar_pairs(std::span<const std::vector<int>> sequences, const SubstitutionTable& table, float gap,
                  int threads, const std::vector<int>& rows, Eigen::MatrixXf& out) {
  const int n = static_cast<int>(sequences.size());
  parallel_items(rows.size(), threads, [&](std::size_t k, int) {
    const int i = rows[k];
    for (int j = 0; j < n; ++j) {
      out(i, j) = out(j, i) = needleman_wunsch_cost(sequences[i], sequences[j], table, gap);
    }
  });
}

}  // namespace

bool isa_supported(Isa isa) {
#if defined(__x86_64__) || defined(__i386__)
  switch (isa) {
    case Isa::kAvx512: return __builtin_cpu_supports("avx512f");
    case Isa::kAvx2: return __builtin_cpu_supports("avx2");
    default: return true;
  }
#else
  return isa == Isa::kAuto || isa == Isa::kScalar || isa == Isa::kSse2;
#endif
}

Isa resolve_isa(Isa isa) {
  if (isa != Isa::kAuto) return isa;
  if (isa_supported(Isa::kAvx512)) return Isa::kAvx512;
  if (isa_supported(Isa::kAvx2)) return Isa::kAvx2;
  return Isa::kSse2;
}

const char* isa_name(Isa isa) {
  switch (isa) {
    case Isa::kAuto: return "auto";
    case Isa::kScalar: return "scalar";
    case Isa::kSse2: return "sse2";
    case Isa::kAvx2: return "avx2";
    case Isa::kAvx512: return "avx512";
  }
  return "?";
}

Eigen::MatrixXf all_pairs_cost(std::span<const std::vector<int>> sequences, const SubstitutionTable& table,
                               const AllPairsOptions& options) {
  validate(sequences, table, options);
  const int n = static_cast<int>(sequences.size());
  Eigen::MatrixXf out(n, n);
  const Isa isa = resolve_isa(options.isa);
  if (isa == Isa::kScalar) {
    std::vector<int> rows(n);
    std::iota(rows.begin(), rows.end(), 0);
    // Row i owns the pairs (i, j ≥ i), so no two threads write one entry.
    parallel_items(rows.size(), options.threads, [&](std::size_t k, int) {
      const int i = rows[k];
      for (int j = i; j < n; ++j) {
        out(i, j) = out(j, i) = needleman_wunsch_cost(sequences[i], sequences[j], table, options.gap);
      }
    });
    return out;
  }

  // Pairs with an empty sequence are O(length): the scalar reference does them.
  std::vector<int> empty_rows;
  for (int i = 0; i < n; ++i) {
    if (sequences[i].empty()) empty_rows.push_back(i);
  }
  scalar_pairs(sequences, table, options.gap, 1, empty_rows, out);

  const int lanes = lanes_of(isa);
  const Kernel kernel = kernel_of(isa);
  const Plan plan = make_plan(sequences, table.symbols, options.gap, lanes);
  const int m = table.symbols;
  const int count = static_cast<int>(plan.order.size());

  struct Worker {
    AlignedFloats profile, scratch, costs;
    int built_group = -1;
  };
  std::vector<Worker> workers(static_cast<std::size_t>(options.threads));

  parallel_items(plan.items.size(), options.threads, [&](std::size_t k, int w) {
    const WorkItem& item = plan.items[k];
    Worker& worker = workers[static_cast<std::size_t>(w)];
    const int first = item.group * lanes;
    const int members = std::min(lanes, count - first);
    const int width = plan.length[first + members - 1];
    int lane_length[16];
    const int* lane_data[16];
    for (int l = 0; l < lanes; ++l) {
      const int pos = first + std::min(l, members - 1);  // a short last group repeats its last member
      lane_length[l] = plan.length[pos];
      lane_data[l] = plan.data[pos];
    }
    const std::size_t profile_floats = static_cast<std::size_t>(m) * width * lanes;
    float* profile = worker.profile.reserve(static_cast<std::size_t>(m) * plan.max_length * lanes);
    if (worker.built_group != item.group) {
      std::fill(profile, profile + profile_floats, 0.0f);
      for (int l = 0; l < lanes; ++l) {
        for (int j = 0; j < lane_length[l]; ++j) {
          const float* row = &table.cost[static_cast<std::size_t>(lane_data[l][j]) * m];  // symmetric table
          for (int s = 0; s < m; ++s) profile[(static_cast<std::size_t>(s) * width + j) * lanes + l] = row[s];
        }
      }
      worker.built_group = item.group;
    }
    const int queries = item.query_end - item.query_begin;
    GroupJob job;
    job.symbols = m;
    job.width = width;
    job.profile = profile;
    job.lane_length = lane_length;
    job.gap_run = plan.gap_run.data();
    job.gap = options.gap;
    job.block = std::min(plan.block, width);
    job.batch = plan.batch;
    job.queries = plan.data.data() + item.query_begin;
    job.query_length = plan.length.data() + item.query_begin;
    job.query_count = queries;
    job.scratch = worker.scratch.reserve(detail::scratch_floats(lanes, job.block, job.batch, plan.max_length));
    job.out = worker.costs.reserve(static_cast<std::size_t>(queries) * lanes);
    kernel(job);
    for (int qi = 0; qi < queries; ++qi) {
      const int pq = item.query_begin + qi;
      for (int l = 0; l < members; ++l) {
        const int pt = first + l;
        if (pq > pt) continue;  // the lower triangle is another item's upper triangle
        const int oq = plan.order[pq];
        const int ot = plan.order[pt];
        out(oq, ot) = out(ot, oq) = job.out[static_cast<std::size_t>(qi) * lanes + l];
      }
    }
  });
  return out;
}

Eigen::MatrixXf all_pairs_cost(std::span<const std::vector<int>> sequences, Grid grid,
                               const AllPairsOptions& options) {
  return all_pairs_cost(sequences, grid_substitution(grid), options);
}

namespace {

template <class Matrix>
Matrix take(const Matrix& matrix, std::span<const int> indices) {
  if (matrix.rows() != matrix.cols()) {
    throw std::invalid_argument("matrix: must be square, got " + std::to_string(matrix.rows()) + "x" +
                                std::to_string(matrix.cols()));
  }
  for (std::size_t k = 0; k < indices.size(); ++k) {
    if (indices[k] < 0 || indices[k] >= matrix.rows()) {
      throw std::invalid_argument("indices: entry " + std::to_string(k) + " = " + std::to_string(indices[k]) +
                                  " is outside 0.." + std::to_string(matrix.rows() - 1));
    }
  }
  const Eigen::Index k = static_cast<Eigen::Index>(indices.size());
  Matrix result(k, k);
  for (Eigen::Index c = 0; c < k; ++c) {
    for (Eigen::Index r = 0; r < k; ++r) result(r, c) = matrix(indices[r], indices[c]);
  }
  return result;
}

}  // namespace

Eigen::MatrixXf submatrix(const Eigen::MatrixXf& matrix, std::span<const int> indices) {
  return take(matrix, indices);
}

Eigen::MatrixXd submatrix(const Eigen::MatrixXd& matrix, std::span<const int> indices) {
  return take(matrix, indices);
}

double all_pairs_cells(std::span<const std::vector<int>> sequences) {
  double total = 0, sum = 0;
  for (const auto& s : sequences) {
    total += sum * static_cast<double>(s.size());
    sum += static_cast<double>(s.size());
  }
  return total;
}

}  // namespace grounded::sequence
