// audio.Spectrogram and io.ReadWav through graphs.
#include <cmath>

#include "nodes/audio/spectrogram.h"
#include "nodes/audio/wav.h"
#include "tests/nodes/signals_graph_util.h"

namespace grounded {
namespace {

using sigtest::run;
using sigtest::temp_dir;

std::vector<int16_t> tone(double hz, int rate, int n, double amplitude = 8000.0) {
  std::vector<int16_t> s(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) s[size_t(i)] = int16_t(std::lround(amplitude * std::sin(2 * M_PI * hz * i / rate)));
  return s;
}

const char* kGraph = R"(
graph: spec
nodes:
  - {id: wav, type: io.ReadWav, params: {paths: [low.wav, high.wav], object: cup, behaviour: drop}, outputs: {audio: a}}
  - {id: spec, type: audio.Spectrogram, inputs: {audio: a}, outputs: {spectrogram: s}}
  - {id: audio_json, type: io.WriteJson, params: {all: true}, inputs: {in: a}}
  - {id: spec_json, type: io.WriteJson, params: {all: true}, inputs: {in: s}}
  - {id: som, type: seq.SomTrain, params: {rows: 1, cols: 2, sample_fraction: 1.0, seed: 3}, inputs: {columns: s}, outputs: {model: m}}
  - {id: map, type: seq.SomMap, inputs: {columns: s, model: m}, outputs: {sequences: seqs}}
  - {id: seqs_json, type: io.WriteJson, inputs: {in: seqs}}
)";

TEST(SpectrogramNode, ToneSpectrogramsEqualTheLibraryAndPeakInTheirBin) {
  const auto dir = temp_dir("spectrogram");
  // fold64 bins are fs/64 = 689.06 Hz apart: these tones sit on bins 2 and 4.
  sigtest::write_file(dir / "low.wav", sigtest::wav_bytes(tone(2 * 44100.0 / 64, 44100, 4410), 44100));
  sigtest::write_file(dir / "high.wav", sigtest::wav_bytes(tone(4 * 44100.0 / 64, 44100, 4410), 44100));
  const auto out = run(dir, kGraph);
  ASSERT_TRUE(out.ok()) << sigtest::describe(out);
  const auto& r = out.results_json["results"];

  ASSERT_EQ(r["audio_json"].size(), 2u);
  EXPECT_EQ(r["audio_json"][0]["sample_rate"], 44100.0);
  EXPECT_EQ(r["audio_json"][0]["samples"], 4410);

  const std::vector<std::string> files{"low.wav", "high.wav"};
  const int peak_bin[] = {2, 4};
  ASSERT_EQ(r["spec_json"].size(), 2u);
  for (size_t f = 0; f < 2; ++f) {
    const auto wav = audio::read_wav((dir / files[f]).string());
    const Eigen::MatrixXd expected = audio::spectrogram(wav.mono(), 44100.0);
    const auto& got = r["spec_json"][f];
    ASSERT_EQ(got["bins"], 33);
    // 4410 samples, window 1173, hop 441: floor((4410 - 1173) / 441) + 1 = 8 columns.
    ASSERT_EQ(got["frames"], 8);
    EXPECT_DOUBLE_EQ(got["hop_s"].get<double>(), 0.01);
    EXPECT_DOUBLE_EQ(got["bin_hz"][2].get<double>(), 2 * 44100.0 / 64);
    const Eigen::MatrixXd values = sigtest::json_matrix(got["values"]);
    EXPECT_TRUE(sigtest::same(values, expected)) << files[f];
    for (Eigen::Index c = 0; c < values.cols(); ++c) {
      Eigen::Index best;
      values.col(c).maxCoeff(&best);
      EXPECT_EQ(best, peak_bin[f]) << files[f] << " column " << c;
    }
  }
  // The interaction metadata travels: the SOM's items are <object>/<trial>.
  EXPECT_EQ(r["seqs_json"]["items"], nlohmann::json({"cup/0", "cup/1"}));
  EXPECT_EQ(r["seqs_json"]["meta"][1]["behaviour"], "drop");
  EXPECT_EQ(r["seqs_json"]["meta"][1]["modality"], "audio");
  EXPECT_EQ(r["seqs_json"]["sequences"][0].size(), 8u);
}

TEST(SpectrogramNode, BandsModeAndFileStemsAsObjects) {
  const auto dir = temp_dir("bands");
  sigtest::write_file(dir / "bell.wav", sigtest::wav_bytes(tone(5000.0, 22050, 2205), 22050));
  const auto out = run(dir, R"(
graph: bands
nodes:
  - {id: wav, type: io.ReadWav, params: {path: bell.wav}, outputs: {audio: a}}
  - {id: spec, type: audio.Spectrogram, params: {mode: bands, bins: 20, window: hann}, inputs: {audio: a}, outputs: {spectrogram: s}}
  - {id: spec_json, type: io.WriteJson, inputs: {in: s}}
)");
  ASSERT_TRUE(out.ok()) << sigtest::describe(out);
  audio::SpectrogramOptions o;
  o.mode = audio::Mode::kBands;
  o.bins = 20;
  o.window = audio::Window::kHann;
  const Eigen::MatrixXd expected =
      audio::spectrogram(audio::read_wav((dir / "bell.wav").string()).mono(), 22050.0, o);
  const Eigen::MatrixXd got = sigtest::json_matrix(out.results_json["results"]["spec_json"]["values"]);
  EXPECT_TRUE(sigtest::same(got, expected));
  // Band b spans [b, b+1) * 11025 / 20 Hz: 5000 Hz lies in band 9.
  Eigen::Index best;
  got.col(0).maxCoeff(&best);
  EXPECT_EQ(best, 9);
}

TEST(ReadWavNode, TruncatedFileIsAClearError) {
  const auto dir = temp_dir("truncated");
  sigtest::write_file(dir / "cut.wav", sigtest::wav_bytes(tone(440, 44100, 100), 44100, 1, 1000));
  const auto out = run(dir, R"(
graph: cut
nodes:
  - {id: wav, type: io.ReadWav, params: {path: cut.wav}, outputs: {audio: a}}
  - {id: spec, type: audio.Spectrogram, inputs: {audio: a}, outputs: {spectrogram: s}}
)");
  ASSERT_TRUE(out.diagnostics.ok()) << sigtest::describe(out);
  const std::string err = sigtest::run_error(out);
  EXPECT_NE(err.find("node 'wav' (io.ReadWav)"), std::string::npos) << err;
  EXPECT_NE(err.find("cut.wav"), std::string::npos) << err;
  EXPECT_NE(err.find("truncated"), std::string::npos) << err;
}

TEST(ReadWavNode, FloatFileIsRejectedAsNonPcm) {
  const auto dir = temp_dir("float");
  // A float WAV needs 32-bit samples: build the header by hand around 16-bit data would be
  // malformed, so declare format 3 with the matching 4-byte block.
  std::string bytes = sigtest::wav_bytes(std::vector<int16_t>(200, 0), 44100, 3);
  bytes[32] = 4;   // block align
  bytes[34] = 32;  // bits per sample
  bytes[28] = char((44100 * 4) & 0xFF), bytes[29] = char(((44100 * 4) >> 8) & 0xFF),
  bytes[30] = char(((44100 * 4) >> 16) & 0xFF);
  sigtest::write_file(dir / "float.wav", bytes);
  const auto out = run(dir, R"(
graph: float
nodes:
  - {id: wav, type: io.ReadWav, params: {path: float.wav}, outputs: {audio: a}}
  - {id: j, type: io.WriteJson, inputs: {in: a}}
)");
  const std::string err = sigtest::run_error(out);
  EXPECT_NE(err.find("not integer PCM"), std::string::npos) << err;
}

TEST(ReadWavNode, NoPathIsAnError) {
  const auto dir = temp_dir("nopath");
  const auto out = run(dir, R"(
graph: nopath
nodes:
  - {id: wav, type: io.ReadWav, outputs: {audio: a}}
  - {id: j, type: io.WriteJson, inputs: {in: a}}
)");
  // found by validation, before anything runs
  EXPECT_NE(out.diagnostics.to_string().find("give a WAV file in 'path'"), std::string::npos) << sigtest::describe(out);
}

TEST(SpectrogramNode, WindowShorterThanTheFftIsAnErrorNamingTheItem) {
  const auto dir = temp_dir("short");
  sigtest::write_file(dir / "a.wav", sigtest::wav_bytes(tone(440, 8000, 800), 8000));
  const auto out = run(dir, R"(
graph: short
nodes:
  - {id: wav, type: io.ReadWav, params: {path: a.wav}, outputs: {audio: a}}
  - {id: spec, type: audio.Spectrogram, params: {window_ms: 1.0}, inputs: {audio: a}, outputs: {spectrogram: s}}
  - {id: j, type: io.WriteJson, inputs: {in: s}}
)");
  const std::string err = sigtest::run_error(out);
  EXPECT_NE(err.find("node 'spec' (audio.Spectrogram)"), std::string::npos) << err;
  EXPECT_NE(err.find("a/0: "), std::string::npos) << err;
}

}  // namespace
}  // namespace grounded
