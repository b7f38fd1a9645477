// Background noise of the lab as the head microphone hears it (thesis chapter 3: 44.1 kHz, 16 bit):
// fans and air conditioning (white noise through two one-pole low-passes), mains hum (60 Hz and
// two harmonics; the robot was in the USA), and a faint broadband hiss (microphone and
// pre-amplifier self-noise). Levels are RMS in dB relative to full scale (1.0).
//
// Deterministic: sample n of a RoomNoise depends only on (options, seed, n), however the samples
// are requested in blocks.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "sim/render/counter_rng.h"

namespace grounded::sim {

struct RoomNoiseOptions {
  bool enabled = true;
  double fan_dbfs = -54;      // RMS of the low-passed fan/air-conditioning noise
  double fan_cutoff_hz = 350;  // corner of each of the two one-pole low-passes
  double hum_dbfs = -62;      // RMS of the hum (fundamental; harmonics at -6 and -12 dB from it)
  double hum_hz = 60;         // mains frequency: integer Hz
  double hiss_dbfs = -74;     // RMS of the white self-noise
};

class RoomNoise {
 public:
  // Throws std::invalid_argument for a non-integer sample rate or hum frequency, or levels
  // above 0 dBFS.
  RoomNoise(const RoomNoiseOptions& options, double sample_rate_hz, std::uint64_t seed);
  // Adds the next out.size() samples of room noise to `out` (continuing from the last call).
  void add_to(std::span<double> out);
  // Expected total RMS (full scale 1.0) of the noise, from the options.
  double expected_rms() const;

 private:
  RoomNoiseOptions options_;
  std::int64_t rate_, sample_ = 0;
  SplitMix64 fan_rng_, hiss_rng_;
  double lp1_ = 0, lp2_ = 0, alpha_ = 0, fan_scale_ = 0, hiss_scale_ = 0;
  std::vector<double> hum_;  // one second of hum (whole Hz: it repeats every second exactly)
};

}  // namespace grounded::sim
