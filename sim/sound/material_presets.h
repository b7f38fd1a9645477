// Suggested modal sound parameters for the materials of the thesis's objects (plastic, metal,
// wicker, foam, terracotta, ceramic, rubber) and the wooden table.
//
// Estimates, not measurements: loss factors eta from the vibration literature quoted in
// reference/sim-and-wam.md section 4 (steel ~0.006, ceramic ~0.04, wood ~0.1, rubber ~1; plastic
// buckets 0.03-0.1, wicker 0.1-0.3, foam 0.3-1), damping = pi * f0_hz * eta. Fit them to
// recordings (Ren et al. 2013) when real data is at hand.
#pragma once

#include <string_view>

#include "sim/sound/contact_event.h"

namespace grounded::sim {

// Parameters for `material` ("metal", "plastic", "wicker", "foam" (also "styrofoam"),
// "terracotta", "ceramic", "rubber", "wood"). Throws std::invalid_argument naming the unknown
// material and listing the known ones.
SoundMaterial sound_preset(std::string_view material);

}  // namespace grounded::sim
