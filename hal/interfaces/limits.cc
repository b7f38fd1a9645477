#include "hal/interfaces/limits.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/robot/wam_model.h"

namespace grounded::hal {

JointLimits wam_limits() {
  JointLimits l;
  for (int i = 1; i <= 7; ++i) l.names.push_back("j" + std::to_string(i));
  l.lower = sim::WamModel::lower_limits();
  l.upper = sim::WamModel::upper_limits();
  l.max_velocity = Eigen::VectorXd::Constant(7, 3.0);
  l.max_torque = sim::WamModel::effort_limits();
  return l;
}

LimitChecker::LimitChecker(JointLimits limits) : limits_(std::move(limits)) {
  const auto n = limits_.lower.size();
  if (n == 0) throw std::invalid_argument("JointLimits: no joints");
  if (limits_.upper.size() != n || limits_.max_velocity.size() != n || limits_.max_torque.size() != n ||
      static_cast<Eigen::Index>(limits_.names.size()) != n)
    throw std::invalid_argument("JointLimits: lower, upper, max_velocity, max_torque and names must have the same size");
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(limits_.lower[i] <= limits_.upper[i]))
      throw std::invalid_argument("JointLimits: joint " + std::to_string(i + 1) + " lower > upper");
    if (!(limits_.max_velocity[i] > 0) || !(limits_.max_torque[i] > 0))
      throw std::invalid_argument("JointLimits: joint " + std::to_string(i + 1) + " max_velocity and max_torque must be > 0");
  }
}

void LimitChecker::check_size(const Eigen::VectorXd& v, const std::string& what) const {
  if (v.size() != limits_.dof())
    throw std::invalid_argument(what + ": " + std::to_string(v.size()) + " values for " +
                                std::to_string(limits_.dof()) + " joints");
}

namespace {
[[noreturn]] void refuse(const std::string& what, const JointLimits& l, Eigen::Index i, const char* quantity,
                         double value, const char* unit, double lo, double hi) {
  std::ostringstream s;
  s << what << ": joint " << (i + 1) << " (" << l.names[i] << ") " << quantity << " " << value << " " << unit
    << " outside [" << lo << ", " << hi << "]";
  throw std::invalid_argument(s.str());
}
}  // namespace

Eigen::Index LimitChecker::first_position_outside(const Eigen::VectorXd& q) const {
  for (Eigen::Index i = 0; i < q.size(); ++i)
    if (!std::isfinite(q[i]) || q[i] < limits_.lower[i] || q[i] > limits_.upper[i]) return i;
  return -1;
}

void LimitChecker::check_positions(const Eigen::VectorXd& q, const std::string& what) const {
  check_size(q, what);
  const Eigen::Index i = first_position_outside(q);
  if (i >= 0) refuse(what, limits_, i, "position", q[i], "rad", limits_.lower[i], limits_.upper[i]);
}

bool LimitChecker::within_positions(const Eigen::VectorXd& q) const {
  return q.size() == limits_.lower.size() && first_position_outside(q) < 0;
}

void LimitChecker::check_velocities(const Eigen::VectorXd& dq, const std::string& what) const {
  check_size(dq, what);
  for (Eigen::Index i = 0; i < dq.size(); ++i)
    if (!std::isfinite(dq[i]) || std::abs(dq[i]) > limits_.max_velocity[i])
      refuse(what, limits_, i, "velocity", dq[i], "rad/s", -limits_.max_velocity[i], limits_.max_velocity[i]);
}

void LimitChecker::check_torques(const Eigen::VectorXd& tau, const std::string& what) const {
  check_size(tau, what);
  for (Eigen::Index i = 0; i < tau.size(); ++i)
    if (!std::isfinite(tau[i]) || std::abs(tau[i]) > limits_.max_torque[i])
      refuse(what, limits_, i, "torque", tau[i], "N*m", -limits_.max_torque[i], limits_.max_torque[i]);
}

void LimitChecker::check_speed(double rad_per_s, const std::string& what) const {
  if (!std::isfinite(rad_per_s) || rad_per_s <= 0)
    throw std::invalid_argument(what + ": speed " + std::to_string(rad_per_s) + " rad/s must be > 0");
  for (Eigen::Index i = 0; i < limits_.max_velocity.size(); ++i)
    if (rad_per_s > limits_.max_velocity[i])
      refuse(what, limits_, i, "velocity", rad_per_s, "rad/s", -limits_.max_velocity[i], limits_.max_velocity[i]);
}

}  // namespace grounded::hal
