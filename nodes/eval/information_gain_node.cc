// eval.InformationGain: information gain of a categorisation against human
// labels, with the label-shuffle baseline and the misclassified objects
// (Griffith 2011, §5.3; nodes/eval/information.h, shuffle_baseline.h,
// agreement.h).
#include "engine/registry.h"
#include "nodes/data/cluster_node_util.h"
#include "nodes/eval/agreement.h"
#include "nodes/eval/information.h"
#include "nodes/eval/shuffle_baseline.h"

namespace grounded::eval {

class InformationGainNode : public data::LabelsVersusReference {
 public:
  InformationGainNode() : LabelsVersusReference("truth") {}

  static Contract contract() {
    return Contract("eval.InformationGain",
                    "Information gain (bits) of a categorisation against truth, with a label-shuffle baseline")
        .input("labels", "Any", "the categorisation: Labels, or a one-column Matrix (io.ReadCsv of item,label)")
        .input("truth", "TruthLabels", "human class of each item (io.ReadTruth); matched by item name")
        .output("scores", "Matrix",
                "one row: ig, entropy, baseline_mean, baseline_sd, baseline_expected, purity, ari (bits)")
        .output("misclassified", "Labels", "items whose class differs from their cluster's majority, with cluster")
        .param_int("shuffles", 100, "label shuffles R for the baseline (seeded from the graph seed)", 1, 1000000);
  }

 protected:
  Status evaluate(Context& ctx, const Packet& labels_packet, const Packet& reference, nlohmann::json& result) override {
    const data::MatchedTruth m =
        data::match_truth(data::labels_of(labels_packet, "labels"), reference.get<data::TruthLabels>());
    const double ig = information_gain(m.truth, m.clusters);
    const double h = entropy(counted_truth(m));
    const ShuffleBaseline base = shuffle_baseline(m.truth, m.clusters, {ctx.param<int>("shuffles"), ctx.seed()});
    const double pur = purity(m.truth, m.clusters);
    const double ari = adjusted_rand_index(m.truth, m.clusters);
    const Misclassified mis = misclassified(m.truth, m.clusters);

    data::Labels wrong;
    nlohmann::json wrong_json = nlohmann::json::array();
    for (int i : mis.items) {
      const int cluster = m.clusters[size_t(i)];
      const size_t j = size_t(std::lower_bound(mis.cluster_labels.begin(), mis.cluster_labels.end(), cluster) -
                              mis.cluster_labels.begin());
      wrong.items.push_back(m.items[size_t(i)]);
      wrong.labels.push_back(cluster);
      wrong_json.push_back({{"item", m.items[size_t(i)]},
                            {"cluster", cluster},
                            {"truth", m.classes[size_t(m.truth[size_t(i)])]},
                            {"majority", m.classes[size_t(mis.majority[j])]}});
    }
    data::Table scores;
    scores.columns = {"ig", "entropy", "baseline_mean", "baseline_sd", "baseline_expected", "purity", "ari"};
    scores.values.resize(1, 7);
    scores.values << ig, h, base.mean, base.sd, base.expected, pur, ari;
    ctx.emit("scores", std::move(scores));
    ctx.emit("misclassified", std::move(wrong));

    size_t counted = 0;
    for (int c : m.clusters) counted += c >= 0;
    result = {{"items", counted},
              {"ig", ig},
              {"entropy", h},
              {"baseline",
               {{"shuffles", base.values.size()}, {"mean", base.mean}, {"sd", base.sd}, {"p95", base.p95},
                {"expected", base.expected}}},
              {"purity", pur},
              {"ari", ari},
              {"misclassified", wrong_json},
              {"unused_truth_items", m.unused_truth}};
    return {};
  }

 private:
  // H(O) over the objects that are clustered (a missing cluster label leaves
  // the object out of IG, so it is left out of the entropy too).
  static std::vector<int> counted_truth(const data::MatchedTruth& m) {
    std::vector<int> t;
    for (size_t i = 0; i < m.truth.size(); ++i)
      if (m.clusters[i] >= 0) t.push_back(m.truth[i]);
    return t;
  }
};
GROUNDED_REGISTER_NODE(InformationGainNode);

}  // namespace grounded::eval
