// Saving and loading a trained SOM, so that one map can be reused (the
// experience curve of thesis §5.6 reruns the learning with the SOMs fixed).
//
// Format (text, UTF-8/ASCII, '\n' line ends, '#' starts a comment line):
//   grounded-som 1
//   rows <R> cols <C> dim <D>
//   <node 0: D numbers separated by single spaces>
//   …
//   <node R·C−1>
// Node k (row k / C, column k % C) is line k after the header. Numbers are
// written in the shortest form that reads back to the same double
// (std::to_chars), so save → load reproduces the weights bit for bit.
// Loading throws std::invalid_argument naming the line and the problem
// (bad magic or version, missing or extra values, non-finite numbers).
#pragma once

#include "nodes/sequence/som.h"

#include <iosfwd>
#include <string>

namespace grounded::sequence {

void save_som(const SomModel& model, std::ostream& out);
SomModel load_som(std::istream& in);

// File variants; errors name the path.
void save_som_file(const SomModel& model, const std::string& path);
SomModel load_som_file(const std::string& path);

}  // namespace grounded::sequence
