#include "sim/sound/material_presets.h"

#include <array>
#include <numbers>
#include <stdexcept>
#include <string>

namespace grounded::sim {
namespace {

struct Preset {
  std::string_view name;
  double f0_hz, eta, gain;
  int modes;
};

constexpr std::array<Preset, 9> kPresets{{
    {"metal", 900, 0.005, 1.0, 32},
    {"ceramic", 1500, 0.01, 0.8, 24},
    {"terracotta", 1200, 0.02, 0.7, 20},
    {"plastic", 700, 0.05, 0.6, 16},
    {"wood", 400, 0.08, 0.5, 12},
    {"wicker", 500, 0.25, 0.35, 12},
    {"rubber", 300, 1.0, 0.2, 6},
    {"foam", 400, 0.6, 0.1, 4},
    {"styrofoam", 400, 0.6, 0.1, 4},
}};

}  // namespace

SoundMaterial sound_preset(std::string_view material) {
  for (const Preset& p : kPresets)
    if (p.name == material) return {p.f0_hz, std::numbers::pi * p.f0_hz * p.eta, p.gain, p.modes};
  std::string known;
  for (const Preset& p : kPresets) known += (known.empty() ? "" : ", ") + std::string(p.name);
  throw std::invalid_argument("sound material '" + std::string(material) + "': unknown (known: " + known + ")");
}

}  // namespace grounded::sim
