// What the sound synthesiser needs from the physics, per contact per step (issue 5, "Sensors").
//
// Shared interface between the physics world (sim/world emits one ContactEvent per touching
// body pair per step) and the microphone model (sim/sound). Plain data only: no ODE.
// Units: seconds (simulated time), metres, N*s, Hz.
#pragma once

#include <Eigen/Core>

namespace grounded::sim {

// Modal parameters of one material (van den Doel et al. 2001), read from the materials file.
//   f0_hz   lowest mode frequency of a body of reference size 0.1 m; a body of size s has its
//           lowest mode at f0_hz * 0.1 / s (larger bodies ring lower)
//   damping decay rate in 1/s (amplitude ~ exp(-damping * t)) of a mode at f0_hz, i.e. of the
//           lowest mode of a reference-size body; a mode at f decays at damping * f / f0_hz
//           (constant loss factor eta = damping / (pi f0_hz)), so higher modes die sooner.
//           Metal ~ 2-20, ceramic ~ 20-50, plastic ~ 30-100, wicker ~ 250-400, foam ~ 400-900.
//   gain    loudness scale (dimensionless, ~0.1-1)
//   modes   number of modes to synthesise (0 = silent .. 64)
// graphs/materials.yaml ships the values of the thesis's materials.
struct SoundMaterial {
  double f0_hz;
  double damping;
  double gain;
  int modes;
};

struct ContactEvent {
  double time_s = 0;          // simulated time of the impulse onset (may fall inside a step)
  double normal_impulse = 0;  // N*s delivered during the step
  double sliding_speed = 0;   // m/s relative tangential speed (drives scraping/rolling noise)
  Eigen::Vector3d position_world{0, 0, 0};
  int body_a = -1, body_b = -1;  // -1 = static geometry (table)
  SoundMaterial material_a{}, material_b{};
  double size_a_m = 0, size_b_m = 0;  // characteristic size: larger bodies ring lower
};

}  // namespace grounded::sim
