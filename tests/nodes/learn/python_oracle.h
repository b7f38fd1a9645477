// Runs a Debian python3 snippet as an oracle for the learn tests. The script
// reads the matrices written by write_matrix() and prints whitespace-separated
// numbers. sklearn_available() lets a test GTEST_SKIP when
// python3-sklearn is not installed.
#pragma once

#include <Eigen/Core>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace grounded::learn::testing {

inline std::filesystem::path oracle_dir() {
  auto dir = std::filesystem::temp_directory_path() / ("grounded_learn_oracle_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

// find_spec locates the package without importing it (importing takes seconds).
inline bool sklearn_available() {
  static const bool available =
      std::system("/usr/bin/python3 -c \"import importlib.util as u, sys; "
                  "sys.exit(u.find_spec('sklearn') is None)\" >/dev/null 2>&1") == 0;
  return available;
}

inline std::string write_matrix(const Eigen::MatrixXd& m, const std::string& name) {
  const auto path = oracle_dir() / (name + ".csv");
  std::ofstream out(path);
  out << std::setprecision(17);
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) out << (c ? "," : "") << m(r, c);
    out << '\n';
  }
  return path.string();
}

// Runs the script; returns its stdout parsed as numbers (empty on failure).
inline std::vector<double> run_python(const std::string& script) {
  const auto path = oracle_dir() / "script.py";
  std::ofstream(path) << script;
  const std::string out = (oracle_dir() / "out.txt").string();
  const std::string cmd = "/usr/bin/python3 " + path.string() + " > " + out + " 2>&1";
  std::vector<double> values;
  if (std::system(cmd.c_str()) != 0) return values;
  std::ifstream in(out);
  for (double v; in >> v;) values.push_back(v);
  return values;
}

}  // namespace grounded::learn::testing
