#include "nodes/audio/spectrogram.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace grounded::audio {
namespace {

constexpr double kRate = 44100.0;

std::vector<float> tone(double hz, double seconds, double amplitude = 0.5) {
  std::vector<float> x(std::size_t(kRate * seconds));
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = float(amplitude * std::sin(2.0 * std::numbers::pi * hz * double(i) / kRate));
  return x;
}

int peak_bin(const Eigen::MatrixXd& s, Eigen::Index column) {
  Eigen::Index best;
  s.col(column).maxCoeff(&best);
  return int(best);
}

TEST(Spectrogram, FramingFollowsTheThesisParameters) {
  Spectrogram s(kRate);
  EXPECT_EQ(s.frame_length(), 1173);  // floor(44100 * 26.6 ms)
  EXPECT_EQ(s.hop(), 441);            // 10 ms
  EXPECT_EQ(s.fft_size(), 64);        // Sinapov: (33 - 1) * 2
  EXPECT_EQ(s.columns(44100), 98);    // 1 + (44100 - 1173) / 441
  EXPECT_EQ(s.columns(1172), 0);
  const Eigen::MatrixXd out = s.compute(tone(1000, 1.0));
  EXPECT_EQ(out.rows(), 33);
  EXPECT_EQ(out.cols(), 98);
}

TEST(Spectrogram, Fold64PureTonePeaksInItsBin) {
  for (int bin : {3, 5, 10, 20, 31}) {
    const double hz = bin * kRate / 64.0;
    const Eigen::MatrixXd out = spectrogram(tone(hz, 0.5), kRate);
    ASSERT_GT(out.cols(), 0);
    for (Eigen::Index j = 0; j < out.cols(); ++j) EXPECT_EQ(peak_bin(out, j), bin) << hz << " Hz, column " << j;
  }
  // Folding samples the 1173-point window's DTFT at the bin centres, so a tone
  // within the main lobe (+-2 fs/L = +-75 Hz) of a centre peaks there.
  EXPECT_EQ(peak_bin(spectrogram(tone(10 * kRate / 64.0 + 50.0, 0.2), kRate), 3), 10);
}

TEST(Spectrogram, BandsPureTonePeaksInItsBand) {
  SpectrogramOptions opt;
  opt.mode = Mode::kBands;
  Spectrogram s(kRate, opt);
  EXPECT_EQ(s.fft_size(), 2048);
  for (int band : {2, 7, 16, 30}) {
    const double hz = s.bin_frequency(band);
    EXPECT_NEAR(hz, (band + 0.5) * 22050.0 / 33.0, 1e-9);
    const Eigen::MatrixXd out = s.compute(tone(hz, 0.3));
    for (Eigen::Index j = 0; j < out.cols(); ++j) EXPECT_EQ(peak_bin(out, j), band) << hz << " Hz";
  }
}

// Independent check of one column: fold, window and a naive O(n^2) DFT.
TEST(Spectrogram, Fold64MatchesNaiveDft) {
  std::vector<float> x(5000);
  std::uint32_t state = 12345;
  for (float& v : x) {
    state = state * 1664525u + 1013904223u;
    v = float(state >> 8) / float(1 << 24) - 0.5f;
  }
  const Eigen::MatrixXd out = spectrogram(x, kRate);
  const int L = 1173, H = 441, j = 4;
  std::vector<double> folded(64, 0.0);
  for (int i = 0; i < L; ++i) {
    const double w = 0.54 - 0.46 * std::cos(2.0 * std::numbers::pi * i / (L - 1));
    folded[std::size_t(i % 64)] += 32768.0 * x[std::size_t(j * H + i)] * w;
  }
  for (int k = 0; k < 33; ++k) {
    std::complex<double> sum = 0;
    for (int n = 0; n < 64; ++n) sum += folded[std::size_t(n)] * std::polar(1.0, -2.0 * std::numbers::pi * k * n / 64);
    const double expected = std::max(std::log(std::norm(sum)), 0.0);
    EXPECT_NEAR(out(k, j), expected, 1e-9 * std::max(1.0, expected)) << "bin " << k;
  }
}

TEST(Spectrogram, SilenceIsTheFloorAndOutputIsDeterministic) {
  const std::vector<float> zeros(10000, 0.0f);
  const Eigen::MatrixXd out = spectrogram(zeros, kRate);
  EXPECT_EQ(out.maxCoeff(), 0.0);
  EXPECT_EQ(out.minCoeff(), 0.0);
  const std::vector<float> x = tone(1234, 0.25);
  SpectrogramOptions hann;
  hann.window = Window::kHann;
  EXPECT_TRUE(spectrogram(x, kRate, hann) == spectrogram(x, kRate, hann));
  EXPECT_FALSE(spectrogram(x, kRate, hann) == spectrogram(x, kRate));
}

TEST(Spectrogram, RejectsBadInputNamingIt) {
  SpectrogramOptions opt;
  opt.bins = 1;
  EXPECT_THROW(Spectrogram(kRate, opt), std::invalid_argument);
  opt = {};
  opt.window_ms = 1.0;  // 44 samples < 64-point fold
  EXPECT_THROW(Spectrogram(kRate, opt), std::invalid_argument);
  opt = {};
  opt.hop_ms = 0.0;
  EXPECT_THROW(Spectrogram(kRate, opt), std::invalid_argument);
  EXPECT_THROW(Spectrogram(0.0, {}), std::invalid_argument);
  std::vector<float> x(2000, 0.0f);
  x[1500] = std::nanf("");
  try {
    spectrogram(x, kRate);
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("index 1500"), std::string::npos) << e.what();
  }
  EXPECT_EQ(parse_mode("bands"), Mode::kBands);
  EXPECT_THROW(parse_mode("mel"), std::invalid_argument);
  EXPECT_THROW(parse_window("kaiser"), std::invalid_argument);
}

}  // namespace
}  // namespace grounded::audio
