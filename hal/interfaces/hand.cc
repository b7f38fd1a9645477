#include "hal/interfaces/hand.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace grounded::hal {

Hand::Hand(double max_force_n) : max_force_n_(max_force_n) {
  if (!std::isfinite(max_force_n) || max_force_n <= 0)
    throw std::invalid_argument("Hand: max_force_n " + std::to_string(max_force_n) + " must be > 0");
}

void Hand::grasp(double force_limit_n) {
  if (!std::isfinite(force_limit_n) || force_limit_n <= 0 || force_limit_n > max_force_n_)
    throw std::invalid_argument("Hand::grasp: force limit " + std::to_string(force_limit_n) + " N outside (0, " +
                                std::to_string(max_force_n_) + "]");
  do_grasp(force_limit_n);
}

}  // namespace grounded::hal
