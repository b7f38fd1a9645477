// Plain data types that travel between nodes (registered with the engine in
// data/types_node.cc). No engine dependency: algorithms may take them too.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

namespace grounded::data {

// "Matrix": a numeric table. Rows are items (objects, interactions, frames),
// columns are features. Names are optional (empty = unnamed).
struct Table {
  Eigen::MatrixXd values;
  std::vector<std::string> columns;  // size 0 or values.cols()
  std::vector<std::string> rows;     // size 0 or values.rows()
};

// "Labels": one integer label per item; -1 = missing (an item without data).
struct Labels {
  std::vector<std::string> items;  // size 0 or labels.size()
  std::vector<int> labels;
};

// "LabelSet": several labellings of the same items, keyed by name (e.g. the
// 12 behaviour/modality categorisations fed to consensus).
struct LabelSet {
  std::vector<std::string> items;
  std::vector<std::string> names;
  std::vector<std::vector<int>> labelings;  // [name][item], -1 = missing
};

// "TruthLabels": the human labels of items (ground truth). Only eval.* nodes
// may read a stream of this type; the engine refuses any other consumer.
struct TruthLabels {
  std::vector<std::string> items;
  std::vector<std::string> classes;  // class name per item
};

// "Text": one short string, a choice a node made that is a name rather than a number (the
// consensus function that won, say), so that eval.Summary can place it beside the figures.
struct Text {
  std::string text;
};

}  // namespace grounded::data
