#include "sim/robot/wam_model.h"

#include <Eigen/LU>
#include <cmath>
#include <numbers>

namespace grounded::sim {

using std::numbers::pi;

const std::array<DhRow, 7>& WamModel::dh() {
  static const std::array<DhRow, 7> rows{{{-pi / 2, 0, 0},
                                          {pi / 2, 0, 0},
                                          {-pi / 2, 0.045, 0.550},
                                          {pi / 2, -0.045, 0},
                                          {-pi / 2, 0, 0.300},
                                          {pi / 2, 0, 0},
                                          {0, 0, 0.0609}}};
  return rows;
}

const Vector7d& WamModel::lower_limits() {
  static const Vector7d v = (Vector7d() << -2.6, -2.0, -2.8, -0.9, -4.76, -1.6, -3.0).finished();
  return v;
}
const Vector7d& WamModel::upper_limits() {
  static const Vector7d v = (Vector7d() << 2.6, 2.0, 2.8, 3.1, 1.24, 1.6, 3.0).finished();
  return v;
}
const Vector7d& WamModel::effort_limits() {
  static const Vector7d v = (Vector7d() << 60, 60, 45, 30, 10, 10, 10).finished();
  return v;
}
const std::array<double, 7>& WamModel::link_mass() {
  static const std::array<double, 7> m{10.7677, 3.8749, 1.8023, 2.17266212, 0.35655692, 0.40915886, 0.07548270};
  return m;
}
const std::array<Eigen::Vector3d, 7>& WamModel::link_com() {
  static const std::array<Eigen::Vector3d, 7> c{
      Eigen::Vector3d(-4.43e-3, 121.89e-3, -0.66e-3), Eigen::Vector3d(-2.37e-3, 31.06e-3, 15.42e-3),
      Eigen::Vector3d(-38.26e-3, 207.51e-3, 0.03e-3), Eigen::Vector3d(0.00553408, 0.00006822, 0.11927695),
      Eigen::Vector3d(0.00005483, 0.02886286, 0.00148493), Eigen::Vector3d(-0.00005923, -0.01686123, 0.02419052),
      Eigen::Vector3d(0.00014836, 0.00007252, -0.00335185)};
  return c;
}
const std::array<Eigen::Vector3d, 7>& WamModel::link_inertia() {
  static const std::array<Eigen::Vector3d, 7> i{
      Eigen::Vector3d(0.13488, 0.11328, 0.09046),          Eigen::Vector3d(0.02141, 0.01378, 0.01559),
      Eigen::Vector3d(0.05911, 0.00325, 0.05927),          Eigen::Vector3d(0.01067491, 0.01058659, 0.00282036),
      Eigen::Vector3d(0.00037112, 0.00019434, 0.00038209), Eigen::Vector3d(0.00054889, 0.00023846, 0.00045133),
      Eigen::Vector3d(0.00003911, 0.00003877, 0.00007614)};
  return i;
}

Vector7d WamModel::ready_pose() { return (Vector7d() << 0.0, 0.6, 0.0, 1.9, 0.0, 0.65, 0.0).finished(); }

std::array<Eigen::Isometry3d, 8> WamModel::forward(const Vector7d& q) {
  std::array<Eigen::Isometry3d, 8> f;
  f[0] = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 7; ++i) {
    const DhRow& r = dh()[i];
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.rotate(Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ()));
    t.translate(Eigen::Vector3d(0, 0, r.d));
    t.translate(Eigen::Vector3d(r.a, 0, 0));
    t.rotate(Eigen::AngleAxisd(r.alpha, Eigen::Vector3d::UnitX()));
    f[i + 1] = f[i] * t;
  }
  return f;
}

Eigen::Matrix<double, 6, 7> WamModel::jacobian(const Vector7d& q, const Eigen::Vector3d& point_in_7) {
  const auto f = forward(q);
  const Eigen::Vector3d p = f[7] * point_in_7;
  Eigen::Matrix<double, 6, 7> j;
  for (int i = 0; i < 7; ++i) {
    const Eigen::Vector3d z = f[i].rotation().col(2);
    const Eigen::Vector3d o = f[i].translation();
    j.block<3, 1>(0, i) = z.cross(p - o);
    j.block<3, 1>(3, i) = z;
  }
  return j;
}

Vector7d WamModel::clamp(const Vector7d& q) { return q.cwiseMax(lower_limits()).cwiseMin(upper_limits()); }

IkResult solve_ik(const Vector7d& q0, const Eigen::Isometry3d& target, const Eigen::Isometry3d& frame7_from_tool,
                  const IkOptions& o) {
  IkResult r;
  r.q = WamModel::clamp(q0);
  for (int it = 0; it <= o.max_iterations; ++it) {
    const Eigen::Isometry3d tool = WamModel::forward(r.q)[7] * frame7_from_tool;
    const Eigen::Vector3d ep = target.translation() - tool.translation();
    const Eigen::AngleAxisd ea(target.rotation() * tool.rotation().transpose());
    const Eigen::Vector3d eo = ea.angle() * ea.axis();
    r.position_error = ep.norm();
    r.orientation_error = std::abs(ea.angle());
    if (r.position_error < o.position_tolerance && r.orientation_error < o.orientation_tolerance) {
      r.converged = true;
      break;
    }
    if (it == o.max_iterations) break;
    Eigen::Matrix<double, 6, 7> j = WamModel::jacobian(r.q, frame7_from_tool.translation());
    j.bottomRows<3>() *= o.orientation_weight;
    Eigen::Matrix<double, 6, 1> e;
    e << ep, o.orientation_weight * eo;
    const Eigen::Matrix<double, 6, 6> a = j * j.transpose() + o.lambda * o.lambda * Eigen::Matrix<double, 6, 6>::Identity();
    Vector7d dq = j.transpose() * a.partialPivLu().solve(e);
    const double step = dq.cwiseAbs().maxCoeff();
    if (step > 0.2) dq *= 0.2 / step;  // keep each iteration in the linear region
    r.q = WamModel::clamp(r.q + dq);
  }
  return r;
}

}  // namespace grounded::sim
