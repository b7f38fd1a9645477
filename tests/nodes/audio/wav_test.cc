#include "nodes/audio/wav.h"

#include <gtest/gtest.h>
#include <sndfile.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace grounded::audio {
namespace {

namespace fs = std::filesystem;

fs::path temp_file(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("grounded_wav_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

void write_wav(const fs::path& path, int format, int channels, const std::vector<short>& frames) {
  SF_INFO info{};
  info.samplerate = 44100;
  info.channels = channels;
  info.format = format;
  SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
  ASSERT_NE(f, nullptr) << sf_strerror(nullptr);
  ASSERT_EQ(sf_write_short(f, frames.data(), sf_count_t(frames.size())), sf_count_t(frames.size()));
  sf_close(f);
}

std::string error_of(const fs::path& path) {
  try {
    read_wav(path.string());
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ReadWav, Reads16BitMonoPcm) {
  const fs::path p = temp_file("mono.wav");
  write_wav(p, SF_FORMAT_WAV | SF_FORMAT_PCM_16, 1, {0, 16384, -16384, 32767, -32768});
  const WavAudio a = read_wav(p.string());
  EXPECT_EQ(a.sample_rate, 44100);
  EXPECT_EQ(a.channels, 1);
  EXPECT_EQ(a.bits_per_sample, 16);
  ASSERT_EQ(a.samples.size(), 5u);
  EXPECT_FLOAT_EQ(a.samples[1], 0.5f);
  EXPECT_FLOAT_EQ(a.samples[2], -0.5f);
  EXPECT_FLOAT_EQ(a.samples[4], -1.0f);
}

TEST(ReadWav, StereoIsInterleavedAndMonoAverages) {
  const fs::path p = temp_file("stereo.wav");
  write_wav(p, SF_FORMAT_WAV | SF_FORMAT_PCM_24, 2, {16384, 0, -16384, -16384});
  const WavAudio a = read_wav(p.string());
  EXPECT_EQ(a.channels, 2);
  EXPECT_EQ(a.frames(), 2);
  EXPECT_EQ(a.bits_per_sample, 24);
  const std::vector<float> m = a.mono();
  ASSERT_EQ(m.size(), 2u);
  EXPECT_FLOAT_EQ(m[0], 0.25f);
  EXPECT_FLOAT_EQ(m[1], -0.5f);
}

TEST(ReadWav, RejectsNonPcm) {
  const fs::path p = temp_file("float.wav");
  write_wav(p, SF_FORMAT_WAV | SF_FORMAT_FLOAT, 1, std::vector<short>(100, 1000));
  const std::string err = error_of(p);
  EXPECT_NE(err.find("not integer PCM"), std::string::npos) << err;
  EXPECT_NE(err.find(p.string()), std::string::npos) << err;
  const fs::path q = temp_file("ulaw.wav");
  write_wav(q, SF_FORMAT_WAV | SF_FORMAT_ULAW, 1, std::vector<short>(100, 1000));
  EXPECT_NE(error_of(q).find("not integer PCM"), std::string::npos);
}

TEST(ReadWav, RejectsTruncatedFile) {
  const fs::path p = temp_file("truncated.wav");
  write_wav(p, SF_FORMAT_WAV | SF_FORMAT_PCM_16, 1, std::vector<short>(1000, 7));
  fs::resize_file(p, fs::file_size(p) - 301);
  const std::string err = error_of(p);
  EXPECT_NE(err.find("truncated"), std::string::npos) << err;
  fs::resize_file(p, 20);  // cut inside the fmt chunk
  EXPECT_FALSE(error_of(p).empty());
}

TEST(ReadWav, RejectsMissingAndNonWavFiles) {
  EXPECT_NE(error_of(temp_file("does_not_exist.wav")).find("cannot open"), std::string::npos);
  const fs::path p = temp_file("sound.aiff");
  write_wav(p, SF_FORMAT_AIFF | SF_FORMAT_PCM_16, 1, std::vector<short>(10, 1));
  EXPECT_NE(error_of(p).find("not a RIFF/WAVE"), std::string::npos) << error_of(p);
}

}  // namespace
}  // namespace grounded::audio
