// Modal model of one sounding body (van den Doel & Pai 1998, "The sounds of physical shapes";
// van den Doel, Kry, Pai 2001, "FoleyAutomatic"): an impulse J at time t0 makes it ring as
//   y(t) = sum_n a_n exp(-d_n (t - t0)) sin(2 pi f_n (t - t0)),   t >= t0.
//
// Where this departs from the papers (we have no measured or FEM modes of each object):
//   - frequencies f_n = f1 * r_n with f1 = f0_hz * 0.1 / size and an inharmonic ratio series
//     r_n = 1 + 0.62 (n - 1)^1.25, each jittered by up to +-7 % from a hash of the material, so
//     that a material always has the same timbre and different materials differ;
//   - decay rates d_n = damping * f_n / f0_hz (a constant loss factor, see contact_event.h);
//   - gains a_n from a 1/n^0.6 roll-off times a position-dependent factor standing in for the
//     mode shape at the contact point (0.6 .. 1.0, from the contact position), normalised so that
//     sum_n a_n = 1 before the contact-pulse filter;
//   - the contact force is a raised-cosine pulse of duration tau_c (softer materials: longer),
//     whose spectrum |P(f)| = |sinc(f tau_c) / (1 - (f tau_c)^2)| scales each mode (the papers'
//     "hardness" low-pass; reference/sim-and-wam.md section 4).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "sim/sound/contact_event.h"

namespace grounded::sim {

struct Mode {
  double frequency_hz;
  double decay_per_s;  // d_n: amplitude ~ exp(-d_n t)
  double gain;         // a_n before the contact pulse and the impulse scale
};

// The modes of a body of `material` and characteristic size `size_m` (0 = the 0.1 m reference),
// excited at `contact_world` (only the gains depend on it), keeping modes below max_hz.
// Throws std::invalid_argument for f0_hz <= 0 (with modes > 0), negative damping or gain,
// modes outside 0..64, or a negative size.
std::vector<Mode> body_modes(const SoundMaterial& material, double size_m, const Eigen::Vector3d& contact_world,
                             double max_hz);

// Contact duration tau_c (s) of a material: 0.1 ms + 2.5 us per unit of damping (metal ~0.14 ms,
// plastic ~0.4 ms, wicker ~1.1 ms, foam/rubber 2-2.5 ms; reference/sim-and-wam.md: "0.1-1 ms
// hard, several ms soft"). A contact lasts as long as its softer partner's.
double contact_time_s(const SoundMaterial& material);

// |P(f)| / P(0) of a raised-cosine force pulse of duration tau (1 at f = 0, 0.5 at f = 1 / tau).
double contact_pulse_gain(double frequency_hz, double tau_s);

// Throws std::invalid_argument naming `field` when the material is not usable.
void validate_material(const SoundMaterial& material, const char* field);

}  // namespace grounded::sim
