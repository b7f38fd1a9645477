// Where the hand goes above the object before the block is dropped (issue 6; thesis ch. 4, 5, 6):
//   ch4: uniform over a 40 cm x 40 cm square centred on the object ("Drop positions were uniformly
//        selected from a 40cm x 40cm area relative to the center of the object");
//   ch5: 2-D Gaussian centred above the object, s.d. linearly proportional to the object's width
//        ("empirically set", so that ~70 % of drops into containers land inside);
//   ch6: uniform over a 10 cm x 10 cm square.
// Departure (ch5): the thesis's width is in pixels; here it is in metres (a width the caller
// measured, e.g. from the depth crop, or the experimenter's knowledge), and the constant of
// proportionality is ours, tuned on the sim (tests/hal: the measured inside rate).
//
// Determinism: offsets are drawn from the std::mt19937_64 passed in with our own uniform and
// Box-Muller transforms (no std:: distributions, whose output is implementation-defined).
#pragma once
#include <Eigen/Core>
#include <random>

namespace grounded::hal {

struct DropPointDistribution {
  enum class Kind { Uniform, Gaussian };
  Kind kind = Kind::Uniform;
  double half_extent_m = 0.20;  // Uniform: offsets in [-h, h] x [-h, h]
  double sd_m = 0.0;            // Gaussian: isotropic s.d. of x and y

  static DropPointDistribution ch4();  // uniform 40 x 40 cm
  // sd = sd_per_width * width_m; 0.25 gives ~70 % inside the ch5 containers in the sim.
  static DropPointDistribution ch5(double object_width_m, double sd_per_width = 0.25);
  static DropPointDistribution ch6();  // uniform 10 x 10 cm

  // An offset (x, y) from the object's centre, metres. Throws std::invalid_argument on a
  // negative or non-finite half_extent_m / sd_m.
  Eigen::Vector2d sample(std::mt19937_64& rng) const;
};

// A double uniform in [0, 1) from the top 53 bits of one draw (portable, bit-exact).
double uniform01(std::mt19937_64& rng);

}  // namespace grounded::hal
