// Time per inverse-kinematics solve of the WAM's grasp point: hal::kinematics::ChainKinematics
// (Orocos KDL: LMA, clamped NR_JL, restarts; see chain_kinematics.h) against sim::solve_ik (damped
// least squares with clamping, 300 iterations, 0.1 mm / 1 mrad), which both HAL bindings used.
//   bench_kinematics --benchmark_filter=Behaviour   the behaviours' targets (grasp block, drop points,
//                                                   grasp object, move right, push), each seeded by
//                                                   the previous solution, from the ready pose
//   bench_kinematics --benchmark_filter=NearSeed    random poses inside the limits, seed within 0.3 rad
//   bench_kinematics --benchmark_filter=FromReady   random poses inside the limits, seed = ready pose
//   bench_kinematics --benchmark_filter=Unreachable a pose only an out-of-limit elbow reaches (every
//                                                   stage runs) and one 2 m out (the reach bound)
//   bench_kinematics --benchmark_filter=Forward     forward kinematics, KDL vs sim::WamModel
// Counters: reached = fraction solved within the bindings' 5 mm / 0.05 rad, inside the limits;
// pos_err = mean position error of those (m).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "hal/kinematics/wam_kinematics.h"
#include "sim/robot/wam_model.h"

namespace grounded::hal::kinematics {
namespace {

using sim::Vector7d;
using sim::WamModel;

const Eigen::Isometry3d kTool(Eigen::Translation3d(0, 0, 0.12));
const Eigen::Isometry3d kWorldFromBase(Eigen::Translation3d(0.0, -0.22, 0.40));

struct Problem {
  Vector7d seed;
  Eigen::Isometry3d target;
};

double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

Eigen::Isometry3d palm_down_base(double x, double y, double z, double yaw) {
  const Eigen::Vector3d fingers(std::cos(yaw), std::sin(yaw), 0), down(0, 0, -1);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = fingers.cross(down);
  t.linear().col(1) = fingers;
  t.linear().col(2) = down;
  t.translation() = Eigen::Vector3d(x, y, z);
  return kWorldFromBase.inverse() * t;
}

std::vector<Eigen::Isometry3d> behaviour_targets() {
  return {palm_down_base(0.45, -0.35, 0.25, M_PI / 2),  palm_down_base(0.45, -0.35, 0.085, M_PI / 2),
          palm_down_base(0.45, -0.35, 0.30, M_PI / 2),  palm_down_base(0.75, 0.10, 0.42, M_PI / 2),
          palm_down_base(0.35, -0.30, 0.42, M_PI / 2),  palm_down_base(0.55, -0.10, 0.42, M_PI / 2),
          palm_down_base(0.55, -0.215, 0.40, -M_PI / 2), palm_down_base(0.55, -0.215, 0.25, -M_PI / 2),
          palm_down_base(0.55, -0.415, 0.40, -M_PI / 2), palm_down_base(0.75, -0.10, 0.35, M_PI / 2),
          palm_down_base(0.75, -0.10, 0.10, M_PI / 2),  palm_down_base(0.62, -0.10, 0.10, M_PI / 2),
          palm_down_base(0.55, 0.10, 0.35, 0),          palm_down_base(0.55, -0.03, 0.10, 0)};
}

std::vector<Problem> random_problems(double spread, bool from_ready) {
  std::mt19937_64 rng(41);
  std::vector<Problem> p;
  for (int k = 0; k < 200; ++k) {
    Vector7d q;
    for (int i = 0; i < 7; ++i)
      q[i] = WamModel::lower_limits()[i] + (WamModel::upper_limits()[i] - WamModel::lower_limits()[i]) * unit(rng);
    Vector7d seed = WamModel::ready_pose();
    if (!from_ready) {
      for (int i = 0; i < 7; ++i) seed[i] = q[i] + spread * (2 * unit(rng) - 1);
      seed = WamModel::clamp(seed);
    }
    p.push_back({seed, WamModel::forward(q)[7] * kTool});
  }
  return p;
}

std::vector<Problem> unreachable_problems() {
  Vector7d folded = WamModel::ready_pose();
  folded[3] = 3.4;  // J4 past its 3.1 rad limit (kinematics_test: no in-limit elbow gets the wrist there)
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(2.0, 0, 0);
  return {{WamModel::ready_pose(), WamModel::forward(folded)[7] * kTool}, {WamModel::ready_pose(), far}};
}

struct Outcome {
  Vector7d q;
  bool reached;
  double position_error;
};

Outcome solve_kdl(const ChainKinematics& kin, const Problem& p) {
  const IkSolution s = kin.inverse(p.target, p.seed);
  return {s.q, s.reached, s.position_error};
}

Outcome solve_dls(const Problem& p) {
  const sim::IkResult r = sim::solve_ik(p.seed, p.target, kTool);
  // The bindings' old test: within 5 mm and 0.05 rad (solve_ik clamps, so always inside the limits).
  return {r.q, r.position_error <= 0.005 && r.orientation_error <= 0.05, r.position_error};
}

template <class Solve>
void run(benchmark::State& state, std::vector<Problem> problems, bool chain_seeds, Solve solve) {
  if (chain_seeds) {  // each target seeded by the previous solution, as a behaviour's moves are
    Vector7d q = WamModel::ready_pose();
    for (Problem& p : problems) {
      p.seed = q;
      q = solve(p).q;
    }
  }
  std::size_t k = 0, solved = 0, reached = 0;
  double error = 0;
  for (auto _ : state) {
    const Outcome o = solve(problems[k]);
    benchmark::DoNotOptimize(o.q.data());
    ++solved;
    if (o.reached) {
      ++reached;
      error += o.position_error;
    }
    k = (k + 1) % problems.size();
  }
  state.counters["reached"] = static_cast<double>(reached) / static_cast<double>(solved);
  state.counters["pos_err"] = reached ? error / static_cast<double>(reached) : 0.0;
}

std::vector<Problem> behaviour_problems() {
  std::vector<Problem> p;
  for (const auto& t : behaviour_targets()) p.push_back({WamModel::ready_pose(), t});
  return p;
}

void BM_Kdl_Behaviour(benchmark::State& s) {
  const ChainKinematics kin = wam_kinematics(kTool);
  run(s, behaviour_problems(), true, [&](const Problem& p) { return solve_kdl(kin, p); });
}
void BM_Dls_Behaviour(benchmark::State& s) { run(s, behaviour_problems(), true, solve_dls); }
void BM_Kdl_NearSeed(benchmark::State& s) {
  const ChainKinematics kin = wam_kinematics(kTool);
  run(s, random_problems(0.3, false), false, [&](const Problem& p) { return solve_kdl(kin, p); });
}
void BM_Dls_NearSeed(benchmark::State& s) { run(s, random_problems(0.3, false), false, solve_dls); }
void BM_Kdl_FromReady(benchmark::State& s) {
  const ChainKinematics kin = wam_kinematics(kTool);
  run(s, random_problems(0, true), false, [&](const Problem& p) { return solve_kdl(kin, p); });
}
void BM_Dls_FromReady(benchmark::State& s) { run(s, random_problems(0, true), false, solve_dls); }
void BM_Kdl_Unreachable(benchmark::State& s) {
  const ChainKinematics kin = wam_kinematics(kTool);
  run(s, {unreachable_problems()[static_cast<std::size_t>(s.range(0))]}, false,
      [&](const Problem& p) { return solve_kdl(kin, p); });
}
void BM_Dls_Unreachable(benchmark::State& s) {
  run(s, {unreachable_problems()[static_cast<std::size_t>(s.range(0))]}, false, solve_dls);
}

void BM_Kdl_Forward(benchmark::State& state) {
  const ChainKinematics kin = wam_kinematics(kTool);
  const Eigen::VectorXd q = WamModel::ready_pose();
  for (auto _ : state) benchmark::DoNotOptimize(kin.forward(q).matrix().data());
}
void BM_WamModel_Forward(benchmark::State& state) {
  const Vector7d q = WamModel::ready_pose();
  for (auto _ : state) benchmark::DoNotOptimize((WamModel::forward(q)[7] * kTool).matrix().data());
}

BENCHMARK(BM_Kdl_Behaviour)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Dls_Behaviour)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Kdl_NearSeed)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Dls_NearSeed)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Kdl_FromReady)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Dls_FromReady)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Kdl_Unreachable)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);  // 0 folded elbow, 1 2 m out
BENCHMARK(BM_Dls_Unreachable)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Kdl_Forward);
BENCHMARK(BM_WamModel_Forward);

}  // namespace
}  // namespace grounded::hal::kinematics
