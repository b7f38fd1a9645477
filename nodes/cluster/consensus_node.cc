// cluster.Consensus: supra-consensus of several labellings (CSPA, HGPA, MCLA;
// nodes/cluster/consensus.h), from a LabelSet or from a user's CSV read with
// io.ReadCsv (items x labellings, a negative cell = missing).
#include <map>

#include "engine/registry.h"
#include "nodes/cluster/consensus.h"
#include "nodes/data/signals_node_util.h"
#include "nodes/data/table.h"

namespace grounded::cluster {

class ConsensusNode : public Node {
 public:
  static Contract contract() {
    return Contract("cluster.Consensus",
                    "Consensus of several labellings of the same items (Strehl & Ghosh 2002 CSPA/HGPA/MCLA)")
        .input_many("labelings", "Any",
                    "one or more streams (a list or a pattern such as \"categories_*\"): each a Labels (one "
                    "labelling, named by its stream), a LabelSet, or a Matrix with one labelling per column (items x "
                    "labellings; negative = missing). Items are matched by name; an item a labelling lacks is missing")
        .output("labels", "Labels", "consensus cluster of each item (-1 if no labelling labels it)")
        .output("anmi", "Matrix",
                "average NMI of every candidate: rows are methods, columns k = k_min.. (up to k_max or the item count)")
        .output("method", "Text", "the consensus function whose labelling won: cspa, hgpa or mcla")
        .param_int("k_min", 2,
                   "smallest number of consensus clusters tried (1 when no labelling splits the items: nothing "
                   "supports a cut)",
                   1, 100000)
        .param_int("k_max", 10, "largest number of consensus clusters tried", 1, 100000)
        .check_not_below("k_max", "k_min")
        .param_list("methods", ParamKind::StringList, nlohmann::json{"cspa", "hgpa", "mcla"},
                    "consensus functions to try: cspa, hgpa, mcla")
        .param_int("seed", -1, "partitioner seed; -1 derives it from the graph seed and node id", -1, 9.0e18)
        .param_bool("skip_single_cluster", true,
                    "leave out labellings that put every item in one cluster: they say nothing about how to split, "
                    "and with NMI(constant, constant) = 1 they reward a one-cluster consensus (unless all are such)");
  }

  // Labellings may arrive on different streams at different times: gather them, decide at the end.
  Status process(Context& ctx) override {
    for (size_t i = 0; i < ctx.input_count("labelings"); ++i) {
      if (!ctx.has("labelings", i)) continue;
      Status s = add(ctx, ctx.packet("labelings", i), ctx.input_stream("labelings", i));
      if (!s) return s;
    }
    return {};
  }

  Status close(Context& ctx) override {
    if (labelings_.empty()) return {};
    return data::guarded(ctx, "", [&]() -> Status {
      for (auto& l : labelings_) l.resize(items_.size(), -1);  // items first seen in a later labelling
      std::vector<size_t> keep(labelings_.size());
      for (size_t q = 0; q < keep.size(); ++q) keep[q] = q;
      if (ctx.param<bool>("skip_single_cluster")) keep = splitting_labelings(labelings_);
      std::vector<std::vector<int>> used;
      std::vector<std::string> used_names, skipped;
      for (size_t q = 0, k = 0; q < labelings_.size(); ++q) {
        if (k < keep.size() && keep[k] == q) {
          used.push_back(labelings_[q]);
          used_names.push_back(names_[q]);
          ++k;
        } else {
          skipped.push_back(names_[q]);
        }
      }
      ConsensusOptions options;
      options.k_min = ctx.param<int>("k_min");
      options.k_max = ctx.param<int>("k_max");
      // Inputs that all put every item in one cluster support no split: every candidate of two
      // clusters or more would score ANMI 0 and the first would win, an arbitrary cut.
      if (options.k_min > 1 && !any_splits(used)) {
        ctx.note("no labelling splits the items (all " + std::to_string(used.size()) +
                 " put every item in one cluster): the consensus is one cluster, below k_min = " +
                 std::to_string(options.k_min));
        options.k_min = options.k_max = 1;
      }
      options.methods.clear();
      for (const auto& m : ctx.param<std::vector<std::string>>("methods"))
        options.methods.push_back(parse_consensus_method(m));
      options.seed = data::seed_param(ctx);
      const ConsensusResult r = consensus(used, options);

      ctx.emit("labels", data::Labels{any_named_ ? items_ : std::vector<std::string>{}, r.labels});
      ctx.emit("anmi", anmi_table(r, options));
      ctx.emit("method", data::Text{to_string(r.method)});
      nlohmann::json candidates = nlohmann::json::array();
      for (const auto& c : r.candidates)
        candidates.push_back({{"method", to_string(c.method)}, {"k", c.k}, {"anmi", c.anmi}});
      ctx.result() = {{"method", to_string(r.method)}, {"k", r.k},         {"clusters", r.clusters},
                      {"anmi", r.anmi},                {"labelings", used.size()},
                      {"labeling_names", used_names},  {"skipped_single_cluster", skipped},
                      {"items", r.labels.size()},      {"candidates", candidates}};
      return {};
    });
  }

 private:
  // Appends the labellings of one packet, aligning its items with those seen so far by name
  // (unnamed items are positional).
  Status add(Context& ctx, const Packet& p, const std::string& stream) {
    std::vector<std::vector<int>> labelings;
    std::vector<std::string> items, names;
    if (p.holds<data::LabelSet>()) {
      const auto& s = p.get<data::LabelSet>();
      labelings = s.labelings, items = s.items, names = s.names;
    } else if (p.holds<data::Table>()) {
      const auto& t = p.get<data::Table>();
      labelings = labelings_from_matrix(t.values), items = t.rows, names = t.columns;
    } else if (p.holds<data::Labels>()) {
      const auto& l = p.get<data::Labels>();
      labelings = {l.labels}, items = l.items, names = {stream};
    } else {
      return node_error(ctx, "labelings: expects Labels, a LabelSet or a Matrix, got " + p.type().name);
    }
    any_named_ = any_named_ || !items.empty();
    for (size_t q = 0; q < labelings.size(); ++q) {
      const std::string name = q < names.size() ? names[q] : stream + "#" + std::to_string(q);
      if (!items.empty() && labelings[q].size() != items.size())
        return node_error(ctx, "labelings: labelling '" + name + "' has " + std::to_string(labelings[q].size()) +
                                   " labels for " + std::to_string(items.size()) + " items");
      std::vector<int> aligned(items_.size(), -1);
      for (size_t i = 0; i < labelings[q].size(); ++i) {
        const std::string item = items.empty() ? std::to_string(i) : items[i];
        auto [it, fresh] = index_.emplace(item, items_.size());
        if (fresh) items_.push_back(item), aligned.push_back(-1);
        aligned[it->second] = labelings[q][i];
      }
      labelings_.push_back(std::move(aligned));
      names_.push_back(name);
    }
    return {};
  }

  std::vector<std::string> items_, names_;
  std::map<std::string, size_t> index_;
  std::vector<std::vector<int>> labelings_;
  bool any_named_ = false;

  // methods x k, for the k actually tried (consensus() caps k at the number of
  // labelled items).
  static data::Table anmi_table(const ConsensusResult& r, const ConsensusOptions& o) {
    data::Table t;
    int k_lo = o.k_min, k_hi = 0;
    for (const auto& c : r.candidates) k_lo = std::min(k_lo, c.k), k_hi = std::max(k_hi, c.k);
    t.values = Eigen::MatrixXd::Zero(Eigen::Index(o.methods.size()), std::max(0, k_hi - k_lo + 1));
    for (const auto m : o.methods) t.rows.push_back(to_string(m));
    for (int k = k_lo; k <= k_hi; ++k) t.columns.push_back("k=" + std::to_string(k));
    for (const auto& c : r.candidates)
      for (size_t m = 0; m < o.methods.size(); ++m)
        if (o.methods[m] == c.method) t.values(Eigen::Index(m), c.k - k_lo) = c.anmi;
    return t;
  }
};
GROUNDED_REGISTER_NODE(ConsensusNode);

}  // namespace grounded::cluster
