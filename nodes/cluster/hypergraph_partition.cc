#include "nodes/cluster/hypergraph_partition.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <set>
#include <span>
#include <stdexcept>
#include <string>

#include "nodes/eval/rng.h"

namespace grounded::cluster {
namespace {

using eval::Rng;

// A sub-hypergraph on local vertex ids 0..n-1.
struct Local {
  int n = 0;
  std::vector<std::vector<int>> nets;
  std::vector<long> net_w;
  std::vector<long> vert_w;
  std::vector<std::vector<int>> nets_of;  // incident nets per vertex
};

void index_incidence(Local& g) {
  g.nets_of.assign(static_cast<std::size_t>(g.n), {});
  for (std::size_t e = 0; e < g.nets.size(); ++e) {
    for (int v : g.nets[e]) g.nets_of[v].push_back(static_cast<int>(e));
  }
}

long local_cut(const Local& g, const std::vector<char>& side) {
  long cut = 0;
  for (std::size_t e = 0; e < g.nets.size(); ++e) {
    const char s = side[g.nets[e][0]];
    for (int v : g.nets[e]) {
      if (side[v] != s) {
        cut += g.net_w[e];
        break;
      }
    }
  }
  return cut;
}

// Fiduccia-Mattheyses refinement of a bisection in place. max_w[s] bounds the
// weight of side s. Returns the final cut.
class Fm {
 public:
  Fm(const Local& g, std::vector<char>& side, const long max_w[2]) : g_(g), side_(side) {
    max_w_[0] = max_w[0];
    max_w_[1] = max_w[1];
    for (long w : g.vert_w) slack_ = std::max(slack_, w);
  }

  long run(int max_passes) {
    long cut = local_cut(g_, side_);
    if (!balanced_now()) return cut;
    for (int pass = 0; pass < max_passes; ++pass) {
      const long improvement = pass_once();
      cut -= improvement;
      if (improvement <= 0) break;
    }
    return cut;
  }

  // Greedy hypergraph growing (as PaToH's GHG): from side 0 = {seed}, move the
  // side-1 vertex of highest gain to side 0 until side 0 reaches target0, so
  // side 0 grows along the nets it already touches.
  void grow(int seed, long target0) {
    std::fill(side_.begin(), side_.end(), 1);
    side_[seed] = 0;
    setup();
    bucket_[0].clear();
    while (weight_[0] < target0 && !bucket_[1].empty()) move(bucket_[1].begin()->second);
  }

 private:
  // Pin counts per side, side weights, FM gains and buckets for the current sides.
  void setup() {
    const int n = g_.n;
    count_.assign(g_.nets.size(), {0, 0});
    for (std::size_t e = 0; e < g_.nets.size(); ++e) {
      for (int v : g_.nets[e]) ++count_[e][static_cast<int>(side_[v])];
    }
    weight_[0] = weight_[1] = 0;
    for (int v = 0; v < n; ++v) weight_[static_cast<int>(side_[v])] += g_.vert_w[v];
    gain_.assign(static_cast<std::size_t>(n), 0);
    locked_.assign(static_cast<std::size_t>(n), 0);
    for (auto& b : bucket_) b.clear();
    for (int v = 0; v < n; ++v) {
      const int s = side_[v];
      for (int e : g_.nets_of[v]) {
        if (count_[e][s] == 1) gain_[v] += g_.net_w[e];
        if (count_[e][1 - s] == 0) gain_[v] -= g_.net_w[e];
      }
      bucket_[s].insert({-gain_[v], v});
    }
  }

  bool balanced() const { return weight_[0] <= max_w_[0] && weight_[1] <= max_w_[1]; }

  bool balanced_now() {
    setup();
    return balanced();
  }

  // One pass; returns the cut reduction kept (>= 0). Moves may overshoot the
  // balance bound by one vertex weight (so that a strict bound still lets
  // vertices trade places), but only balanced prefixes are kept.
  long pass_once() {
    setup();
    std::vector<int> moved;
    long running = 0, best = 0;
    std::size_t best_len = 0;
    for (;;) {
      const int v = pick();
      if (v < 0) break;
      running += gain_[v];
      move(v);
      moved.push_back(v);
      if (running > best && balanced()) {
        best = running;
        best_len = moved.size();
      }
    }
    for (std::size_t i = moved.size(); i > best_len; --i) side_[moved[i - 1]] ^= 1;
    return best;
  }

  // Highest-gain free vertex whose move stays within the bound plus slack; -1 if none.
  int pick() {
    int best = -1;
    for (int s = 0; s < 2; ++s) {
      for (const auto& [neg_gain, v] : bucket_[s]) {
        if (weight_[1 - s] + g_.vert_w[v] > max_w_[1 - s] + slack_) continue;
        if (best < 0 || gain_[v] > gain_[best] || (gain_[v] == gain_[best] && v < best)) best = v;
        break;
      }
    }
    // Each side contributes its highest-gain vertex that fits on the other
    // side (with unit weights that is its top or nothing).
    return best;
  }

  void adjust(int u, long delta) {
    if (locked_[u] || delta == 0) return;
    auto& bucket = bucket_[static_cast<int>(side_[u])];
    bucket.erase({-gain_[u], u});
    gain_[u] += delta;
    bucket.insert({-gain_[u], u});
  }

  int only_pin_on(int e, int s) const {
    for (int u : g_.nets[e]) {
      if (side_[u] == s) return u;
    }
    return -1;
  }

  void move(int v) {
    const int from = side_[v], to = 1 - from;
    bucket_[from].erase({-gain_[v], v});
    locked_[v] = 1;
    for (int e : g_.nets_of[v]) {
      const long w = g_.net_w[e];
      if (count_[e][to] == 0) {
        for (int u : g_.nets[e]) adjust(u, w);
      } else if (count_[e][to] == 1) {
        adjust(only_pin_on(e, to), -w);
      }
      --count_[e][from];
      ++count_[e][to];
      side_[v] = static_cast<char>(to);
      if (count_[e][from] == 0) {
        for (int u : g_.nets[e]) adjust(u, -w);
      } else if (count_[e][from] == 1) {
        adjust(only_pin_on(e, from), w);
      }
      side_[v] = static_cast<char>(from);  // restored until all nets are updated
    }
    side_[v] = static_cast<char>(to);
    weight_[from] -= g_.vert_w[v];
    weight_[to] += g_.vert_w[v];
  }

  const Local& g_;
  std::vector<char>& side_;
  long max_w_[2];
  long slack_ = 0;
  long weight_[2] = {0, 0};
  std::vector<std::array<int, 2>> count_;
  std::vector<long> gain_;
  std::vector<char> locked_;
  std::set<std::pair<long, int>> bucket_[2];
};

// Random initial split: vertices in a seeded random order go to side 0 until
// it reaches its target weight.
std::vector<char> random_split(const Local& g, long target0, Rng& rng) {
  std::vector<int> order(static_cast<std::size_t>(g.n));
  std::iota(order.begin(), order.end(), 0);
  eval::shuffle(std::span<int>(order), rng);
  std::vector<char> side(static_cast<std::size_t>(g.n), 1);
  long w0 = 0;
  for (int v : order) {
    if (w0 >= target0) break;
    side[v] = 0;
    w0 += g.vert_w[v];
  }
  return side;
}

std::vector<char> bisect(const Local& g, int k0, int k, const HypergraphPartitionOptions& o, Rng& rng) {
  const long total = std::accumulate(g.vert_w.begin(), g.vert_w.end(), 0L);
  const double t0 = static_cast<double>(total) * k0 / k;
  const double t1 = static_cast<double>(total) - t0;
  const long max_w[2] = {std::max(static_cast<long>(std::ceil(t0)), static_cast<long>((1.0 + o.imbalance) * t0)),
                         std::max(static_cast<long>(std::ceil(t1)), static_cast<long>((1.0 + o.imbalance) * t1))};
  std::vector<char> best;
  long best_cut = 0;
  for (int s = 0; s < std::max(1, o.starts); ++s) {
    // Even starts grow greedily from a random vertex, odd ones are random splits.
    const long target0 = static_cast<long>(std::llround(t0));
    std::vector<char> side;
    if (s % 2 == 0) {
      side.assign(static_cast<std::size_t>(g.n), 1);
      Fm(g, side, max_w).grow(static_cast<int>(eval::uniform_below(rng, static_cast<std::uint64_t>(g.n))), target0);
    } else {
      side = random_split(g, target0, rng);
    }
    const long cut = Fm(g, side, max_w).run(o.max_passes);
    if (best.empty() || cut < best_cut) {
      best = side;
      best_cut = cut;
    }
  }
  return best;
}

// Restricts g to the vertices with side == s; nets cut by the bisection are dropped.
Local restrict(const Local& g, const std::vector<char>& side, int s, std::vector<int>& ids) {
  std::vector<int> local(static_cast<std::size_t>(g.n), -1);
  Local out;
  std::vector<int> new_ids;
  for (int v = 0; v < g.n; ++v) {
    if (side[v] == s) {
      local[v] = out.n++;
      out.vert_w.push_back(g.vert_w[v]);
      new_ids.push_back(ids[v]);
    }
  }
  for (std::size_t e = 0; e < g.nets.size(); ++e) {
    bool inside = true;
    for (int v : g.nets[e]) inside = inside && side[v] == s;
    if (!inside) continue;
    std::vector<int> pins;
    for (int v : g.nets[e]) pins.push_back(local[v]);
    out.nets.push_back(std::move(pins));
    out.net_w.push_back(g.net_w[e]);
  }
  index_incidence(out);
  ids = std::move(new_ids);
  return out;
}

void recurse(const Local& g, std::vector<int> ids, int k, int first_part,
             const HypergraphPartitionOptions& o, Rng& rng, std::vector<int>& part) {
  if (k <= 1 || g.n <= 1) {
    for (int id : ids) part[id] = first_part;
    return;
  }
  const int k0 = k / 2;
  const std::vector<char> side = bisect(g, k0, k, o, rng);
  std::vector<int> ids0 = ids, ids1 = ids;
  const Local g0 = restrict(g, side, 0, ids0);
  const Local g1 = restrict(g, side, 1, ids1);
  recurse(g0, std::move(ids0), k0, first_part, o, rng, part);
  recurse(g1, std::move(ids1), k - k0, first_part + k0, o, rng, part);
}

}  // namespace

long cut_weight(const Hypergraph& h, const std::vector<int>& part) {
  long cut = 0;
  for (std::size_t e = 0; e < h.nets.size(); ++e) {
    if (h.nets[e].empty()) continue;
    const int p = part[h.nets[e][0]];
    for (int v : h.nets[e]) {
      if (part[v] != p) {
        cut += h.net_weights.empty() ? 1 : h.net_weights[e];
        break;
      }
    }
  }
  return cut;
}

std::vector<int> partition_hypergraph(const Hypergraph& h, int k, const HypergraphPartitionOptions& o) {
  const int n = h.num_vertices;
  if (n < 0) throw std::invalid_argument("hypergraph: negative vertex count");
  if (!h.net_weights.empty() && h.net_weights.size() != h.nets.size()) {
    throw std::invalid_argument("hypergraph: net_weights has " + std::to_string(h.net_weights.size()) +
                                " entries for " + std::to_string(h.nets.size()) + " nets");
  }
  if (!h.vertex_weights.empty() && static_cast<int>(h.vertex_weights.size()) != n) {
    throw std::invalid_argument("hypergraph: vertex_weights has " + std::to_string(h.vertex_weights.size()) +
                                " entries for " + std::to_string(n) + " vertices");
  }
  Local g;
  g.n = n;
  g.vert_w = h.vertex_weights.empty() ? std::vector<long>(static_cast<std::size_t>(n), 1) : h.vertex_weights;
  for (std::size_t e = 0; e < h.nets.size(); ++e) {
    const long w = h.net_weights.empty() ? 1 : h.net_weights[e];
    if (w < 0) throw std::invalid_argument("hypergraph: net " + std::to_string(e) + " has negative weight");
    for (int v : h.nets[e]) {
      if (v < 0 || v >= n) {
        throw std::invalid_argument("hypergraph: net " + std::to_string(e) + " has pin " + std::to_string(v) +
                                    " outside 0.." + std::to_string(n - 1));
      }
    }
    if (h.nets[e].size() < 2 || w == 0) continue;  // cannot be cut
    g.nets.push_back(h.nets[e]);
    g.net_w.push_back(w);
  }
  for (long w : g.vert_w) {
    if (w < 0) throw std::invalid_argument("hypergraph: negative vertex weight");
  }
  index_incidence(g);
  std::vector<int> part(static_cast<std::size_t>(n), 0);
  if (n == 0) return part;
  std::vector<int> ids(static_cast<std::size_t>(n));
  std::iota(ids.begin(), ids.end(), 0);
  Rng rng(o.seed);
  recurse(g, std::move(ids), std::clamp(k, 1, n), 0, o, rng, part);
  return part;
}

}  // namespace grounded::cluster
