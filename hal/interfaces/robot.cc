#include "hal/interfaces/robot.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace grounded::hal {

void Robot::wait(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0)
    throw std::invalid_argument("Robot::wait: seconds " + std::to_string(seconds) + " must be finite and >= 0");
  advance_ns(std::llround(seconds * 1e9));
}

bool Robot::wait_until_arrived(double timeout_s, double tolerance) {
  if (!std::isfinite(timeout_s) || timeout_s < 0)
    throw std::invalid_argument("Robot::wait_until_arrived: timeout_s " + std::to_string(timeout_s) + " must be >= 0");
  const std::int64_t end = now_ns() + std::llround(timeout_s * 1e9);
  while (!arm().at_target(tolerance)) {
    if (now_ns() >= end) return false;
    advance_ns(tick_ns());
  }
  return true;
}

}  // namespace grounded::hal
