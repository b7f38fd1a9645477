// eval.Nmi: normalised mutual information of a categorisation against truth
// or against another labelling (nodes/eval/information.h), with the adjusted
// Rand index beside it (agreement.h).
#include "engine/registry.h"
#include "nodes/data/cluster_node_util.h"
#include "nodes/eval/agreement.h"
#include "nodes/eval/information.h"

namespace grounded::eval {

class NmiNode : public data::LabelsVersusReference {
 public:
  NmiNode() : LabelsVersusReference("reference") {}

  static Contract contract() {
    return Contract("eval.Nmi", "Normalised mutual information (and ARI) of a categorisation against a reference")
        .input("labels", "Any", "the categorisation: Labels, or a one-column Matrix (io.ReadCsv of item,label)")
        .input("reference", "Any",
               "TruthLabels (io.ReadTruth) or another labelling (Labels or one-column Matrix); matched by item")
        .output("scores", "Matrix", "one row: nmi (chosen normalisation), nmi_geometric, nmi_arithmetic, "
                                    "mutual_information (bits), ari")
        .param_enum("normalization", {"geometric", "arithmetic", "min", "max"}, "geometric",
                    "NMI = I / norm(H(labels), H(reference)); geometric as Strehl & Ghosh, arithmetic as sklearn");
  }

 protected:
  Status evaluate(Context& ctx, const Packet& labels_packet, const Packet& reference, nlohmann::json& result) override {
    const data::Labels labels = data::labels_of(labels_packet, "labels");
    data::MatchedTruth m;
    if (reference.holds<data::TruthLabels>()) {
      m = data::match_truth(labels, reference.get<data::TruthLabels>());
    } else {
      // Another labelling: match it as truth whose classes are its labels,
      // then give its missing (-1) items back their missing mark.
      const data::Labels ref = data::labels_of(reference, "reference");
      data::TruthLabels as_truth{ref.items, {}};
      for (int l : ref.labels) as_truth.classes.push_back(std::to_string(l));
      m = data::match_truth(labels, as_truth);
      for (int& t : m.truth)
        if (m.classes[size_t(t)] == "-1") t = -1;
    }
    const std::string norm_name = ctx.param<std::string>("normalization");
    const NmiNormalization norm = norm_name == "arithmetic" ? NmiNormalization::arithmetic
                                  : norm_name == "min"      ? NmiNormalization::min
                                  : norm_name == "max"      ? NmiNormalization::max
                                                            : NmiNormalization::geometric;
    const Contingency c = contingency(m.clusters, m.truth, "labels", "reference");
    const double value = nmi(c, norm);
    const double geometric = nmi(c, NmiNormalization::geometric);
    const double arithmetic = nmi(c, NmiNormalization::arithmetic);
    const double mi = mutual_information(c);
    const double ari = adjusted_rand_index(m.truth, m.clusters);
    data::Table scores;
    scores.columns = {"nmi", "nmi_geometric", "nmi_arithmetic", "mutual_information", "ari"};
    scores.values.resize(1, 5);
    scores.values << value, geometric, arithmetic, mi, ari;
    ctx.emit("scores", std::move(scores));
    result = {{"items", size_t(c.total)},   {"normalization", norm_name}, {"nmi", value},
              {"nmi_geometric", geometric}, {"nmi_arithmetic", arithmetic}, {"mutual_information", mi},
              {"ari", ari}};
    return {};
  }
};
GROUNDED_REGISTER_NODE(NmiNode);

}  // namespace grounded::eval
