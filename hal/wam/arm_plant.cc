#include "hal/wam/arm_plant.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace grounded::hal::wam {

RigidArmPlant::RigidArmPlant(RigidArmPlantOptions options)
    : options_(std::move(options)), dynamics_(options_.dynamics), q_(options_.q0), dq_(Vector7d::Zero()) {
  if (!options_.friction.allFinite() || (options_.friction.array() < 0).any())
    throw std::invalid_argument("RigidArmPlantOptions: friction must be >= 0");
  if (!(options_.max_substep_s > 0 && options_.max_substep_s <= 0.002))
    throw std::invalid_argument("RigidArmPlantOptions: max_substep_s must be in (0, 0.002]");
  const Vector7d& lo = sim::WamModel::lower_limits();
  const Vector7d& hi = sim::WamModel::upper_limits();
  for (int i = 0; i < 7; ++i)
    if (!std::isfinite(q_[i]) || q_[i] < lo[i] || q_[i] > hi[i])
      throw std::invalid_argument("RigidArmPlantOptions: q0 joint " + std::to_string(i + 1) + " outside its limits");
}

void RigidArmPlant::step(const Vector7d& tau, bool braked, double dt) {
  if (!(dt >= 0) || !std::isfinite(dt)) throw std::invalid_argument("RigidArmPlant::step: dt must be >= 0");
  if (braked) {
    dq_.setZero();
    return;
  }
  const int n = std::max(1, static_cast<int>(std::ceil(dt / options_.max_substep_s - 1e-9)));
  const double h = dt / n;
  const Vector7d& lo = sim::WamModel::lower_limits();
  const Vector7d& hi = sim::WamModel::upper_limits();
  for (int s = 0; s < n; ++s) {
    // Semi-implicit Euler; the viscous friction is integrated implicitly per joint (it is stiff
    // for the light wrist joints).
    const Matrix7d m = dynamics_.mass_matrix(q_);
    const Vector7d bias = dynamics_.inverse_dynamics(q_, dq_, Vector7d::Zero(), true);
    const Vector7d ddq = m.ldlt().solve(tau - bias);
    for (int i = 0; i < 7; ++i) dq_[i] = (dq_[i] + h * ddq[i]) / (1.0 + h * options_.friction[i] / m(i, i));
    q_ += h * dq_;
    for (int i = 0; i < 7; ++i) {  // hard stops: inelastic
      if (q_[i] < lo[i]) q_[i] = lo[i], dq_[i] = std::max(0.0, dq_[i]);
      if (q_[i] > hi[i]) q_[i] = hi[i], dq_[i] = std::min(0.0, dq_[i]);
    }
  }
}

}  // namespace grounded::hal::wam
