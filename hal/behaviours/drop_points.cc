#include "hal/behaviours/drop_points.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace grounded::hal {

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

DropPointDistribution DropPointDistribution::ch4() { return {Kind::Uniform, 0.20, 0.0}; }
DropPointDistribution DropPointDistribution::ch6() { return {Kind::Uniform, 0.05, 0.0}; }

DropPointDistribution DropPointDistribution::ch5(double object_width_m, double sd_per_width) {
  if (!std::isfinite(object_width_m) || object_width_m <= 0)
    throw std::invalid_argument("DropPointDistribution::ch5: object_width_m " + std::to_string(object_width_m) + " must be > 0");
  if (!std::isfinite(sd_per_width) || sd_per_width < 0)
    throw std::invalid_argument("DropPointDistribution::ch5: sd_per_width " + std::to_string(sd_per_width) + " must be >= 0");
  return {Kind::Gaussian, 0.0, sd_per_width * object_width_m};
}

Eigen::Vector2d DropPointDistribution::sample(std::mt19937_64& rng) const {
  if (kind == Kind::Uniform) {
    if (!std::isfinite(half_extent_m) || half_extent_m < 0)
      throw std::invalid_argument("DropPointDistribution: half_extent_m " + std::to_string(half_extent_m) + " must be >= 0");
    const double x = (2 * uniform01(rng) - 1) * half_extent_m;
    const double y = (2 * uniform01(rng) - 1) * half_extent_m;
    return {x, y};
  }
  if (!std::isfinite(sd_m) || sd_m < 0)
    throw std::invalid_argument("DropPointDistribution: sd_m " + std::to_string(sd_m) + " must be >= 0");
  // Box-Muller: u1 in (0, 1] so the log is finite.
  const double u1 = 1.0 - uniform01(rng), u2 = uniform01(rng);
  const double r = std::sqrt(-2.0 * std::log(u1)) * sd_m;
  return {r * std::cos(2 * M_PI * u2), r * std::sin(2 * M_PI * u2)};
}

}  // namespace grounded::hal
