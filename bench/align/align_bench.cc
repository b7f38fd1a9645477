// All-pairs Needleman–Wunsch on SOM-like state sequences (lengths 100–400,
// 6×6 and 10×10 grids): our float kernels on 1 and 2 threads beside
// parasail's global routines (striped/scan/diag × 16/32-bit, CPU-dispatched)
// on the same sequences with the cost scaled to integers
// (sub = −round(100·distance), gap open = extend = 100·gap, i.e. 100·gap per
// gapped state).
//
// parasail routines are called through its CPU dispatchers (AVX2 here; 2.6
// has no AVX-512 kernels), plus SSE4.1 striped by name because parasail 2.6's
// AVX2 striped NW returns wrong scores when gap open == extend (linear gaps):
// e.g. −1141 where scan, diag, SSE4.1 striped and the serial parasail_nw all
// give −1082; a "wrong" count counts those as well as 16-bit saturation.
//
// Score checks, every run:
//  * integer reference: our kernel run on the scaled integer table (every
//    partial sum is an integer below 2^24, so float is exact); a parasail
//    routine is "correct" when all its scores equal it (16-bit striped
//    saturates on long, dissimilar pairs and is then wrong);
//  * our float costs must agree with it within the scaling error:
//    |100·cost − integer cost| ≤ 0.5·min(|a|, |b|) (at most one rounding of
//    ≤ 0.5 per substitution on either optimal path) + 1e-5 relative.
//
// Timing: wall clock (GCUPS, GCUPS_per_thread) and this process's CPU time
// (GCUPS_per_cpu_s). On a shared machine the wall rate measures the load as
// much as the code; the CPU-time rate is the per-core speed, and the summary
// ranks parasail's routines and states the ratio by it (and by wall clock).
//
// Flags (besides Google Benchmark's): --n=N sequences for the side-by-side
// runs (default 300), --full_n=N sequences for our full-size runs (default
// 2000; 0 skips them). At the end a summary prints GCUPS per core, the ratio
// to parasail's fastest correct routine, and the extrapolated time of the
// 2000-sequence all-pairs.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "nodes/sequence/all_pairs.h"

#ifdef GROUNDED_HAVE_PARASAIL
#include <parasail.h>
#endif

namespace {

using grounded::sequence::AllPairsOptions;
using grounded::sequence::Grid;
using grounded::sequence::Isa;
using grounded::sequence::SubstitutionTable;
using Sequences = std::vector<std::vector<int>>;

int g_n = 300;
int g_full_n = 2000;
constexpr int kScale = 100;

// A SOM state sequence of a sound or a movement: the best-matching node
// dwells for a few columns, then moves to a grid neighbour; now and then it
// jumps (an onset). Lengths uniform in 100..400.
Sequences som_like(Grid grid, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> length(100, 400), row(0, grid.rows - 1), col(0, grid.cols - 1), step(-1, 1);
  Sequences out(n);
  for (auto& s : out) {
    s.resize(length(rng));
    int r = row(rng), c = col(rng);
    for (auto& v : s) {
      const unsigned u = rng() % 100;
      if (u < 3) {
        r = row(rng);
        c = col(rng);
      } else if (u < 35) {
        r = std::clamp(r + step(rng), 0, grid.rows - 1);
        c = std::clamp(c + step(rng), 0, grid.cols - 1);
      }
      v = r * grid.cols + c;
    }
  }
  return out;
}

struct Data {
  Grid grid;
  Sequences full;
  Sequences side;            // the first g_n of full
  Eigen::MatrixXf integer;   // exact integer reference on `side`
  std::vector<int> int_sub;  // m × m scaled substitution costs
};

std::map<int, Data>& datasets() {
  static std::map<int, Data> d;
  return d;
}

Data& data_for(int side) {
  auto& d = datasets();
  auto it = d.find(side);
  if (it != d.end()) return it->second;
  Data data;
  data.grid = Grid{side, side};
  data.full = som_like(data.grid, std::max(g_n, g_full_n), 20110501 + side);
  data.side.assign(data.full.begin(), data.full.begin() + std::min<std::size_t>(g_n, data.full.size()));
  const SubstitutionTable grid_table = grounded::sequence::grid_substitution(data.grid);
  SubstitutionTable scaled = grid_table;
  const int m = grid_table.symbols;
  data.int_sub.resize(static_cast<std::size_t>(m) * m);
  for (std::size_t k = 0; k < scaled.cost.size(); ++k) {
    data.int_sub[k] = static_cast<int>(std::lround(kScale * static_cast<double>(grid_table.cost[k])));
    scaled.cost[k] = static_cast<float>(data.int_sub[k]);
  }
  AllPairsOptions options;
  options.gap = static_cast<float>(kScale);
  options.threads = 2;
  data.integer = grounded::sequence::all_pairs_cost(data.side, scaled, options);
  return d.emplace(side, std::move(data)).first->second;
}

struct Row {
  std::string name;
  int side, threads;
  double gcups;      // per wall-clock second, all threads together
  double cpu_gcups;  // per CPU second of this process: per-core speed, robust to a busy machine
  long wrong;
};
std::vector<Row>& rows() {
  static std::vector<Row> r;
  return r;
}

// Wall clock and this process's CPU time (all threads), started together.
struct Clock {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  double cpu = process_cpu();
  static double process_cpu() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
  double wall_seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count(); }
  double cpu_seconds() const { return process_cpu() - cpu; }
};

void report(benchmark::State& state, const std::string& name, int side, int threads, double cells, double secs,
            double cpu_secs, long wrong) {
  state.SetIterationTime(secs);
  state.counters["GCUPS"] = cells / secs / 1e9;
  state.counters["GCUPS_per_thread"] = cells / secs / 1e9 / threads;
  state.counters["GCUPS_per_cpu_s"] = cells / cpu_secs / 1e9;
  state.counters["wrong_scores"] = static_cast<double>(wrong);
  rows().push_back({name, side, threads, cells / secs / 1e9, cells / cpu_secs / 1e9, wrong});
}

void bm_grounded(benchmark::State& state, int side, int threads, Isa isa, bool full) {
  Data& d = data_for(side);
  const Sequences& seqs = full ? d.full : d.side;
  AllPairsOptions options;
  options.threads = threads;
  options.isa = isa;
  const double cells = grounded::sequence::all_pairs_cells(seqs);
  for (auto _ : state) {
    const Clock clock;
    const Eigen::MatrixXf cost = grounded::sequence::all_pairs_cost(seqs, d.grid, options);
    const double secs = clock.wall_seconds(), cpu_secs = clock.cpu_seconds();
    long wrong = 0;
    if (!full) {
      for (int i = 0; i < cost.rows(); ++i) {
        for (int j = i + 1; j < cost.cols(); ++j) {
          const double bound = 0.5 * std::min(seqs[i].size(), seqs[j].size()) + 1e-5 * d.integer(i, j);
          wrong += std::abs(kScale * static_cast<double>(cost(i, j)) - d.integer(i, j)) > bound;
        }
      }
    }
    report(state, std::string("grounded_") + grounded::sequence::isa_name(grounded::sequence::resolve_isa(isa)) +
                      (full ? "_full" : ""),
           side, threads, cells, secs, cpu_secs, wrong);
  }
  state.counters["n"] = static_cast<double>(seqs.size());
}

#ifdef GROUNDED_HAVE_PARASAIL
struct ParasailRoutine {
  const char* name;
  parasail_pfunction_t* with_profile;  // null: plain function
  parasail_pcreator_t* creator;
  parasail_function_t* plain;
};

const std::vector<ParasailRoutine>& parasail_routines() {
  static const std::vector<ParasailRoutine> r{
      {"nw_striped_profile_16", parasail_nw_striped_profile_16, parasail_profile_create_16, nullptr},
      {"nw_striped_profile_32", parasail_nw_striped_profile_32, parasail_profile_create_32, nullptr},
      // The dispatcher picks AVX2, whose striped NW is wrong with open == extend
      // in parasail 2.6 (see the summary); SSE4.1 striped is right, so time it too.
      {"nw_striped_profile_sse41_128_16", parasail_nw_striped_profile_sse41_128_16,
       parasail_profile_create_sse_128_16, nullptr},
      {"nw_striped_profile_sse41_128_32", parasail_nw_striped_profile_sse41_128_32,
       parasail_profile_create_sse_128_32, nullptr},
      {"nw_scan_profile_16", parasail_nw_scan_profile_16, parasail_profile_create_16, nullptr},
      {"nw_scan_profile_32", parasail_nw_scan_profile_32, parasail_profile_create_32, nullptr},
      {"nw_diag_16", nullptr, nullptr, parasail_nw_diag_16},
      {"nw_diag_32", nullptr, nullptr, parasail_nw_diag_32},
  };
  return r;
}

void bm_parasail(benchmark::State& state, int side, int threads, const ParasailRoutine& routine) {
  Data& d = data_for(side);
  const int m = d.grid.rows * d.grid.cols;
  // Symbol s ↦ byte s+1, skipping '*' (parasail appends it to the alphabet);
  // case-sensitive, or 'a' and 'A' would be one symbol.
  auto code = [](int s) { return static_cast<char>(s + 1 >= '*' ? s + 2 : s + 1); };
  std::string alphabet;
  for (int s = 0; s < m; ++s) alphabet.push_back(code(s));
  parasail_matrix_t* matrix = parasail_matrix_create_case_sensitive(alphabet.c_str(), 0, 0);
  for (int a = 0; a < m; ++a) {
    for (int b = 0; b < m; ++b) parasail_matrix_set_value(matrix, a, b, -d.int_sub[static_cast<std::size_t>(a) * m + b]);
  }
  std::vector<std::string> text;
  for (const auto& s : d.side) {
    std::string t;
    for (int v : s) t.push_back(code(v));
    text.push_back(std::move(t));
  }
  const int n = static_cast<int>(text.size());
  const double cells = grounded::sequence::all_pairs_cells(d.side);
  std::vector<int> score(static_cast<std::size_t>(n) * n, 0);
  std::vector<char> saturated(static_cast<std::size_t>(n) * n, 0);
  for (auto _ : state) {
    std::atomic<int> next{0};
    auto work = [&] {
      for (int i = next++; i < n; i = next++) {
        parasail_profile_t* profile =
            routine.creator ? routine.creator(text[i].data(), static_cast<int>(text[i].size()), matrix) : nullptr;
        for (int j = i + 1; j < n; ++j) {
          parasail_result_t* r =
              profile ? routine.with_profile(profile, text[j].data(), static_cast<int>(text[j].size()), kScale, kScale)
                      : routine.plain(text[i].data(), static_cast<int>(text[i].size()), text[j].data(),
                                      static_cast<int>(text[j].size()), kScale, kScale, matrix);
          score[static_cast<std::size_t>(i) * n + j] = parasail_result_get_score(r);
          saturated[static_cast<std::size_t>(i) * n + j] = static_cast<char>(parasail_result_is_saturated(r));
          parasail_result_free(r);
        }
        if (profile) parasail_profile_free(profile);
      }
    };
    const Clock clock;
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
    const double secs = clock.wall_seconds(), cpu_secs = clock.cpu_seconds();
    long wrong = 0;
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        const std::size_t k = static_cast<std::size_t>(i) * n + j;
        wrong += saturated[k] || -score[k] != static_cast<int>(d.integer(i, j));
      }
    }
    report(state, std::string("parasail_") + routine.name, side, threads, cells, secs, cpu_secs, wrong);
  }
  parasail_matrix_free(matrix);
}
#endif

void register_all() {
  for (int side : {6, 10}) {
    const std::string g = std::to_string(side) + "x" + std::to_string(side);
    for (int threads : {1, 2}) {
      benchmark::RegisterBenchmark(("grounded/" + g + "/threads:" + std::to_string(threads)).c_str(),
                                   bm_grounded, side, threads, Isa::kAuto, false)
          ->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);
    }
    for (Isa isa : {Isa::kSse2, Isa::kAvx2}) {
      if (!grounded::sequence::isa_supported(isa) || grounded::sequence::resolve_isa(Isa::kAuto) == isa) continue;
      benchmark::RegisterBenchmark(
          ("grounded_" + std::string(grounded::sequence::isa_name(isa)) + "/" + g + "/threads:1").c_str(),
          bm_grounded, side, 1, isa, false)
          ->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);
    }
#ifdef GROUNDED_HAVE_PARASAIL
    for (const ParasailRoutine& r : parasail_routines()) {
      for (int threads : {1, 2}) {
        benchmark::RegisterBenchmark(
            ("parasail_" + std::string(r.name) + "/" + g + "/threads:" + std::to_string(threads)).c_str(),
            bm_parasail, side, threads, r)
            ->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);
      }
    }
#endif
    if (g_full_n > 0) {
      for (int threads : {1, 2}) {
        benchmark::RegisterBenchmark(("grounded_full/" + g + "/threads:" + std::to_string(threads)).c_str(),
                                     bm_grounded, side, threads, Isa::kAuto, true)
            ->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);
      }
    }
  }
}

void summary() {
  std::printf("\nSummary (n = %d side by side; GCUPS = 1e9 DP cells / s, wall clock)\n", g_n);
#ifndef GROUNDED_HAVE_PARASAIL
  std::printf("parasail not found at build time: no comparison\n");
#endif
  for (int side : {6, 10}) {
    const double full_cells = grounded::sequence::all_pairs_cells(som_like(Grid{side, side}, 2000, 20110501 + side));
    for (int threads : {1, 2}) {
      const Row* ours = nullptr;
      const Row* best = nullptr;
      for (const Row& r : rows()) {
        if (r.side != side || r.threads != threads) continue;
        if (r.name.rfind("grounded_", 0) == 0 && r.name.find("_full") == std::string::npos &&
            r.name == std::string("grounded_") +
                          grounded::sequence::isa_name(grounded::sequence::resolve_isa(Isa::kAuto))) {
          ours = &r;
        }
        if (r.name.rfind("parasail_", 0) == 0 && r.wrong == 0 && (best == nullptr || r.cpu_gcups > best->cpu_gcups)) {
          best = &r;
        }
      }
      if (ours == nullptr) continue;
      std::printf("%dx%d, %d thread(s): ours %.2f GCUPS wall (%.2f per thread), %.2f per CPU second, %ld out of bound\n",
                  side, side, threads, ours->gcups, ours->gcups / threads, ours->cpu_gcups, ours->wrong);
      if (best != nullptr) {
        std::printf("  parasail fastest correct: %s %.2f GCUPS wall, %.2f per CPU second; ours/parasail %.2fx wall, "
                    "%.2fx per CPU second\n",
                    best->name.c_str(), best->gcups, best->cpu_gcups, ours->gcups / best->gcups,
                    ours->cpu_gcups / best->cpu_gcups);
      }
      std::printf("  n=2000 (%.3g cells): %.1f s at this wall rate, %.1f CPU s at this per-core rate\n", full_cells,
                  full_cells / ours->gcups / 1e9, full_cells / ours->cpu_gcups / 1e9);
    }
    for (const Row& r : rows()) {
      if (r.side == side && r.name.rfind("parasail_", 0) == 0 && r.wrong > 0) {
        std::printf("  %dx%d %s, %d thread(s): %ld wrong scores -> not counted\n", side, side, r.name.c_str(),
                    r.threads, r.wrong);
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  for (int k = 1; k < argc; ++k) {
    if (std::strncmp(argv[k], "--n=", 4) == 0) {
      g_n = std::atoi(argv[k] + 4);
    } else if (std::strncmp(argv[k], "--full_n=", 9) == 0) {
      g_full_n = std::atoi(argv[k] + 9);
    } else {
      std::fprintf(stderr, "unknown flag %s (use --n=N, --full_n=N or Google Benchmark's)\n", argv[k]);
      return 2;
    }
  }
  if (g_n < 2) {
    std::fprintf(stderr, "--n must be at least 2\n");
    return 2;
  }
  register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  summary();
  return 0;
}
