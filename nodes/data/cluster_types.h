// Payload types of the clustering nodes (registered in
// data/cluster_types_node.cc). Plain data, no engine code.
#pragma once

#include <string>
#include <vector>

namespace grounded::data {

// "NcutTree": the recursion tree of cluster.NormalizedCut (Shi & Malik 2000
// as in nodes/cluster/ncut.h). nodes[0] is the root (all items); parents
// precede children; leaves are the clusters.
struct NcutTreeNode {
  std::vector<int> items;  // indices into NcutTree::items, ascending
  int parent = -1;         // -1 for the root
  int left = -1;           // child holding items[0]; -1 for a leaf
  int right = -1;
  int label = -1;          // cluster label of a leaf; -1 for an inner node
  bool tried = false;      // a split was attempted (false: part below beta * n)
  double ncut = 0.0;       // best Ncut when tried (accepted iff < alpha); DBL_MAX
                           // when no threshold exists (constant eigenvector)
  double lambda = 0.0;     // second generalised eigenvalue when tried
};

struct NcutTree {
  std::vector<std::string> items;  // item names, as in the similarity matrix
  std::vector<NcutTreeNode> nodes;
};

}  // namespace grounded::data
