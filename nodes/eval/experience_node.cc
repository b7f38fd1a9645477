// eval.Experience: Griffith (2011) §5.6 on the data sets of a chapter-5 run —
// how the categorisations depend on the amount of experience and on the order
// of the data. For each N in per_object (capped at what the objects have),
// `repeats` runs draw N interactions of each object at random and rerun the
// framework on the sub-matrices of the combinations' similarity matrices
// (nodes/cluster/subset_categorisation.h; nothing is aligned again); each
// run's 12 categorisations and their consensus are scored by information
// gain (mean and s.d. per N: thesis Fig. 5.16/5.17). Then `order_repeats`
// runs on all the data in shuffled orders give the distributions of Fig. 5.18
// and how often each categorisation matched the one of the recorded order.
// Name the node `summary` to make its record the run's summary.
#include <algorithm>
#include <array>
#include <map>

#include "engine/registry.h"
#include "nodes/cluster/study_draws.h"
#include "nodes/eval/shuffle_baseline.h"
#include "nodes/eval/study_node_util.h"

namespace grounded::eval {

class ExperienceNode : public study::StudyNode {
 public:
  static Contract contract() {
    Contract c("eval.Experience",
               "Experience curves and order dependence of chapter 5's categorisations (Griffith 2011, sec. 5.6)");
    study::add_study_inputs(c);
    c.output("curve", "Matrix",
             "one row per N: per_object, then '<combination> mean' and '<combination> sd' of the information gain, "
             "'unified mean', 'unified sd', 'unified matches_full'")
        .output("order", "Matrix",
                "one row per shuffled order: the information gain of every combination and of 'unified', and "
                "'unified matches_original' (1 or 0)")
        .param_list("per_object", ParamKind::IntList, nlohmann::json{10, 20, 30, 40, 50, 60, 70, 80, 90, 100},
                    "N, interactions drawn per object (an object with fewer takes part with all it has; values "
                    "above what any object has are dropped, and if none is left, that number is used)",
                    1, 1e9)
        .param_int("repeats", 100, "random draws per N (thesis: 100)", 1, 1000000)
        .param_int("order_repeats", 100, "shuffled orders of all the data (thesis: 100); 0 = none", 0, 1000000);
    study::add_framework_params(c);
    return c;
  }

  ExperienceNode() : StudyNode({"truth", "reference"}) {}

 protected:
  Status run(Context& ctx, const study::Study& st) override {
    const study::Inputs& in = st.in;
    const cluster::StudyRun& full = st.full;  // "the original": all the data in recorded order
    const int repeats = ctx.param<int>("repeats");
    nlohmann::json result;
    result["objects"] = st.objects();
    result["combination_names"] = nlohmann::json::array();
    for (const auto& d : in.data) result["combination_names"].push_back(d.name);
    result["full"] = full_json(st);

    // Experience curves.
    const std::vector<int> per_object = usable_per_object(ctx.param<std::vector<int>>("per_object"), in.data);
    result["requested_per_object"] = ctx.param<std::vector<int>>("per_object");
    result["per_object"] = per_object;
    result["interactions_per_object"] = {{"fewest", cluster::fewest_per_object(in.data)},
                                         {"most", cluster::most_per_object(in.data)}};
    result["repeats"] = repeats;
    data::Table curve;
    curve.columns = {"per_object"};
    for (const auto& d : in.data) curve.columns.push_back(d.name + " mean"), curve.columns.push_back(d.name + " sd");
    for (const char* c : {"unified mean", "unified sd", "unified matches_full"}) curve.columns.push_back(c);
    curve.values.resize(Eigen::Index(per_object.size()), Eigen::Index(curve.columns.size()));
    nlohmann::json curves;
    for (size_t k = 0; k < per_object.size(); ++k) {
      const int nk = per_object[k];
      ctx.status("N = " + std::to_string(nk) + ": " + std::to_string(repeats) + " runs");
      const auto runs = st.runs(cluster::experience_runs(in.data, nk, repeats, st.seeds.first_draws));
      const Scores s = score_runs(runs, full, in);
      curve.rows.push_back(std::to_string(nk));
      curve.values(Eigen::Index(k), 0) = nk;
      for (size_t c = 0; c < in.data.size(); ++c) {
        const MeanSd m = mean_sd(s.combinations[c]);
        curve.values(Eigen::Index(k), Eigen::Index(1 + 2 * c)) = m.mean;
        curve.values(Eigen::Index(k), Eigen::Index(2 + 2 * c)) = m.sd;
        curves["combinations"][in.data[c].name]["mean"].push_back(m.mean);
        curves["combinations"][in.data[c].name]["sd"].push_back(m.sd);
      }
      const MeanSd u = mean_sd(s.unified);
      const Eigen::Index base = Eigen::Index(1 + 2 * in.data.size());
      curve.values(Eigen::Index(k), base) = u.mean;
      curve.values(Eigen::Index(k), base + 1) = u.sd;
      curve.values(Eigen::Index(k), base + 2) = s.unified_matches;
      curves["unified"]["mean"].push_back(u.mean);
      curves["unified"]["sd"].push_back(u.sd);
      curves["unified"]["matches_full"].push_back(s.unified_matches);
    }
    result["curve"] = curves;

    // Order dependence.
    const int orders = ctx.param<int>("order_repeats");
    result["order_repeats"] = orders;
    if (orders > 0) {
      ctx.status("order dependence: " + std::to_string(orders) + " shuffled orders");
      const auto runs = st.runs(cluster::order_runs(in.data, orders, st.seeds.second_draws));
      const Scores s = score_runs(runs, full, in);
      data::Table order;
      for (const auto& d : in.data) order.columns.push_back(d.name);
      order.columns.push_back("unified");
      order.columns.push_back("unified matches_original");
      order.values.resize(orders, Eigen::Index(order.columns.size()));
      nlohmann::json oj;
      for (size_t c = 0; c < in.data.size(); ++c) {
        auto& j = oj["combinations"][in.data[c].name];
        j["information_gain"] = s.combinations[c];
        j["matches_original"] = s.combination_matches[c];
        for (int r = 0; r < orders; ++r) order.values(r, Eigen::Index(c)) = s.combinations[c][size_t(r)];
      }
      oj["unified"]["information_gain"] = s.unified;
      oj["unified"]["matches_original"] = s.unified_matches;
      for (int r = 0; r < orders; ++r) {
        order.rows.push_back(std::to_string(r + 1));
        order.values(r, Eigen::Index(in.data.size())) = s.unified[size_t(r)];
        order.values(r, Eigen::Index(in.data.size() + 1)) =
            same_partition(runs[size_t(r)].unified.labels, full.unified.labels) ? 1 : 0;
      }
      result["order"] = oj;
      ctx.emit("order", std::move(order));
    }
    ctx.emit("curve", std::move(curve));
    ctx.status("");
    ctx.result() = std::move(result);
    return {};
  }

 private:
  struct Scores {
    std::vector<std::vector<double>> combinations;  // [combination][run] information gain
    std::vector<int> combination_matches;           // runs whose categorisation equals the full run's
    std::vector<double> unified;                    // [run]
    int unified_matches = 0;
  };

  static Scores score_runs(const std::vector<cluster::StudyRun>& runs, const cluster::StudyRun& full,
                           const study::Inputs& in) {
    Scores s;
    s.combinations.resize(in.data.size());
    s.combination_matches.assign(in.data.size(), 0);
    for (const auto& run : runs) {
      for (size_t c = 0; c < in.data.size(); ++c) {
        s.combinations[c].push_back(information_gain(in.truth, run.combinations[c].labels));
        s.combination_matches[c] += same_partition(run.combinations[c].labels, full.combinations[c].labels);
      }
      s.unified.push_back(information_gain(in.truth, run.unified.labels));
      s.unified_matches += same_partition(run.unified.labels, full.unified.labels);
    }
    return s;
  }

  nlohmann::json full_json(const study::Study& st) const {
    nlohmann::json j;
    for (size_t c = 0; c < st.in.data.size(); ++c) {
      auto score = study::score_json(st.full.combinations[c].labels, st.in);
      score["outcome_classes"] = st.full.combinations[c].outcome_classes;
      j["combinations"][st.in.data[c].name] = std::move(score);
    }
    j["unified"] = study::full_unified_json(st, latest("reference"));
    return j;
  }

  // The requested N that some object can supply (objects with fewer take part
  // with all they have); the largest supply if none can.
  static std::vector<int> usable_per_object(const std::vector<int>& requested,
                                            const std::vector<cluster::CombinationData>& data) {
    const int most = cluster::most_per_object(data);
    std::vector<int> out;
    for (int v : requested)
      if (v <= most && std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
    if (out.empty() && most > 0) out.push_back(most);
    return out;
  }

};
GROUNDED_REGISTER_NODE(ExperienceNode);

}  // namespace grounded::eval
