// What the sound synthesiser needs from the physics, per contact per step (issue 5, "Sensors").
//
// Shared interface between the physics world (sim/world emits one ContactEvent per touching
// body pair per step) and the microphone model (sim/sound). Plain data only: no ODE.
// Units: seconds (simulated time), metres, N*s, Hz.
#pragma once

#include <Eigen/Core>

namespace grounded::sim {

// Modal parameters of one material (van den Doel et al. 2001), read from the materials file.
//   f0_hz   lowest mode frequency for a body of reference size 0.1 m (scaled by 0.1 / size)
//   damping decay rate of the lowest mode in 1/s (amplitude ~ exp(-damping * t)); higher modes
//           decay faster. Metal ~ 2-10, plastic ~ 30-80, wicker/cloth ~ 150-400.
//   gain    loudness scale (dimensionless, ~0.1-1)
//   modes   number of modes to synthesise (1..64)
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
