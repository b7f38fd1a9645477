// Writing the microphone signal as a WAV file (RIFF, 16-bit PCM, mono) so a person can listen to
// it (issue 5, "Done means"), and reading such a file back (tests, tools).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace grounded::sim {

// Throws std::invalid_argument for a sample rate outside 1..1e6 Hz, std::runtime_error when the
// file cannot be written (message names the path).
void write_wav_pcm16(const std::string& path, std::span<const std::int16_t> samples, int sample_rate_hz = 44100);

struct WavPcm16 {
  int sample_rate_hz = 0;
  std::vector<std::int16_t> samples;
};

// Reads a mono 16-bit PCM WAV as written above (skips unknown chunks). Throws std::runtime_error
// naming the path and the problem for anything else.
WavPcm16 read_wav_pcm16(const std::string& path);

}  // namespace grounded::sim
