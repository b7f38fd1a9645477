// eval.Robustness: the robustness checks of Griffith (2011) §5.4.2 on the data
// sets of a chapter-5 run, each compared with the framework's unified
// categorisation of all the data:
//   (a) a skewed object set: every object except those of class
//       `skewed_class`, of which only `skewed_keep` random ones stay (thesis:
//       4 of the 10 non-containers), `repeats` times;
//   (b) missing data: in every combination, the interactions of one random
//       object of each class removed, `repeats` times;
//   (c) the categorisation of the concatenated feature vectors (computed by
//       the graph, e.g. cluster.JoinColumns -> cluster.XMeans) scored beside them.
// Runs reuse the similarity matrices (sub-matrices, nothing aligned again;
// nodes/cluster/subset_categorisation.h). The truth picks the experimenter's
// object subsets and scores the results; the learning never sees it.
// Name the node `summary` to make its record the run's summary.
#include <algorithm>
#include <array>
#include <map>
#include <set>

#include "engine/registry.h"
#include "nodes/cluster/study_draws.h"
#include "nodes/eval/study_node_util.h"

namespace grounded::eval {

class RobustnessNode : public study::StudyNode {
 public:
  static Contract contract() {
    Contract c("eval.Robustness",
               "Robustness checks of chapter 5's unified categorisation (Griffith 2011, sec. 5.4.2)");
    study::add_study_inputs(c);
    c.optional_input("concatenated", "Any",
                     "check (c): a categorisation of the objects from their concatenated features, to score")
        .output("runs", "Matrix",
                "one row per repeat of checks a and b: misclassified, information_gain, clusters, equals_full")
        .param_int("repeats", 10, "repeats of each check (thesis: 10)", 1, 1000000)
        .param_string("skewed_class", "non-container", "check a: the class of which only a few objects are kept")
        .param_int("skewed_keep", 4, "check a: how many objects of skewed_class are kept (thesis: 4)", 0, 1000000);
    study::add_framework_params(c);
    return c;
  }

  RobustnessNode() : StudyNode({"truth", "reference", "concatenated"}) {}

 protected:
  Status run(Context& ctx, const study::Study& st) override {
    const study::Inputs& in = st.in;
    const int n = st.objects();
    const int repeats = ctx.param<int>("repeats");
    nlohmann::json result;
    result["objects"] = n;
    result["full"]["unified"] = study::full_unified_json(st, latest("reference"));

    data::Table table;
    table.columns = {"misclassified", "information_gain", "clusters", "equals_full"};
    std::vector<std::array<double, 4>> rows;

    // (a) skewed object set.
    const std::string skewed_class = ctx.param<std::string>("skewed_class");
    const auto cls = std::find(in.classes.begin(), in.classes.end(), skewed_class);
    if (cls == in.classes.end())
      return node_error(ctx, "skewed_class: no object has class '" + skewed_class + "'");
    const int skewed = int(cls - in.classes.begin());
    const int keep = ctx.param<int>("skewed_keep");
    const int of_class = int(std::count(in.truth.begin(), in.truth.end(), skewed));
    if (of_class < keep)
      return node_error(ctx, "skewed_keep: " + std::to_string(keep) + " " + skewed_class +
                                 " objects to keep, but the data has " + std::to_string(of_class) +
                                 " (a smaller skewed_keep, or data of more objects)");
    // (b) removes one object of each class: nothing is left where every class has one. Both
    // checks' needs are judged before either runs.
    if (size_t(n) <= std::set<int>(in.truth.begin(), in.truth.end()).size())
      return node_error(ctx, "check b removes one object of each class from every combination, and the data has " +
                                 std::to_string(n) + " objects in as many classes: none would be left (data of more "
                                 "objects)");
    ctx.status("check a: " + std::to_string(repeats) + " skewed object sets");
    const auto kept = cluster::draw_kept_objects(in.truth, skewed, keep, repeats, st.seeds.first_draws);
    nlohmann::json a = check_json(st.runs(cluster::kept_object_runs(in.data, kept)), st, table, rows, "skewed");
    for (size_t r = 0; r < kept.size(); ++r) {
      std::vector<std::string> names_kept;
      for (int o = 0; o < n; ++o)
        if (kept[r][size_t(o)] && in.classes[size_t(in.truth[size_t(o)])] == skewed_class)
          names_kept.push_back(in.objects[size_t(o)]);
      a["runs"][r]["kept"] = names_kept;
    }
    a["class"] = skewed_class;
    a["keep"] = keep;
    result["skewed"] = std::move(a);

    // (b) the data of one object of each class removed per combination.
    ctx.status("check b: " + std::to_string(repeats) + " runs with missing data");
    const auto removed = cluster::draw_removed_objects(in.truth, int(in.data.size()), repeats, st.seeds.second_draws);
    nlohmann::json b = check_json(st.runs(cluster::removed_object_runs(in.data, removed)), st, table, rows, "removed");
    for (size_t r = 0; r < removed.size(); ++r)
      for (size_t c = 0; c < in.data.size(); ++c) {
        std::vector<std::string> gone;
        for (int o : removed[r][c]) gone.push_back(in.objects[size_t(o)]);
        b["runs"][r]["removed"][in.data[c].name] = gone;
      }
    result["removed"] = std::move(b);

    // (c) scored as it came.
    if (!latest("concatenated").empty())
      result["concatenated"] =
          study::score_json(study::labels_over_objects(latest("concatenated"), in, "concatenated"), in);

    table.values.resize(Eigen::Index(rows.size()), 4);
    for (size_t r = 0; r < rows.size(); ++r)
      for (int c = 0; c < 4; ++c) table.values(Eigen::Index(r), c) = rows[r][size_t(c)];
    ctx.emit("runs", std::move(table));
    ctx.status("");
    ctx.result() = std::move(result);
    return {};
  }

 private:
  // One check's runs: each unified categorisation scored (over the objects it
  // labels) and compared with the full run's on those objects.
  static nlohmann::json check_json(const std::vector<cluster::StudyRun>& runs, const study::Study& st,
                                   data::Table& table, std::vector<std::array<double, 4>>& rows,
                                   const std::string& label) {
    nlohmann::json j;
    j["repeats"] = runs.size();
    j["runs"] = nlohmann::json::array();
    std::vector<size_t> counts;
    int equal = 0;
    std::map<std::string, int> histogram;
    for (size_t r = 0; r < runs.size(); ++r) {
      nlohmann::json run = study::score_json(runs[r].unified.labels, st.in);
      const bool same = same_partition(runs[r].unified.labels, st.full.unified.labels);
      run["equals_full"] = same;
      run["method"] = cluster::to_string(runs[r].unified.method);
      equal += same;
      const size_t wrong = run["misclassified_count"].get<size_t>();
      counts.push_back(wrong);
      ++histogram[std::to_string(wrong)];
      rows.push_back({double(wrong), run["information_gain"].get<double>(), run["clusters"].get<double>(),
                      same ? 1.0 : 0.0});
      table.rows.push_back(label + " " + std::to_string(r + 1));
      j["runs"].push_back(std::move(run));
    }
    j["misclassified_counts"] = counts;
    j["runs_by_misclassified"] = histogram;
    j["equal_to_full"] = equal;
    return j;
  }

};
GROUNDED_REGISTER_NODE(RobustnessNode);

}  // namespace grounded::eval
