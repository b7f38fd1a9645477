#include "sim/sound/wav_writer.h"

#include <array>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace grounded::sim {
namespace {

// RIFF fields are little-endian whatever the host.
void put_u32(std::ostream& out, std::uint32_t v) {
  const char b[4] = {static_cast<char>(v & 0xff), static_cast<char>((v >> 8) & 0xff),
                     static_cast<char>((v >> 16) & 0xff), static_cast<char>((v >> 24) & 0xff)};
  out.write(b, 4);
}
void put_u16(std::ostream& out, std::uint16_t v) {
  const char b[2] = {static_cast<char>(v & 0xff), static_cast<char>((v >> 8) & 0xff)};
  out.write(b, 2);
}
std::uint32_t get_u32(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
std::uint16_t get_u16(const unsigned char* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }

}  // namespace

void write_wav_pcm16(const std::string& path, std::span<const std::int16_t> samples, int rate) {
  if (rate < 1 || rate > 1000000) throw std::invalid_argument("write_wav_pcm16: sample_rate_hz must be in 1..1000000");
  if (samples.size() > (0xffffffffULL - 36) / 2) throw std::invalid_argument("write_wav_pcm16: too many samples for RIFF");
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("write_wav_pcm16: cannot open '" + path + "' for writing");
  const auto data_bytes = static_cast<std::uint32_t>(samples.size() * 2);
  out.write("RIFF", 4);
  put_u32(out, 36 + data_bytes);
  out.write("WAVEfmt ", 8);
  put_u32(out, 16);                                   // fmt chunk size
  put_u16(out, 1);                                    // PCM
  put_u16(out, 1);                                    // mono
  put_u32(out, static_cast<std::uint32_t>(rate));
  put_u32(out, static_cast<std::uint32_t>(rate) * 2);  // byte rate
  put_u16(out, 2);                                    // block align
  put_u16(out, 16);                                   // bits per sample
  out.write("data", 4);
  put_u32(out, data_bytes);
  for (std::int16_t s : samples) put_u16(out, static_cast<std::uint16_t>(s));
  if (!out) throw std::runtime_error("write_wav_pcm16: writing '" + path + "' failed");
}

WavPcm16 read_wav_pcm16(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("read_wav_pcm16: cannot open '" + path + "'");
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto bad = [&](const char* what) { return std::runtime_error("read_wav_pcm16: '" + path + "': " + what); };
  if (bytes.size() < 12 || std::memcmp(bytes.data(), "RIFF", 4) != 0 || std::memcmp(bytes.data() + 8, "WAVE", 4) != 0)
    throw bad("not a RIFF/WAVE file");
  WavPcm16 wav;
  bool have_format = false;
  for (std::size_t at = 12; at + 8 <= bytes.size();) {
    const std::uint32_t size = get_u32(bytes.data() + at + 4);
    const unsigned char* body = bytes.data() + at + 8;
    if (at + 8 + size > bytes.size()) throw bad("truncated chunk");
    if (std::memcmp(bytes.data() + at, "fmt ", 4) == 0) {
      if (size < 16) throw bad("short fmt chunk");
      if (get_u16(body) != 1) throw bad("not PCM");
      if (get_u16(body + 2) != 1) throw bad("not mono");
      if (get_u16(body + 14) != 16) throw bad("not 16-bit");
      wav.sample_rate_hz = static_cast<int>(get_u32(body + 4));
      have_format = true;
    } else if (std::memcmp(bytes.data() + at, "data", 4) == 0) {
      if (!have_format) throw bad("data before fmt");
      wav.samples.resize(size / 2);
      for (std::size_t i = 0; i < wav.samples.size(); ++i)
        wav.samples[i] = static_cast<std::int16_t>(get_u16(body + 2 * i));
      return wav;
    }
    at += 8 + size + (size & 1);  // chunks are padded to even sizes
  }
  throw bad("no data chunk");
}

}  // namespace grounded::sim
