// WAV reading with libsndfile.
//
// read_wav() accepts only uncompressed integer PCM (8, 16, 24 or 32 bit) in a
// RIFF/WAVE container, because the thesis records 44.1 kHz 16-bit mono PCM
// (SPEC R0/R5) and a float or compressed file is almost always a wrong input.
// It rejects a truncated file (a data chunk that declares more bytes than the
// file holds, or fewer frames decoded than declared) instead of silently
// returning a shorter signal, which would shift every spectrogram column.
//
// Errors: std::invalid_argument whose message names the path and the reason.
// Thread-safety: read_wav is re-entrant (libsndfile handles are local).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace grounded::audio {

struct WavAudio {
  int sample_rate = 0;          // Hz, as stored in the file
  int channels = 0;             // >= 1
  int bits_per_sample = 0;      // PCM sample width in the file: 8, 16, 24 or 32
  std::vector<float> samples;   // interleaved frames, scaled to [-1, 1)

  std::int64_t frames() const { return channels ? std::int64_t(samples.size()) / channels : 0; }
  // The channel average, one value per frame (a copy when already mono).
  std::vector<float> mono() const;
};

WavAudio read_wav(const std::string& path);

}  // namespace grounded::audio
