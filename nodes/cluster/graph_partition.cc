#include "nodes/cluster/graph_partition.h"

#include <metis.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace grounded::cluster {

CsrGraph make_csr(int n, const std::vector<WeightedEdge>& edges, const std::vector<long>& vertex_weights) {
  CsrGraph g;
  g.n = std::max(n, 0);
  // Bucket by source vertex, sort each row, merge duplicates.
  std::vector<std::vector<std::pair<int, long>>> rows(static_cast<std::size_t>(g.n));
  for (const WeightedEdge& e : edges) {
    if (e.a < 0 || e.b < 0 || e.a >= n || e.b >= n || e.a == e.b) {
      throw std::invalid_argument("graph edge (" + std::to_string(e.a) + ", " + std::to_string(e.b) +
                                  ") is not between two distinct vertices of 0.." + std::to_string(n - 1));
    }
    if (e.weight <= 0 || e.weight > std::numeric_limits<idx_t>::max()) {
      throw std::invalid_argument("graph edge (" + std::to_string(e.a) + ", " + std::to_string(e.b) +
                                  ") has weight " + std::to_string(e.weight) + ", not in 1..2^31-1");
    }
    rows[e.a].emplace_back(e.b, e.weight);
    rows[e.b].emplace_back(e.a, e.weight);
  }
  g.adjncy.reserve(2 * edges.size());
  g.adjwgt.reserve(2 * edges.size());
  for (auto& row : rows) {
    std::sort(row.begin(), row.end());
    for (std::size_t i = 0; i < row.size();) {
      long w = 0;
      std::size_t j = i;
      for (; j < row.size() && row[j].first == row[i].first; ++j) w += row[j].second;
      g.adjncy.push_back(row[i].first);
      g.adjwgt.push_back(static_cast<idx_t>(std::min<long>(w, std::numeric_limits<idx_t>::max())));
      i = j;
    }
    g.xadj.push_back(static_cast<idx_t>(g.adjncy.size()));
    row = {};
  }
  if (!vertex_weights.empty() && static_cast<int>(vertex_weights.size()) != n) {
    throw std::invalid_argument("vertex_weights: need " + std::to_string(n) + " entries, got " +
                                std::to_string(vertex_weights.size()));
  }
  g.vwgt.assign(vertex_weights.begin(), vertex_weights.end());
  return g;
}

std::vector<int> partition_graph(const CsrGraph& g, int k, MetisScheme scheme, std::uint64_t seed) {
  static_assert(sizeof(idx_t) == sizeof(std::int32_t), "METIS built with 32-bit idx_t expected");
  const int n = g.n;
  k = std::clamp(k, 1, std::max(n, 1));
  std::vector<int> part(static_cast<std::size_t>(n), 0);
  if (n <= 1 || k == 1) return part;
  if (k == n) {  // one vertex per part: nothing to optimise
    for (int i = 0; i < n; ++i) part[i] = i;
    return part;
  }
  // METIS takes non-const pointers but does not write the graph; copy to be safe.
  std::vector<idx_t> xadj(g.xadj.begin(), g.xadj.end()), adjncy(g.adjncy.begin(), g.adjncy.end());
  std::vector<idx_t> adjwgt(g.adjwgt.begin(), g.adjwgt.end()), vwgt(g.vwgt.begin(), g.vwgt.end());
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = static_cast<idx_t>(seed % 2147483647u);
  options[METIS_OPTION_NUMBERING] = 0;
  idx_t nv = n, ncon = 1, nparts = k, objval = 0;
  std::vector<idx_t> out(static_cast<std::size_t>(n), 0);
  idx_t* vw = vwgt.empty() ? nullptr : vwgt.data();
  // An edgeless graph has empty adjncy; METIS still wants valid pointers.
  idx_t dummy = 0;
  idx_t* adjp = adjncy.empty() ? &dummy : adjncy.data();
  idx_t* wgtp = adjwgt.empty() ? &dummy : adjwgt.data();
  const int status = scheme == MetisScheme::recursive
                         ? METIS_PartGraphRecursive(&nv, &ncon, xadj.data(), adjp, vw, nullptr, wgtp,
                                                    &nparts, nullptr, nullptr, options, &objval, out.data())
                         : METIS_PartGraphKway(&nv, &ncon, xadj.data(), adjp, vw, nullptr, wgtp, &nparts,
                                               nullptr, nullptr, options, &objval, out.data());
  if (status != METIS_OK) throw std::runtime_error("METIS failed with status " + std::to_string(status));
  for (int i = 0; i < n; ++i) part[i] = static_cast<int>(out[i]);
  return part;
}

std::vector<int> partition_graph(int n, const std::vector<WeightedEdge>& edges, int k,
                                 MetisScheme scheme, std::uint64_t seed,
                                 const std::vector<long>& vertex_weights) {
  return partition_graph(make_csr(n, edges, vertex_weights), k, scheme, seed);
}

}  // namespace grounded::cluster
