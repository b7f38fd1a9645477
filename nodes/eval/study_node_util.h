// Shared by the adapters of chapter 5's follow-up studies (eval.Experience,
// eval.Robustness): their common parameters, the combinations' similarity
// matrices gathered into cluster::CombinationData with one object list, the
// truth as class codes per object, and the scoring of a categorisation.
// The learning (nodes/cluster/subset_categorisation.h) gets the data only;
// the truth stays here, in the eval family, for drawing the experimenter's
// object subsets and for scoring. Engine-facing: include only from *_node.cc.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/node.h"
#include "nodes/cluster/subset_categorisation.h"
#include "nodes/data/cluster_node_util.h"
#include "nodes/data/run_threads.h"
#include "nodes/data/signals.h"
#include "nodes/data/signals_node_util.h"
#include "nodes/eval/agreement.h"
#include "nodes/eval/information.h"
#include "nodes/eval/rng.h"

namespace grounded::eval::study {

// The parameters of the categorisation framework, with chapter 5's values (as
// graphs/parts/ch5_categorise.yaml and ch5_multimodal.yaml's consensus).
inline void add_framework_params(Contract& c) {
  c.param_float("alpha", 0.995, "normalised cut: a split is accepted when its Ncut is below alpha", 1e-12, 1e12)
      .param_float("beta", 0.40, "normalised cut: a part is split again only if it holds >= beta of the items", 0.0,
                   1.0)
      .param_int("categories_min", 2, "X-means lower bound on the categories of one combination", 1, 100000)
      .param_int("categories_max", 4, "X-means upper bound on the categories of one combination", 1, 100000)
      .param_int("consensus_k_min", 2, "smallest number of consensus clusters tried", 1, 100000)
      .param_int("consensus_k_max", 10, "largest number of consensus clusters tried", 1, 100000)
      .param_bool("skip_single_cluster", true, "consensus leaves out one-cluster categorisations (cluster.Consensus)")
      .param_int("seed", -1, "seed of the draws and of the learning; -1 derives it from the graph seed and node id", -1,
                 9.0e18)
      .check_not_below("categories_max", "categories_min")
      .check_not_below("consensus_k_max", "consensus_k_min");
}

inline cluster::StudyOptions framework_options(const Context& ctx, std::uint64_t seed) {
  cluster::StudyOptions o;
  o.categorise.ncut.alpha = ctx.param<double>("alpha");
  o.categorise.ncut.beta = ctx.param<double>("beta");
  o.categorise.k_min = ctx.param<int>("categories_min");
  o.categorise.k_max = ctx.param<int>("categories_max");
  o.unify.consensus.k_min = ctx.param<int>("consensus_k_min");
  o.unify.consensus.k_max = ctx.param<int>("consensus_k_max");
  o.unify.consensus.seed = seed;
  o.unify.skip_single_cluster = ctx.param<bool>("skip_single_cluster");
  o.seed = seed;
  return o;
}

// A combination's name: its stream's name after the first '.'
// ("similarity.drop_block/audio" -> "drop_block/audio"), or the whole name.
inline std::string combination_name(const std::string& stream) {
  const auto dot = stream.find('.');
  return dot == std::string::npos ? stream : stream.substr(dot + 1);
}

struct Inputs {
  std::vector<cluster::CombinationData> data;
  std::vector<std::string> objects;  // first appearance over the combinations, in wiring order
  std::vector<int> truth;            // class code per object
  std::vector<std::string> classes;  // class names, sorted (the codes index them)
};

// matrices[i]: the latest SimilarityMatrix of input #i (named by `names[i]`).
// Throws std::invalid_argument for a cost matrix, an object without truth.
inline Inputs gather(const std::vector<Packet>& matrices, const std::vector<std::string>& names,
                     const data::TruthLabels& truth) {
  Inputs in;
  std::map<std::string, int> index;
  for (size_t i = 0; i < matrices.size(); ++i) {
    const auto& s = matrices[i].get<data::SimilarityMatrix>();
    if (s.kind != "similarity")
      throw std::invalid_argument(names[i] + ": holds " + s.kind + " values; the framework needs similarities");
    cluster::CombinationData d;
    d.name = combination_name(names[i]);
    d.similarity = s.values;
    for (const auto& item : s.items) {
      const auto [it, fresh] = index.emplace(data::object_of(item), int(in.objects.size()));
      if (fresh) in.objects.push_back(it->first);
      d.object_of.push_back(it->second);
    }
    in.data.push_back(std::move(d));
  }
  const data::MatchedTruth m =
      data::match_truth(data::Labels{in.objects, std::vector<int>(in.objects.size(), 0)}, truth);
  in.truth = m.truth;
  in.classes = m.classes;
  return in;
}

inline int clusters_of(const std::vector<int>& labels) {
  std::set<int> c;
  for (int l : labels)
    if (l >= 0) c.insert(l);
  return int(c.size());
}

// The objects a categorisation gets wrong (each cluster named by its majority class), by name.
inline std::vector<std::string> misclassified_names(const std::vector<int>& labels, const Inputs& in) {
  std::vector<std::string> out;
  for (int i : misclassified(in.truth, labels).items) out.push_back(in.objects[size_t(i)]);
  return out;
}

// A categorisation's figures against the truth, over the objects it labels.
inline nlohmann::json score_json(const std::vector<int>& labels, const Inputs& in) {
  nlohmann::json by_object = nlohmann::json::object();
  for (size_t o = 0; o < labels.size(); ++o)
    if (labels[o] >= 0) by_object[in.objects[o]] = labels[o];
  const auto wrong = misclassified_names(labels, in);
  return {{"information_gain", information_gain(in.truth, labels)},
          {"clusters", clusters_of(labels)},
          {"misclassified", wrong},
          {"misclassified_count", wrong.size()},
          {"labels", by_object}};
}

// A categorisation read from a run (Labels or io.ReadCsv's item,label Matrix),
// as labels over in.objects (-1 for objects it does not name).
inline std::vector<int> labels_over_objects(const Packet& p, const Inputs& in, const std::string& port) {
  const data::Labels l = data::labels_of(p, port);
  std::map<std::string, int> by_name;
  for (size_t i = 0; i < l.items.size() && i < l.labels.size(); ++i) by_name[l.items[i]] = l.labels[i];
  std::vector<int> out;
  for (const auto& o : in.objects) {
    const auto it = by_name.find(o);
    out.push_back(it == by_name.end() ? -1 : it->second);
  }
  return out;
}

// Seeds of a study's independent parts, drawn from the node's seed.
struct Seeds {
  std::uint64_t learning, first_draws, second_draws;
};
inline Seeds seeds(const Context& ctx) {
  Rng rng(data::seed_param(ctx));
  const std::uint64_t learning = rng(), first = rng(), second = rng();
  return {learning, first, second};
}

// A study's shared state: its data, seeds, the framework's options, and the
// framework run on all the data in recorded order ("the full result").
struct Study {
  Inputs in;
  Seeds seeds;
  cluster::StudyOptions options;
  cluster::ParallelFor parallel;
  cluster::StudyRun full;

  int objects() const { return int(in.objects.size()); }
  std::vector<cluster::StudyRun> runs(const cluster::RunSubsets& subsets) const {
    return cluster::run_categorisations(in.data, objects(), subsets, options, parallel);
  }
};

inline Study start_study(const Context& ctx, Inputs in) {
  Study st{std::move(in), seeds(ctx), {}, on_run_threads(ctx), {}};
  st.options = framework_options(ctx, st.seeds.learning);
  st.full = st.runs({cluster::all_interactions(st.in.data)})[0];
  return st;
}

// The full run's unified categorisation scored, with its method and p, and
// whether it is the run's own (`reference`, when it came).
inline nlohmann::json full_unified_json(const Study& st, const Packet& reference) {
  nlohmann::json j = score_json(st.full.unified.labels, st.in);
  j["method"] = cluster::to_string(st.full.unified.method);
  j["k"] = st.full.unified.k;
  if (!reference.empty())
    j["matches_reference"] = same_partition(labels_over_objects(reference, st.in, "reference"), st.full.unified.labels);
  return j;
}

// The inputs every study node has: the combinations' matrices, the truth, and the
// run's own unified categorisation to check the full run against.
inline void add_study_inputs(Contract& c) {
  c.input_many("similarity", "SimilarityMatrix",
               "one all-pairs similarity matrix per behaviour-modality combination, items <object>/<trial>; named by "
               "its stream after the first '.' (similarity.drop_block/audio)")
      .input("truth", "TruthLabels", "human class of each object")
      .optional_input("reference", "Any",
                      "the unified categorisation the run found (Labels or an item,label Matrix): checked against "
                      "this node's run on all the data");
}

// Base of the study nodes: keeps the latest packet of every input and, at end
// of stream, gathers them, runs the framework on all the data and hands the
// Study to run().
class StudyNode : public Node {
 public:
  Status process(Context& ctx) override {
    matrices_.resize(ctx.input_count("similarity"));
    for (size_t i = 0; i < matrices_.size(); ++i)
      if (ctx.has("similarity", i)) matrices_[i] = ctx.packet("similarity", i);
    for (const auto& port : single_ports_)
      if (ctx.wired(port) && ctx.has(port)) latest_[port] = ctx.packet(port);
    return {};
  }

  Status close(Context& ctx) override {
    if (latest("truth").empty()) return node_error(ctx, "input 'truth' carried no labels");
    std::vector<std::string> names;
    for (size_t i = 0; i < ctx.input_count("similarity"); ++i) {
      names.push_back(ctx.input_stream("similarity", i));
      if (i >= matrices_.size() || matrices_[i].empty())
        return node_error(ctx, "input 'similarity' #" + std::to_string(i) + " (" + names.back() + ") carried no matrix");
    }
    return data::guarded(ctx, "", [&]() -> Status {
      Inputs in = gather(matrices_, names, latest("truth").get<data::TruthLabels>());
      matrices_.clear();  // the study holds its own copies
      return run(ctx, start_study(ctx, std::move(in)));
    });
  }

 protected:
  // The inputs besides `similarity` that the node reads (truth, reference, ...).
  explicit StudyNode(std::vector<std::string> single_ports) : single_ports_(std::move(single_ports)) {}
  // The study proper, after the full run; may throw std::invalid_argument
  // (reported naming the node).
  virtual Status run(Context& ctx, const Study& st) = 0;
  // The latest packet of input `port`; empty if it carried none or is not wired.
  const Packet& latest(const std::string& port) const {
    static const Packet kNone;
    const auto it = latest_.find(port);
    return it == latest_.end() ? kNone : it->second;
  }

 private:
  std::vector<std::string> single_ports_;
  std::vector<Packet> matrices_;
  std::map<std::string, Packet> latest_;
};

}  // namespace grounded::eval::study
