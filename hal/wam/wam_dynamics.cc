#include "hal/wam/wam_dynamics.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace grounded::hal::wam {

namespace {
Eigen::Matrix3d skew_free_inertia(const Eigen::Vector3d& principal) { return principal.asDiagonal(); }
// Inertia about a point displaced by d from the COM (parallel axis theorem).
Eigen::Matrix3d shifted(const Eigen::Matrix3d& i_com, double m, const Eigen::Vector3d& d) {
  return i_com + m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}
}  // namespace

WamDynamics::WamDynamics(WamDynamicsOptions o) : options_(std::move(o)) {
  const Payload& p = options_.payload;
  if (!std::isfinite(p.mass) || p.mass < 0) throw std::invalid_argument("WamDynamicsOptions: payload.mass must be >= 0");
  if (!p.inertia.allFinite() || (p.inertia.array() < 0).any() || !p.com_in_7.allFinite())
    throw std::invalid_argument("WamDynamicsOptions: payload.inertia must be >= 0 and payload.com_in_7 finite");
  if (!options_.armature.allFinite() || (options_.armature.array() < 0).any())
    throw std::invalid_argument("WamDynamicsOptions: armature must be >= 0");
  if (!options_.gravity_in_base.allFinite()) throw std::invalid_argument("WamDynamicsOptions: gravity_in_base must be finite");
  for (int i = 0; i < 7; ++i) {
    mass_[i] = sim::WamModel::link_mass()[i];
    com_[i] = sim::WamModel::link_com()[i];
    inertia_[i] = skew_free_inertia(sim::WamModel::link_inertia()[i]);
  }
  // Merge the payload into link 7: combined mass, COM, and inertia about the combined COM.
  const double m7 = mass_[6], m = m7 + p.mass;
  if (m > 0 && p.mass > 0) {
    const Eigen::Vector3d c = (m7 * com_[6] + p.mass * p.com_in_7) / m;
    inertia_[6] = shifted(inertia_[6], m7, com_[6] - c) + shifted(skew_free_inertia(p.inertia), p.mass, p.com_in_7 - c);
    com_[6] = c;
    mass_[6] = m;
  }
}

Vector7d WamDynamics::inverse_dynamics(const Vector7d& q, const Vector7d& dq, const Vector7d& ddq,
                                       bool with_gravity) const {
  const auto frames = sim::WamModel::forward(q);
  std::array<Eigen::Vector3d, 7> w, wd, ac, c;
  Eigen::Vector3d w_prev = Eigen::Vector3d::Zero(), wd_prev = Eigen::Vector3d::Zero();
  // A base accelerating at -g stands in for gravity on every link.
  Eigen::Vector3d a_prev = with_gravity ? Eigen::Vector3d(-options_.gravity_in_base) : Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, 7> F, N;
  for (int i = 0; i < 7; ++i) {
    const Eigen::Vector3d z = frames[i].rotation().col(2);  // joint i+1 turns about z of frame i
    const Eigen::Vector3d o_prev = frames[i].translation(), o = frames[i + 1].translation();
    w[i] = w_prev + z * dq[i];
    wd[i] = wd_prev + z * ddq[i] + w_prev.cross(z * dq[i]);
    const Eigen::Vector3d r = o - o_prev;
    const Eigen::Vector3d a = a_prev + wd[i].cross(r) + w[i].cross(w[i].cross(r));
    const Eigen::Matrix3d R = frames[i + 1].rotation();
    c[i] = frames[i + 1] * com_[i];
    const Eigen::Vector3d rc = c[i] - o;
    ac[i] = a + wd[i].cross(rc) + w[i].cross(w[i].cross(rc));
    const Eigen::Matrix3d I = R * inertia_[i] * R.transpose();
    F[i] = mass_[i] * ac[i];
    N[i] = I * wd[i] + w[i].cross(I * w[i]);
    w_prev = w[i], wd_prev = wd[i], a_prev = a;
  }
  Vector7d tau;
  Eigen::Vector3d f_next = Eigen::Vector3d::Zero(), n_next = Eigen::Vector3d::Zero();
  for (int i = 6; i >= 0; --i) {
    const Eigen::Vector3d o_prev = frames[i].translation(), o = frames[i + 1].translation();
    // Force and moment about o_prev that link i's parent exerts on it.
    const Eigen::Vector3d fi = F[i] + f_next;
    const Eigen::Vector3d ni = N[i] + n_next + (c[i] - o_prev).cross(F[i]) + (o - o_prev).cross(f_next);
    tau[i] = ni.dot(frames[i].rotation().col(2)) + options_.armature[i] * ddq[i];
    f_next = fi, n_next = ni;
  }
  return tau;
}

Vector7d WamDynamics::gravity_torques(const Vector7d& q) const {
  return inverse_dynamics(q, Vector7d::Zero(), Vector7d::Zero(), true);
}

Matrix7d WamDynamics::mass_matrix(const Vector7d& q) const {
  Matrix7d m;
  for (int j = 0; j < 7; ++j) m.col(j) = inverse_dynamics(q, Vector7d::Zero(), Vector7d::Unit(j), false);
  return 0.5 * (m + m.transpose());
}

Vector7d WamDynamics::forward_dynamics(const Vector7d& q, const Vector7d& dq, const Vector7d& tau) const {
  const Vector7d h = inverse_dynamics(q, dq, Vector7d::Zero(), true);
  return mass_matrix(q).ldlt().solve(tau - h);
}

Transmission Transmission::wam7() {
  Transmission t;
  t.j2mp.setZero();
  t.j2mp(0, 0) = -42.0;
  t.j2mp(1, 1) = 28.25, t.j2mp(1, 2) = -16.8155;
  t.j2mp(2, 1) = -28.25, t.j2mp(2, 2) = -16.8155;
  t.j2mp(3, 3) = -18.0;
  t.j2mp(4, 4) = 9.7, t.j2mp(4, 5) = -9.7;
  t.j2mp(5, 4) = 9.7, t.j2mp(5, 5) = 9.7;
  t.j2mp(6, 6) = -14.93;
  t.cts = Vector7d::Constant(4096);
  t.ipnm << 2700, 2562, 2562, 2700, 4961, 4961, 4961;
  t.validate();
  return t;
}

void Transmission::validate() {
  Eigen::FullPivLU<Matrix7d> lu(j2mp);
  if (!j2mp.allFinite() || !lu.isInvertible()) throw std::invalid_argument("Transmission: j2mp is singular");
  if ((cts.array() <= 0).any() || (ipnm.array() <= 0).any())
    throw std::invalid_argument("Transmission: cts and ipnm must be > 0");
  m2jp = lu.inverse();
}

Vector7d Transmission::motor_counts(const Vector7d& q) const {
  return (j2mp * q).cwiseProduct(cts) / (2 * std::numbers::pi);
}
Vector7d Transmission::joints_from_counts(const Vector7d& counts) const {
  return m2jp * (counts.cwiseQuotient(cts) * (2 * std::numbers::pi));
}
Vector7d Transmission::puck_torques(const Vector7d& tau) const { return ipnm.cwiseProduct(m2jp.transpose() * tau); }
Vector7d Transmission::joint_torques(const Vector7d& puck) const { return j2mp.transpose() * puck.cwiseQuotient(ipnm); }

}  // namespace grounded::hal::wam
