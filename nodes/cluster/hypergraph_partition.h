// Balanced k-way min-cut hypergraph partitioning, written for HGPA
// (consensus.h) because hMETIS is closed source and no open hypergraph
// partitioner with that interface is in Debian 12.
//
// Method: recursive bisection (k -> floor(k/2) + ceil(k/2) parts, target
// weights in proportion). Each bisection takes the best of `starts` runs, each
// a seeded random or greedy net-growing initial split refined by
// Fiduccia-Mattheyses passes (Fiduccia & Mattheyses 1982: single-vertex moves
// by highest gain under the balance constraint, rolled back to the best prefix
// of the pass) until a pass no longer improves the cut. Objective: the cut-net
// metric of hMETIS (sum of weights of nets that span more than one part); a
// net cut by one bisection is dropped from the deeper ones. Not multilevel:
// the consensus hypergraphs are small (n objects <= a few thousand, a few
// hundred nets).
// Balance: each side of a bisection weighs at most max(ceil(t), (1 + imbalance) t)
// for its target weight t (hMETIS's UBfactor 5 is imbalance 0.05 per bisection).
// Determinism: all randomness from `seed`; gain ties go to the lower vertex.
// Thread-safe (no shared state).
#pragma once

#include <cstdint>
#include <vector>

namespace grounded::cluster {

struct Hypergraph {
  int num_vertices = 0;
  std::vector<std::vector<int>> nets;  // pins (vertex ids) of each net, no duplicates
  std::vector<long> net_weights;       // empty = all 1
  std::vector<long> vertex_weights;    // empty = all 1
};

struct HypergraphPartitionOptions {
  double imbalance = 0.05;  // per-bisection slack over the target weight
  int starts = 8;           // initial splits tried per bisection
  int max_passes = 16;      // FM passes per start at most
  std::uint64_t seed = 0;
};

// Part 0..k-1 per vertex; k is clamped to [1, num_vertices]. Throws
// std::invalid_argument for a pin outside 0..num_vertices-1 or bad weights.
std::vector<int> partition_hypergraph(const Hypergraph& h, int k,
                                      const HypergraphPartitionOptions& options = {});

// Sum of the weights of nets whose pins lie in more than one part.
long cut_weight(const Hypergraph& h, const std::vector<int>& part);

}  // namespace grounded::cluster
