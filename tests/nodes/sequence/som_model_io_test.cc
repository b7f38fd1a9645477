#include "nodes/sequence/som_model_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <sstream>
#include <stdexcept>

namespace grounded::sequence {
namespace {

SomModel trained() {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0.0, 3.0);
  Eigen::MatrixXd x(33, 400);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = n(rng);
  SomOptions opt;
  opt.rows = 3;
  opt.cols = 5;
  opt.sample_fraction = 0.5;
  return train_som(x, opt);
}

std::string error_of(const std::string& text) {
  std::istringstream in(text);
  try {
    load_som(in);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(SomModelIo, RoundTripIsBitExact) {
  SomModel m = trained();
  m.weights(0, 0) = 0.1;  // not representable: must still round-trip
  m.weights(1, 0) = -1e-300;
  m.weights(2, 0) = 1.0 / 3.0;
  std::stringstream s;
  save_som(m, s);
  const SomModel back = load_som(s);
  EXPECT_EQ(back.rows, 3);
  EXPECT_EQ(back.cols, 5);
  EXPECT_TRUE(back.weights == m.weights);
  const std::string path = (std::filesystem::temp_directory_path() / "grounded_som_io_test.som").string();
  save_som_file(m, path);
  EXPECT_TRUE(load_som_file(path).weights == m.weights);
  std::filesystem::remove(path);
}

TEST(SomModelIo, ReadsTheDocumentedFormat) {
  const SomModel m = [] {
    std::istringstream in("grounded-som 1\n# a comment\nrows 1 cols 2 dim 3\n1 2 3\r\n-0.5 1e3 0\n");
    return load_som(in);
  }();
  Eigen::MatrixXd expected(3, 2);
  expected << 1, -0.5, 2, 1000, 3, 0;
  EXPECT_EQ(m.weights, expected);
}

TEST(SomModelIo, ErrorsNameTheLine) {
  EXPECT_NE(error_of("").find("empty"), std::string::npos);
  EXPECT_NE(error_of("grounded-som 2\n").find("version"), std::string::npos);
  EXPECT_NE(error_of("nope 1\n").find("line 1"), std::string::npos);
  EXPECT_NE(error_of("grounded-som 1\nrows 1 cols x dim 3\n").find("cols"), std::string::npos);
  const std::string short_row = error_of("grounded-som 1\nrows 1 cols 2 dim 3\n1 2 3\n4 5\n");
  EXPECT_NE(short_row.find("line 4"), std::string::npos) << short_row;
  EXPECT_NE(short_row.find("2 values, expected 3"), std::string::npos) << short_row;
  EXPECT_NE(error_of("grounded-som 1\nrows 1 cols 2 dim 1\n1\n").find("expected 2 node lines"), std::string::npos);
  EXPECT_NE(error_of("grounded-som 1\nrows 1 cols 1 dim 1\nnan\n").find("not a finite number"), std::string::npos);
  EXPECT_NE(error_of("grounded-som 1\nrows 1 cols 1 dim 1\n1\n2\n").find("after the last node"), std::string::npos);
  EXPECT_THROW(load_som_file("/nonexistent/som.txt"), std::invalid_argument);
}

}  // namespace
}  // namespace grounded::sequence
