#include "nodes/cluster/consensus.h"

#include <algorithm>
#include <optional>
#include <cmath>
#include <stdexcept>

#include "nodes/eval/contingency.h"
#include "nodes/eval/information.h"
#include "nodes/eval/rng.h"

namespace grounded::cluster {
namespace {

// The labellings as hyperedges over the "active" objects (labelled at least once).
struct Ensemble {
  int n = 0;                                // objects
  std::vector<int> active;                  // object ids labelled by some labelling
  std::vector<int> local;                   // object -> index in active, or -1
  std::vector<std::vector<int>> clusters;   // members (active indices) of every cluster
};

// Graphs that do not depend on p, built once per consensus() call.
struct Graphs {
  std::optional<CsrGraph> coassociation;  // CSPA
  std::optional<CsrGraph> meta;           // MCLA
};

Ensemble build(const std::vector<std::vector<int>>& labelings) {
  Ensemble e;
  e.n = static_cast<int>(labelings[0].size());
  e.local.assign(static_cast<std::size_t>(e.n), -1);
  for (int i = 0; i < e.n; ++i) {
    for (const auto& l : labelings) {
      if (l[i] >= 0) {
        e.local[i] = static_cast<int>(e.active.size());
        e.active.push_back(i);
        break;
      }
    }
  }
  for (const auto& l : labelings) {
    std::vector<int> canon = l;
    const int k = eval::relabel_by_first_appearance(canon);
    std::vector<std::vector<int>> members(static_cast<std::size_t>(k));
    for (int i = 0; i < e.n; ++i) {
      if (canon[i] >= 0) members[canon[i]].push_back(e.local[i]);
    }
    for (auto& m : members) e.clusters.push_back(std::move(m));
  }
  return e;
}

std::vector<int> to_objects(const Ensemble& e, const std::vector<int>& part) {
  std::vector<int> labels(static_cast<std::size_t>(e.n), -1);
  for (std::size_t a = 0; a < e.active.size(); ++a) labels[e.active[a]] = part[a];
  eval::relabel_by_first_appearance(labels);
  return labels;
}

CsrGraph coassociation_graph(const Ensemble& e) {
  const auto m = static_cast<Eigen::Index>(e.active.size());
  // Co-association counts; upper triangle only.
  Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic> together =
      Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic>::Zero(m, m);
  for (const auto& c : e.clusters) {
    for (std::size_t a = 0; a < c.size(); ++a) {
      for (std::size_t b = a + 1; b < c.size(); ++b) {
        ++together(std::min(c[a], c[b]), std::max(c[a], c[b]));
      }
    }
  }
  std::vector<WeightedEdge> edges;
  for (Eigen::Index j = 0; j < m; ++j) {
    for (Eigen::Index i = 0; i < j; ++i) {
      if (together(i, j) > 0) edges.push_back({static_cast<int>(i), static_cast<int>(j), together(i, j)});
    }
  }
  return make_csr(static_cast<int>(m), edges);
}

std::vector<int> cspa(const Ensemble& e, Graphs& graphs, int k, const ConsensusOptions& o) {
  if (!graphs.coassociation) graphs.coassociation = coassociation_graph(e);
  return partition_graph(*graphs.coassociation, k, o.metis, o.seed);
}

std::vector<int> hgpa(const Ensemble& e, int k, const ConsensusOptions& o) {
  Hypergraph h;
  h.num_vertices = static_cast<int>(e.active.size());
  h.nets = e.clusters;
  return partition_hypergraph(h, k, {.imbalance = o.hgpa_imbalance, .seed = o.seed});
}

std::vector<std::vector<int>> clusters_of_objects(const Ensemble& e) {
  std::vector<std::vector<int>> clusters_of(e.active.size());
  for (std::size_t j = 0; j < e.clusters.size(); ++j) {
    for (int a : e.clusters[j]) clusters_of[a].push_back(static_cast<int>(j));
  }
  return clusters_of;
}

// Meta-graph of the clusters, binary Jaccard weights scaled by 10^4.
CsrGraph meta_graph(const Ensemble& e) {
  const int c = static_cast<int>(e.clusters.size());
  const std::vector<std::vector<int>> clusters_of = clusters_of_objects(e);
  Eigen::MatrixXi inter = Eigen::MatrixXi::Zero(c, c);
  for (const auto& cs : clusters_of) {
    for (std::size_t x = 0; x < cs.size(); ++x) {
      for (std::size_t y = x + 1; y < cs.size(); ++y) ++inter(cs[x], cs[y]);
    }
  }
  std::vector<WeightedEdge> edges;
  for (int a = 0; a < c; ++a) {
    for (int b = a + 1; b < c; ++b) {
      if (inter(a, b) == 0) continue;
      const double uni = static_cast<double>(e.clusters[a].size() + e.clusters[b].size() - inter(a, b));
      const long w = std::lround(1e4 * inter(a, b) / uni);
      if (w > 0) edges.push_back({a, b, w});
    }
  }
  return make_csr(c, edges);
}

std::vector<int> mcla(const Ensemble& e, Graphs& graphs, int k, const ConsensusOptions& o) {
  if (!graphs.meta) graphs.meta = meta_graph(e);
  const int c = static_cast<int>(e.clusters.size());
  const int m = static_cast<int>(e.active.size());
  const std::vector<std::vector<int>> clusters_of = clusters_of_objects(e);
  const std::vector<int> meta = partition_graph(*graphs.meta, k, o.metis, o.seed);
  const int parts = c == 0 ? 0 : *std::max_element(meta.begin(), meta.end()) + 1;
  std::vector<double> meta_size(static_cast<std::size_t>(parts), 0.0);
  for (int j = 0; j < c; ++j) meta_size[meta[j]] += 1.0;

  // Association of each object with each meta-cluster = mean of the member
  // indicators; argmax, ties broken at random (seeded), as the paper.
  eval::Rng rng(o.seed);
  std::vector<int> part(static_cast<std::size_t>(m), 0);
  std::vector<double> assoc(static_cast<std::size_t>(parts));
  std::vector<int> tied;
  for (int a = 0; a < m; ++a) {
    std::fill(assoc.begin(), assoc.end(), 0.0);
    std::vector<int> hits(static_cast<std::size_t>(parts), 0);
    for (int j : clusters_of[a]) ++hits[meta[j]];
    double best = -1.0;
    tied.clear();
    for (int p = 0; p < parts; ++p) {
      const double v = meta_size[p] > 0.0 ? hits[p] / meta_size[p] : 0.0;
      if (v > best) {
        best = v;
        tied.assign(1, p);
      } else if (v == best) {
        tied.push_back(p);
      }
    }
    part[a] = tied.size() == 1 ? tied[0]
                               : tied[eval::uniform_below(rng, static_cast<std::uint64_t>(tied.size()))];
  }
  return part;
}

void check(const std::vector<std::vector<int>>& labelings, const ConsensusOptions& o) {
  if (labelings.empty()) throw std::invalid_argument("labelings: need at least one labelling");
  for (std::size_t q = 1; q < labelings.size(); ++q) {
    if (labelings[q].size() != labelings[0].size()) {
      throw std::invalid_argument("labelings: labelling " + std::to_string(q) + " has " +
                                  std::to_string(labelings[q].size()) + " objects, labelling 0 has " +
                                  std::to_string(labelings[0].size()));
    }
  }
  if (o.k_min < 1) throw std::invalid_argument("k_min: must be >= 1, got " + std::to_string(o.k_min));
  if (o.k_max < o.k_min) {
    throw std::invalid_argument("k_max: must be >= k_min (" + std::to_string(o.k_min) + "), got " +
                                std::to_string(o.k_max));
  }
  if (o.methods.empty()) throw std::invalid_argument("methods: need at least one of cspa, hgpa, mcla");
}

std::vector<int> run_method(const Ensemble& e, Graphs& graphs, ConsensusMethod method, int k,
                            const ConsensusOptions& o) {
  switch (method) {
    case ConsensusMethod::cspa: return to_objects(e, cspa(e, graphs, k, o));
    case ConsensusMethod::hgpa: return to_objects(e, hgpa(e, k, o));
    case ConsensusMethod::mcla: return to_objects(e, mcla(e, graphs, k, o));
  }
  return {};
}

}  // namespace

ConsensusMethod parse_consensus_method(const std::string& name) {
  if (name == "cspa") return ConsensusMethod::cspa;
  if (name == "hgpa") return ConsensusMethod::hgpa;
  if (name == "mcla") return ConsensusMethod::mcla;
  throw std::invalid_argument("methods: unknown method '" + name + "' (expected cspa, hgpa or mcla)");
}

const char* to_string(ConsensusMethod m) {
  switch (m) {
    case ConsensusMethod::cspa: return "cspa";
    case ConsensusMethod::hgpa: return "hgpa";
    case ConsensusMethod::mcla: return "mcla";
  }
  return "?";
}

double average_nmi(const std::vector<int>& labels, const std::vector<std::vector<int>>& labelings,
                   bool weight_by_labelled) {
  double sum = 0.0, weights = 0.0;
  for (const auto& l : labelings) {
    const eval::Contingency c = eval::contingency(labels, l, "labels", "labelling");
    const double w = weight_by_labelled ? c.total : 1.0;
    sum += w * eval::nmi(c, eval::NmiNormalization::geometric);
    weights += w;
  }
  return weights > 0.0 ? sum / weights : 0.0;
}

std::vector<int> consensus_candidate(const std::vector<std::vector<int>>& labelings,
                                     ConsensusMethod method, int k, const ConsensusOptions& o) {
  check(labelings, o);
  Graphs graphs;
  return run_method(build(labelings), graphs, method, k, o);
}

ConsensusResult consensus(const std::vector<std::vector<int>>& labelings, const ConsensusOptions& o) {
  check(labelings, o);
  const Ensemble e = build(labelings);
  Graphs graphs;
  ConsensusResult r;
  const int k_hi = std::min(o.k_max, std::max(1, static_cast<int>(e.active.size())));
  bool have = false;
  for (int k = std::min(o.k_min, k_hi); k <= k_hi; ++k) {
    for (ConsensusMethod method : o.methods) {
      ConsensusCandidate c;
      c.method = method;
      c.k = k;
      c.labels = run_method(e, graphs, method, k, o);
      c.anmi = average_nmi(c.labels, labelings, o.weight_anmi_by_labelled);
      if (!have || c.anmi > r.anmi) {
        have = true;
        r.labels = c.labels;
        r.anmi = c.anmi;
        r.method = method;
        r.k = k;
      }
      r.candidates.push_back(std::move(c));
    }
  }
  r.clusters = r.labels.empty() ? 0 : *std::max_element(r.labels.begin(), r.labels.end()) + 1;
  return r;
}

bool splits_items(const std::vector<int>& labeling) {
  int first = -1;
  for (int c : labeling) {
    if (c < 0) continue;
    if (first < 0) first = c;
    else if (c != first) return true;
  }
  return false;
}

bool any_splits(const std::vector<std::vector<int>>& labelings) {
  return std::any_of(labelings.begin(), labelings.end(), splits_items);
}

std::vector<std::size_t> splitting_labelings(const std::vector<std::vector<int>>& labelings) {
  std::vector<std::size_t> out;
  for (std::size_t q = 0; q < labelings.size(); ++q)
    if (splits_items(labelings[q])) out.push_back(q);
  if (out.empty()) {
    for (std::size_t q = 0; q < labelings.size(); ++q) out.push_back(q);
  }
  return out;
}

std::vector<std::vector<int>> labelings_from_matrix(const Eigen::MatrixXd& m) {
  std::vector<std::vector<int>> out(static_cast<std::size_t>(m.cols()),
                                    std::vector<int>(static_cast<std::size_t>(m.rows()), -1));
  for (Eigen::Index c = 0; c < m.cols(); ++c) {
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
      const double v = m(r, c);
      if (std::isnan(v) || v < 0.0) continue;
      if (!std::isfinite(v) || v != std::floor(v) || v > 2147483647.0) {
        throw std::invalid_argument("labelings: non-integer value " + std::to_string(v) + " at row " +
                                    std::to_string(r) + ", column " + std::to_string(c));
      }
      out[c][r] = static_cast<int>(v);
    }
  }
  return out;
}

}  // namespace grounded::cluster
