#include "sim/sound/modal_model.h"

#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <string>

#include "sim/render/counter_rng.h"

namespace grounded::sim {
namespace {

constexpr double kReferenceSize = 0.1;
constexpr int kMaxModes = 64;

std::uint64_t bits_of(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

}  // namespace

void validate_material(const SoundMaterial& m, const char* field) {
  const std::string f = field;
  if (m.modes < 0 || m.modes > kMaxModes)
    throw std::invalid_argument(f + ".modes: must be in 0.." + std::to_string(kMaxModes) + ", got " +
                                std::to_string(m.modes));
  if (m.modes == 0) return;  // silent: other fields unused
  if (!(std::isfinite(m.f0_hz) && m.f0_hz > 0)) throw std::invalid_argument(f + ".f0_hz: must be > 0");
  if (!(std::isfinite(m.damping) && m.damping >= 0)) throw std::invalid_argument(f + ".damping: must be >= 0");
  if (!(std::isfinite(m.gain) && m.gain >= 0)) throw std::invalid_argument(f + ".gain: must be >= 0");
}

std::vector<Mode> body_modes(const SoundMaterial& m, double size_m, const Eigen::Vector3d& contact, double max_hz) {
  validate_material(m, "material");
  if (!(std::isfinite(size_m) && size_m >= 0)) throw std::invalid_argument("size_m: must be >= 0");
  std::vector<Mode> modes;
  if (m.modes == 0 || m.gain == 0) return modes;
  const double size = size_m > 0 ? size_m : kReferenceSize;
  const double f1 = m.f0_hz * kReferenceSize / size;
  const std::uint64_t timbre = mix64(bits_of(m.f0_hz) ^ mix64(bits_of(m.damping)) ^ static_cast<std::uint64_t>(m.modes));
  // Where on the body it was struck: a phase per mode from the contact position (continuous, so
  // nearby contacts sound alike).
  const double place = 37.0 * contact.x() + 53.0 * contact.y() + 71.0 * contact.z();
  double total = 0;
  for (int n = 0; n < m.modes; ++n) {
    const double jitter = n == 0 ? 0.0 : 0.07 * (2 * unit_double(mix64(timbre ^ static_cast<std::uint64_t>(n))) - 1);
    const double ratio = (1 + 0.62 * std::pow(n, 1.25)) * (1 + jitter);
    const double f = f1 * ratio;
    if (f >= max_hz) continue;
    const double phase = 2 * std::numbers::pi * unit_double(mix64(timbre + 0x51ed27 + static_cast<std::uint64_t>(n)));
    const double shape = 0.6 + 0.4 * std::fabs(std::sin((n + 1) * place + phase));
    const double gain = shape / std::pow(n + 1, 0.6);
    modes.push_back({f, m.damping * f / m.f0_hz, gain});
    total += gain;
  }
  for (Mode& mode : modes) mode.gain *= m.gain / total;
  return modes;
}

double contact_time_s(const SoundMaterial& m) { return 1e-4 + 2.5e-6 * (m.modes > 0 ? m.damping : 0.0); }

double contact_pulse_gain(double f, double tau) {
  const double x = f * tau;
  if (x < 1e-9) return 1.0;
  if (std::fabs(x - 1) < 1e-6) return 0.5;
  const double sinc = std::sin(std::numbers::pi * x) / (std::numbers::pi * x);
  return std::fabs(sinc / (1 - x * x));
}

}  // namespace grounded::sim
