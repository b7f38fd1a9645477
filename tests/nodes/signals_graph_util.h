// Helpers for the node-adapter tests of audio/, sequence/, movement/, learn/
// and io/: run a graph written from a YAML snippet, write small input files,
// and a test source (test.sig.Emit) that emits Matrix, Track, Labels and
// Image packets given inline, one per timestamp, with their interaction metadata.
// Include from exactly one file per test executable (it registers a node).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "engine/graph_runner.h"
#include "engine/registry.h"
#include "nodes/data/image.h"
#include "nodes/data/signals.h"
#include "nodes/data/table.h"

namespace grounded::sigtest {

inline std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::path(GROUNDED_BINARY_DIR) / "test-tmp" / "signodes" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void write_file(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

// Runs `yaml` (saved as DIR/graph.yaml, so relative paths resolve in DIR).
inline RunOutcome run(const std::filesystem::path& dir, const std::string& yaml, int threads = 1) {
  write_file(dir / "graph.yaml", yaml);
  RunRequest req;
  req.graph_path = (dir / "graph.yaml").string();
  req.output_dir = dir / "out";
  req.threads = threads;
  return run_graph_file(req);
}

inline std::string describe(const RunOutcome& out) {
  return out.diagnostics.to_string() + (out.status ? std::string() : out.status.error().to_string());
}

// The error message of a failed run ("" when it did not fail in the run).
inline std::string run_error(const RunOutcome& out) {
  return out.status ? std::string() : out.status.error().message();
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A canonical 44-byte-header WAV. format 1 = integer PCM, 3 = IEEE float.
// `declared_frames` > frames() gives a truncated file.
inline std::string wav_bytes(const std::vector<int16_t>& samples, int rate, int format = 1,
                             int64_t declared_frames = -1) {
  const uint32_t data_bytes = uint32_t((declared_frames < 0 ? int64_t(samples.size()) : declared_frames) * 2);
  std::string out;
  auto u32 = [&](uint32_t v) { for (int i = 0; i < 4; ++i) out.push_back(char((v >> (8 * i)) & 0xFF)); };
  auto u16 = [&](uint16_t v) { for (int i = 0; i < 2; ++i) out.push_back(char((v >> (8 * i)) & 0xFF)); };
  out += "RIFF";
  u32(36 + data_bytes);
  out += "WAVEfmt ";
  u32(16);
  u16(uint16_t(format));
  u16(1);
  u32(uint32_t(rate));
  u32(uint32_t(rate) * 2);
  u16(2);
  u16(16);
  out += "data";
  u32(data_bytes);
  for (int16_t s : samples) u16(uint16_t(s));
  return out;
}

// Emits the packets of param `packets`, a list of
//   {object: NAME, trial: N, matrix: [[...], ...]}                      -> Matrix
//   {object: NAME, trial: N, columns: [names], matrix: [[...]]}         -> Matrix with column names
//   {object: NAME, trial: N, track: {feature: [[x, y], ...], ...}}      -> Track (features sorted by name)
//   {object: NAME, trial: N, labels: [ints], items: [names]}            -> Labels
//   {object: NAME, trial: N, image: {rect: [x, y, w, h], bgr: [b, g, r]}} -> Image 64x48 (a grey table, the
//                                                                        rectangle filled) and a 32x24 DepthImage of 1 m
//   {object: NAME, trial: N, image: {}}                                 -> the same, the table alone
// on output `matrix`, `track`, `labels` or `image` and `depth`, at timestamps 0, 1, 2, ...; each
// may also give `block` and `behaviour` for its metadata.
class EmitNode : public Node {
 public:
  static Contract contract() {
    return Contract("test.sig.Emit", "test source: inline Matrix / Track / Labels / Image packets")
        .output("matrix", "Matrix", "")
        .output("track", "Track", "")
        .output("labels", "Labels", "")
        .output("image", "Image", "")
        .output("depth", "DepthImage", "")
        .param_any("packets", std::nullopt, "");
  }
  Status process(Context& ctx) override {
    const auto& all = ctx.param_json("packets");
    if (next_ >= all.size()) {
      ctx.stop();
      return {};
    }
    const auto& j = all[next_];
    auto meta = std::make_shared<Metadata>();
    meta->object = j.value("object", "");
    meta->trial = j.value("trial", int64_t(-1));
    meta->block = j.value("block", "");
    meta->behaviour = j.value("behaviour", "");
    const Timestamp ts = Timestamp(next_++);
    if (j.contains("matrix")) {
      data::Table t;
      t.values = matrix(j["matrix"]);
      if (j.contains("columns")) t.columns = j["columns"].get<std::vector<std::string>>();
      if (j.contains("rows")) t.rows = j["rows"].get<std::vector<std::string>>();
      ctx.emit_at("matrix", std::move(t), ts, meta);
    } else if (j.contains("track")) {
      data::Track t;
      for (const auto& feature : j["track"].items()) {  // JSON objects iterate in name order
        t.names.push_back(feature.key());
        t.positions.push_back(matrix(feature.value()));
      }
      ctx.emit_at("track", std::move(t), ts, meta);
    } else if (j.contains("image")) {
      cv::Mat img(48, 64, CV_8UC3, cv::Scalar(128, 128, 128));
      if (const auto& spec = j["image"]; spec.contains("rect")) {
        const auto r = spec["rect"].get<std::vector<int>>();
        const auto c = spec["bgr"].get<std::vector<int>>();
        cv::rectangle(img, cv::Rect(r[0], r[1], r[2], r[3]), cv::Scalar(c[0], c[1], c[2]), cv::FILLED);
      }
      ctx.emit_at("image", data::Image{img}, ts, meta);
      ctx.emit_at("depth", data::DepthImage{cv::Mat(24, 32, CV_32FC1, cv::Scalar(1.0f))}, ts, meta);
    } else if (j.contains("labels")) {
      data::Labels l{j.value("items", std::vector<std::string>{}), j["labels"].get<std::vector<int>>()};
      ctx.emit_at("labels", std::move(l), ts, meta);
    } else {
      return node_error(ctx, "packets[" + std::to_string(next_ - 1) + "]: none of matrix, track, image, labels");
    }
    if (next_ == all.size()) ctx.stop();
    return {};
  }

 private:
  static Eigen::MatrixXd matrix(const nlohmann::json& rows) {
    Eigen::MatrixXd m(Eigen::Index(rows.size()), rows.empty() ? 0 : Eigen::Index(rows[0].size()));
    for (size_t r = 0; r < rows.size(); ++r)
      for (size_t c = 0; c < rows[r].size(); ++c) m(Eigen::Index(r), Eigen::Index(c)) = rows[r][c].get<double>();
    return m;
  }
  size_t next_ = 0;
};
GROUNDED_REGISTER_NODE(EmitNode);

// A JSON matrix (list of rows) as Eigen, for comparing io.WriteJson-free results.
inline Eigen::MatrixXd json_matrix(const nlohmann::json& rows) {
  Eigen::MatrixXd m(Eigen::Index(rows.size()), rows.empty() ? 0 : Eigen::Index(rows[0].size()));
  for (size_t r = 0; r < rows.size(); ++r)
    for (size_t c = 0; c < rows[r].size(); ++c) m(Eigen::Index(r), Eigen::Index(c)) = rows[r][c].get<double>();
  return m;
}

// Equal shapes and bit-identical values (a failure, not an Eigen assert, on a shape mismatch).
inline ::testing::AssertionResult same(const Eigen::MatrixXd& got, const Eigen::MatrixXd& want) {
  if (got.rows() != want.rows() || got.cols() != want.cols())
    return ::testing::AssertionFailure() << "shape " << got.rows() << "x" << got.cols() << ", expected " << want.rows()
                                         << "x" << want.cols();
  if (got != want) return ::testing::AssertionFailure() << "got\n" << got << "\nexpected\n" << want;
  return ::testing::AssertionSuccess();
}

}  // namespace grounded::sigtest
