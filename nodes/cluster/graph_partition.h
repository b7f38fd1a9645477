// k-way partitioning of a weighted undirected graph with METIS 5.1 (Karypis &
// Kumar 1998), the graph partitioner behind CSPA and MCLA (consensus.h).
// METIS minimises the weight of cut edges subject to parts of (nearly) equal
// vertex weight: recursive bisection keeps parts within 0.1 % of the target,
// k-way within 3 % (METIS's default imbalance).
// Determinism: METIS's own generator is seeded from `seed`; the same graph and
// seed give the same partition. Thread-safety is METIS's: 5.1 is not
// documented as reentrant, so partition from one thread at a time.
#pragma once

#include <cstdint>
#include <vector>

namespace grounded::cluster {

enum class MetisScheme { recursive, kway };  // METIS_PartGraphRecursive / METIS_PartGraphKway

struct WeightedEdge {
  int a = 0, b = 0;  // vertices, a != b; each undirected edge listed once
  long weight = 1;   // positive integer weight
};

// A graph in METIS's compressed form (symmetric adjacency, no self-loops), so
// that one graph can be partitioned for several k without rebuilding it.
struct CsrGraph {
  int n = 0;
  std::vector<std::int32_t> xadj = {0};  // n + 1 offsets into adjncy
  std::vector<std::int32_t> adjncy;      // neighbours, ascending per vertex
  std::vector<std::int32_t> adjwgt;      // matching positive weights
  std::vector<std::int32_t> vwgt;        // empty = all 1
};

// Merges duplicate edges (weights add). Throws std::invalid_argument for an
// edge that is a self-loop or out of range, or a weight outside 1..2^31-1.
CsrGraph make_csr(int n, const std::vector<WeightedEdge>& edges,
                  const std::vector<long>& vertex_weights = {});

std::vector<int> partition_graph(const CsrGraph& g, int k, MetisScheme scheme, std::uint64_t seed);

// Returns a part in 0..k-1 per vertex. k is clamped to [1, n]. Vertices without
// edges are placed by METIS for balance. vertex_weights empty = all 1.
// Throws std::invalid_argument for a bad edge or weight, std::runtime_error
// when METIS reports an error.
std::vector<int> partition_graph(int n, const std::vector<WeightedEdge>& edges, int k,
                                 MetisScheme scheme, std::uint64_t seed,
                                 const std::vector<long>& vertex_weights = {});

}  // namespace grounded::cluster
