#include "sim/sound/room_noise.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace grounded::sim {
namespace {

double from_db(double db) { return std::pow(10.0, db / 20.0); }

std::int64_t whole(double v, const char* field) {
  if (!(std::isfinite(v) && v > 0 && v == std::floor(v) && v < 1e7))
    throw std::invalid_argument(std::string(field) + ": must be a positive whole number of Hz");
  return static_cast<std::int64_t>(v);
}

}  // namespace

RoomNoise::RoomNoise(const RoomNoiseOptions& o, double sample_rate_hz, std::uint64_t seed)
    : options_(o),
      rate_(whole(sample_rate_hz, "sample_rate_hz")),
      fan_rng_(stream_key(seed, 0x66616e, 0)),
      hiss_rng_(stream_key(seed, 0x68697373, 0)) {
  for (auto [v, name] : {std::pair{o.fan_dbfs, "room_noise.fan_dbfs"}, std::pair{o.hum_dbfs, "room_noise.hum_dbfs"},
                         std::pair{o.hiss_dbfs, "room_noise.hiss_dbfs"}})
    if (!(v <= 0)) throw std::invalid_argument(std::string(name) + ": must be <= 0 dBFS");
  if (!(o.fan_cutoff_hz > 0 && o.fan_cutoff_hz < 0.5 * sample_rate_hz))
    throw std::invalid_argument("room_noise.fan_cutoff_hz: must be in (0, sample_rate / 2)");
  alpha_ = 1 - std::exp(-2 * std::numbers::pi * o.fan_cutoff_hz / sample_rate_hz);
  // RMS of uniform [-1, 1) noise through the two low-passes, from the impulse response's energy.
  double y1 = 0, y2 = 0, energy = 0;
  for (int n = 0; n < 200000; ++n) {
    y1 += alpha_ * ((n == 0 ? 1.0 : 0.0) - y1);
    y2 += alpha_ * (y1 - y2);
    energy += y2 * y2;
  }
  const double uniform_rms = 1 / std::sqrt(3.0);
  fan_scale_ = from_db(o.fan_dbfs) / (uniform_rms * std::sqrt(energy));
  hiss_scale_ = from_db(o.hiss_dbfs) / uniform_rms;
  const std::int64_t hum_hz = whole(o.hum_hz, "room_noise.hum_hz");
  const double hum_amp = from_db(o.hum_dbfs) * std::sqrt(2.0);  // RMS of a sine = amplitude / sqrt 2
  hum_.resize(static_cast<std::size_t>(rate_));
  for (std::int64_t n = 0; n < rate_; ++n) {
    // Phase from the sample index modulo one second: exact and free of drift.
    const double phase = 2 * std::numbers::pi * static_cast<double>((hum_hz * n) % rate_) / static_cast<double>(rate_);
    hum_[static_cast<std::size_t>(n)] =
        hum_amp * (std::sin(phase) + 0.5 * std::sin(2 * phase + 0.7) + 0.25 * std::sin(3 * phase + 1.9));
  }
}

double RoomNoise::expected_rms() const {
  if (!options_.enabled) return 0;
  const double hum = from_db(options_.hum_dbfs);
  const double hum_total2 = hum * hum * (1 + 0.25 + 0.0625);
  return std::sqrt(std::pow(from_db(options_.fan_dbfs), 2) + hum_total2 + std::pow(from_db(options_.hiss_dbfs), 2));
}

void RoomNoise::add_to(std::span<double> out) {
  if (!options_.enabled) {
    sample_ += static_cast<std::int64_t>(out.size());
    return;
  }
  std::size_t at = static_cast<std::size_t>(sample_ % rate_);
  for (double& o : out) {
    lp1_ += alpha_ * (fan_rng_.uniform_pm1() - lp1_);
    lp2_ += alpha_ * (lp1_ - lp2_);
    o += fan_scale_ * lp2_ + hum_[at] + hiss_scale_ * hiss_rng_.uniform_pm1();
    if (++at == hum_.size()) at = 0;
  }
  sample_ += static_cast<std::int64_t>(out.size());
}

}  // namespace grounded::sim
