// Runs a Debian Python peer (scikit-learn, pyclustering, scipy) on inputs a
// test generated, and returns what it printed. Tests call python_has() first
// and GTEST_SKIP when the package is missing; nothing here needs the network.
#pragma once

#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace grounded::test {

inline const char* kPython = "/usr/bin/python3";

// True when /usr/bin/python3 can import every module (a space-separated list).
inline bool python_has(const std::string& modules) {
  std::string cmd = std::string(kPython) + " -c 'import ";
  std::string list = modules;
  for (char& ch : list) {
    if (ch == ' ') ch = ',';
  }
  cmd += list + "' >/dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

// Writes `script` to a temporary file, runs it, returns its stdout ("" on failure).
inline std::string run_python(const std::string& script) {
  char path[] = "/tmp/grounded_peer_XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) return "";
  close(fd);
  {
    std::ofstream f(path);
    f << script;
  }
  std::string cmd = std::string(kPython) + " " + path + " 2>/dev/null";
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    std::array<char, 4096> buf{};
    std::size_t got = 0;
    while ((got = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), got);
    pclose(p);
  }
  std::remove(path);
  return out;
}

// Python list literal of ints or doubles, with full precision for doubles.
template <typename T>
std::string py_list(const std::vector<T>& v) {
  std::ostringstream s;
  s.precision(17);
  s << "[";
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? "," : "") << v[i];
  s << "]";
  return s.str();
}

inline std::vector<double> parse_doubles(const std::string& text) {
  std::istringstream s(text);
  std::vector<double> out;
  double x = 0.0;
  while (s >> x) out.push_back(x);
  return out;
}

}  // namespace grounded::test
