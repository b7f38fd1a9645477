#include "nodes/audio/wav.h"

#include <sndfile.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>

namespace grounded::audio {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw std::invalid_argument("read_wav: '" + path + "': " + why);
}

std::uint32_t le32(const unsigned char* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
         std::uint32_t(p[3]) << 24;
}

// libsndfile quietly clamps a data chunk that runs past the end of the file
// (it only logs it), so walk the RIFF chunks ourselves to catch truncation.
void check_riff_not_truncated(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(0, std::ios::end);
  const std::int64_t size = in.tellg();
  in.seekg(0);
  unsigned char header[12];
  if (size < 12 || !in.read(reinterpret_cast<char*>(header), 12)) fail(path, "truncated: shorter than a RIFF header");
  if (std::string(reinterpret_cast<char*>(header), 4) != "RIFF" ||
      std::string(reinterpret_cast<char*>(header) + 8, 4) != "WAVE")
    fail(path, "not a RIFF/WAVE file");
  std::int64_t pos = 12;
  while (pos + 8 <= size) {
    unsigned char chunk[8];
    in.seekg(pos);
    if (!in.read(reinterpret_cast<char*>(chunk), 8)) break;
    const std::string id(reinterpret_cast<char*>(chunk), 4);
    const std::int64_t length = le32(chunk + 4);
    if (id == "data") {
      if (pos + 8 + length > size)
        fail(path, "truncated: data chunk declares " + std::to_string(length) + " bytes but only " +
                       std::to_string(size - pos - 8) + " are present");
      return;
    }
    pos += 8 + length + (length & 1);  // chunks are padded to even length
  }
  fail(path, "truncated: no complete data chunk");
}

struct SndfileCloser {
  void operator()(SNDFILE* f) const { sf_close(f); }
};

}  // namespace

std::vector<float> WavAudio::mono() const {
  if (channels <= 1) return samples;
  std::vector<float> out(static_cast<std::size_t>(frames()));
  for (std::size_t f = 0; f < out.size(); ++f) {
    float sum = 0.0f;
    for (int c = 0; c < channels; ++c) sum += samples[f * std::size_t(channels) + std::size_t(c)];
    out[f] = sum / float(channels);
  }
  return out;
}

WavAudio read_wav(const std::string& path) {
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) fail(path, "cannot open file");
  }
  SF_INFO info{};
  std::unique_ptr<SNDFILE, SndfileCloser> file(sf_open(path.c_str(), SFM_READ, &info));
  if (!file) fail(path, std::string("not a readable sound file (") + sf_strerror(nullptr) + ")");
  if ((info.format & SF_FORMAT_TYPEMASK) != SF_FORMAT_WAV) fail(path, "not a RIFF/WAVE file");
  int bits = 0;
  switch (info.format & SF_FORMAT_SUBMASK) {
    case SF_FORMAT_PCM_U8:
    case SF_FORMAT_PCM_S8: bits = 8; break;
    case SF_FORMAT_PCM_16: bits = 16; break;
    case SF_FORMAT_PCM_24: bits = 24; break;
    case SF_FORMAT_PCM_32: bits = 32; break;
    default: fail(path, "not integer PCM (format subtype 0x" + [&] {
                          char buf[16];
                          std::snprintf(buf, sizeof buf, "%04x", info.format & SF_FORMAT_SUBMASK);
                          return std::string(buf);
                        }() + "); only 8/16/24/32-bit PCM is accepted");
  }
  if (info.channels < 1) fail(path, "no channels");
  if (info.samplerate <= 0) fail(path, "invalid sample rate " + std::to_string(info.samplerate));
  check_riff_not_truncated(path);

  WavAudio out;
  out.sample_rate = info.samplerate;
  out.channels = info.channels;
  out.bits_per_sample = bits;
  out.samples.resize(std::size_t(info.frames) * std::size_t(info.channels));
  const sf_count_t got = sf_readf_float(file.get(), out.samples.data(), info.frames);
  if (got != info.frames)
    fail(path, "truncated: header declares " + std::to_string(info.frames) + " frames but only " +
                   std::to_string(got) + " could be read");
  return out;
}

}  // namespace grounded::audio
