#include "nodes/sequence/som_model_io.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace grounded::sequence {
namespace {

constexpr const char* kMagic = "grounded-som";
constexpr int kVersion = 1;

[[noreturn]] void fail(int line, const std::string& why) {
  throw std::invalid_argument("som model, line " + std::to_string(line) + ": " + why);
}

// Next line that is not empty and not a comment; false at end of input.
bool next_line(std::istream& in, std::string& text, int& line) {
  while (std::getline(in, text)) {
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (!text.empty() && text[0] != '#') return true;
  }
  return false;
}

std::vector<std::string> fields(const std::string& text) {
  std::istringstream s(text);
  std::vector<std::string> out;
  for (std::string f; s >> f;) out.push_back(f);
  return out;
}

int parse_int(const std::string& s, int line, const std::string& what) {
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || v < 1) fail(line, what + " '" + s + "' is not a positive integer");
  return v;
}

}  // namespace

void save_som(const SomModel& model, std::ostream& out) {
  if (model.rows < 1 || model.cols < 1 || model.weights.cols() != Eigen::Index(model.rows) * model.cols ||
      model.weights.rows() < 1)
    throw std::invalid_argument("save_som: the model's weights do not match its rows x cols grid");
  out << kMagic << ' ' << kVersion << '\n'
      << "rows " << model.rows << " cols " << model.cols << " dim " << model.dim() << '\n';
  char buf[64];
  for (Eigen::Index k = 0; k < model.weights.cols(); ++k) {
    std::string line;
    for (Eigen::Index i = 0; i < model.weights.rows(); ++i) {
      const double v = model.weights(i, k);
      if (!std::isfinite(v))
        throw std::invalid_argument("save_som: non-finite weight at node " + std::to_string(k) + ", component " +
                                    std::to_string(i));
      const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
      if (i) line.push_back(' ');
      line.append(buf, end);
    }
    out << line << '\n';
  }
  if (!out) throw std::runtime_error("save_som: write failed");
}

SomModel load_som(std::istream& in) {
  std::string text;
  int line = 0;
  if (!next_line(in, text, line)) fail(line, "empty input, expected '" + std::string(kMagic) + " 1'");
  auto f = fields(text);
  if (f.size() != 2 || f[0] != kMagic) fail(line, "expected '" + std::string(kMagic) + " 1', got '" + text + "'");
  if (f[1] != std::to_string(kVersion)) fail(line, "unsupported version '" + f[1] + "' (this build reads version 1)");
  if (!next_line(in, text, line)) fail(line, "missing 'rows R cols C dim D' line");
  f = fields(text);
  if (f.size() != 6 || f[0] != "rows" || f[2] != "cols" || f[4] != "dim")
    fail(line, "expected 'rows R cols C dim D', got '" + text + "'");
  const int rows = parse_int(f[1], line, "rows"), cols = parse_int(f[3], line, "cols"), dim = parse_int(f[5], line, "dim");
  if (std::int64_t(rows) * cols > 65536) fail(line, "rows*cols exceeds 65536");
  SomModel model = make_som(rows, cols, dim);
  for (int k = 0; k < model.nodes(); ++k) {
    if (!next_line(in, text, line))
      fail(line, "expected " + std::to_string(model.nodes()) + " node lines, found " + std::to_string(k));
    f = fields(text);
    if (f.size() != std::size_t(dim))
      fail(line, "node " + std::to_string(k) + " has " + std::to_string(f.size()) + " values, expected " +
                     std::to_string(dim));
    for (int i = 0; i < dim; ++i) {
      const std::string& s = f[std::size_t(i)];
      double v = 0;
      const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
      if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
        fail(line, "node " + std::to_string(k) + ", value " + std::to_string(i) + ": '" + s + "' is not a finite number");
      model.weights(i, k) = v;
    }
  }
  if (next_line(in, text, line)) fail(line, "unexpected content after the last node");
  return model;
}

void save_som_file(const SomModel& model, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::invalid_argument("save_som: cannot open '" + path + "' for writing");
  save_som(model, out);
  out.close();
  if (!out) throw std::runtime_error("save_som: write to '" + path + "' failed");
}

SomModel load_som_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("load_som: cannot open '" + path + "'");
  try {
    return load_som(in);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("'" + path + "': " + e.what());
  }
}

}  // namespace grounded::sequence
