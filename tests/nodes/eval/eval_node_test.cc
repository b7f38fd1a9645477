// eval.InformationGain, eval.Nmi, eval.Summary and io.ReadTruth through graphs: a user's
// labels CSV (item,label) against human labels (item,class).
#include <gtest/gtest.h>

#include "engine/payload_type.h"
#include "nodes/data/table.h"
#include "tests/nodes/cluster/node_graph_util.h"

namespace grounded {
namespace {

using testing::failure_text;
using testing::results;
using testing::run_graph;

const char* kLabels = "item,label\na,0\nb,0\nc,0\nd,1\ne,1\nf,1\n";
// Classes c (4 items) and n (2): f is a "c" in the cluster of the n's.
const char* kTruth = "item,class\na,c\nb,c\nc,c\nd,n\ne,n\nf,c\n";

std::string ig_graph(const std::string& truth_file = "truth.csv") {
  return R"(
graph: ig
nodes:
  - {id: labels, type: io.ReadCsv, params: {path: labels.csv}, outputs: {table: labels}}
  - {id: truth, type: io.ReadTruth, params: {path: )" +
         truth_file + R"(}, outputs: {truth: truth}}
  - {id: ig, type: eval.InformationGain, params: {shuffles: 20}, inputs: {labels: labels, truth: truth},
     outputs: {scores: scores, misclassified: wrong}}
  - {id: scores, type: io.WriteJson, inputs: {in: scores}}
  - {id: wrong, type: io.WriteJson, inputs: {in: wrong}}
)";
}

TEST(InformationGainNode, ScoresAgainstHandWorkedValues) {
  const auto out = run_graph("ig_values", ig_graph(), {{"labels.csv", kLabels}, {"truth.csv", kTruth}});
  ASSERT_TRUE(out.ok()) << failure_text(out);
  const auto& r = results(out)["ig"];
  // H(O) = H(4/6, 2/6); cluster 0 is pure, cluster 1 has H(2/3, 1/3) = H(O).
  const double h = 0.9182958340544896;
  EXPECT_NEAR(r["entropy"].get<double>(), h, 1e-12);
  EXPECT_NEAR(r["ig"].get<double>(), h / 2, 1e-12);
  EXPECT_EQ(r["items"], 6);
  EXPECT_NEAR(r["purity"].get<double>(), 5.0 / 6.0, 1e-12);
  // ARI: sum C(n_ij, 2) = 4, rows 6, columns 7, C(6, 2) = 15 -> (4 - 2.8) / (6.5 - 2.8).
  EXPECT_NEAR(r["ari"].get<double>(), 1.2 / 3.7, 1e-12);
  EXPECT_EQ(r["misclassified"],
            nlohmann::json::parse(R"([{"item":"f","cluster":1,"truth":"c","majority":"n"}])"));
  EXPECT_EQ(r["unused_truth_items"], 0);
  const auto& base = r["baseline"];
  EXPECT_EQ(base["shuffles"], 20);
  EXPECT_GT(base["sd"].get<double>(), 0.0);
  EXPECT_GE(base["mean"].get<double>(), 0.0);
  EXPECT_LE(base["mean"].get<double>(), h);
  EXPECT_GT(base["expected"].get<double>(), 0.0);
  EXPECT_LT(base["expected"].get<double>(), h / 2);
  // The emitted streams carry the same numbers.
  const auto& s = results(out)["scores"];
  EXPECT_EQ(s["columns"], nlohmann::json::parse(
                              R"(["ig","entropy","baseline_mean","baseline_sd","baseline_expected","purity","ari"])"));
  EXPECT_EQ(s["values"][0][0], r["ig"]);
  EXPECT_EQ(s["values"][0][2], base["mean"]);
  EXPECT_EQ(results(out)["wrong"], nlohmann::json::parse(R"({"items":["f"],"labels":[1]})"));
}

TEST(InformationGainNode, BaselineIsDeterministicForTheGraphSeed) {
  const auto a = run_graph("ig_seed_a", ig_graph(), {{"labels.csv", kLabels}, {"truth.csv", kTruth}});
  const auto b = run_graph("ig_seed_b", ig_graph(), {{"labels.csv", kLabels}, {"truth.csv", kTruth}});
  ASSERT_TRUE(a.ok() && b.ok()) << failure_text(a) << failure_text(b);
  EXPECT_EQ(results(a)["ig"]["baseline"], results(b)["ig"]["baseline"]);
}

TEST(InformationGainNode, NamesTheLabelledItemWithoutTruth) {
  const auto out = run_graph("ig_missing", ig_graph(),
                             {{"labels.csv", kLabels}, {"truth.csv", "item,class\na,c\nb,c\nc,c\nd,n\ne,n\n"}});
  EXPECT_NE(failure_text(out).find("node 'ig' (eval.InformationGain) at t=0 ns: truth has no class for labelled "
                                   "item 'f'"),
            std::string::npos)
      << failure_text(out);
}

TEST(ReadTruthNode, FindsColumnsByNameAndNamesTheDuplicateLine) {
  // Columns in another order: looked up by header name.
  const auto ok = run_graph("truth_order", ig_graph(),
                            {{"labels.csv", kLabels}, {"truth.csv", "class,item\nc,a\nc,b\nc,c\nn,d\nn,e\nc,f\n"}});
  ASSERT_TRUE(ok.ok()) << failure_text(ok);
  EXPECT_NEAR(results(ok)["ig"]["ig"].get<double>(), 0.9182958340544896 / 2, 1e-12);

  const auto dup = run_graph("truth_dup", ig_graph(), {{"labels.csv", kLabels}, {"truth.csv", "item,class\na,c\na,n\n"}});
  EXPECT_NE(failure_text(dup).find("truth.csv:3: item 'a' appears twice"), std::string::npos) << failure_text(dup);
}

std::string nmi_graph(const std::string& reference_node) {
  return R"(
graph: nmi
nodes:
  - {id: labels, type: io.ReadCsv, params: {path: labels.csv}, outputs: {table: labels}}
  - )" + reference_node +
         R"(
  - {id: nmi, type: eval.Nmi, params: {normalization: arithmetic}, inputs: {labels: labels, reference: ref},
     outputs: {scores: scores}}
)";
}

TEST(NmiNode, AgainstTruthBothNormalisations) {
  const auto out =
      run_graph("nmi_truth", nmi_graph("{id: truth, type: io.ReadTruth, params: {path: truth.csv}, outputs: {truth: ref}}"),
                {{"labels.csv", kLabels}, {"truth.csv", kTruth}});
  ASSERT_TRUE(out.ok()) << failure_text(out);
  const auto& r = results(out)["nmi"];
  // I = H(truth) / 2, H(labels) = 1 bit.
  const double h = 0.9182958340544896, mi = h / 2;
  EXPECT_NEAR(r["mutual_information"].get<double>(), mi, 1e-12);
  EXPECT_NEAR(r["nmi_geometric"].get<double>(), mi / std::sqrt(h), 1e-12);
  EXPECT_NEAR(r["nmi_arithmetic"].get<double>(), mi / ((1 + h) / 2), 1e-12);
  EXPECT_EQ(r["nmi"], r["nmi_arithmetic"]);
  EXPECT_EQ(r["normalization"], "arithmetic");
  EXPECT_NEAR(r["ari"].get<double>(), 1.2 / 3.7, 1e-12);
  EXPECT_EQ(r["items"], 6);
}

TEST(NmiNode, AgainstAnotherLabellingWithAMissingItem) {
  // The reference renames the clusters and leaves f unlabelled: the rest agree.
  const auto out = run_graph(
      "nmi_labels", nmi_graph("{id: ref, type: io.ReadCsv, params: {path: ref.csv}, outputs: {table: ref}}"),
      {{"labels.csv", kLabels}, {"ref.csv", "item,label\nf,-1\ne,7\nd,7\nc,3\nb,3\na,3\n"}});
  ASSERT_TRUE(out.ok()) << failure_text(out);
  const auto& r = results(out)["nmi"];
  EXPECT_EQ(r["items"], 5);
  EXPECT_DOUBLE_EQ(r["nmi"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(r["ari"].get<double>(), 1.0);
}

// The example graphs of graphs/examples run on their small CSVs.
RunOutcome run_example(const std::string& name) {
  RunRequest req;
  req.graph_path = std::string(GROUNDED_SOURCE_DIR) + "/graphs/examples/" + name + ".yaml";
  req.output_dir = std::filesystem::path(GROUNDED_BINARY_DIR) / "test-tmp" / "nodes" / ("example_" + name);
  std::filesystem::remove_all(req.output_dir);
  return run_graph_file(req);
}

// eval.Summary places each stream by its name: a Matrix of scores as its figures, Labels named
// "misclassified" as item names, other Labels as their cluster count, Text as its string (here the
// consensus function that won, as chapter 5's summary.unified.method).
TEST(SummaryNode, PlacesEachStreamByItsNameAndType) {
  const std::string graph = R"(
graph: summary
nodes:
  - {id: labels, type: io.ReadCsv, params: {path: labels.csv}, outputs: {table: labels}}
  - {id: labelings, type: io.ReadCsv, params: {path: labelings.csv}, outputs: {table: labelings}}
  - {id: truth, type: io.ReadTruth, params: {path: truth.csv}, outputs: {truth: truth}}
  - {id: ig, type: eval.InformationGain, params: {shuffles: 20}, inputs: {labels: labels, truth: truth},
     outputs: {scores: unified.scores, misclassified: unified.misclassified}}
  - {id: consensus, type: cluster.Consensus, params: {k_min: 2, k_max: 3, methods: [cspa, mcla], seed: 3},
     inputs: {labelings: labelings}, outputs: {labels: unified.k, method: unified.method}}
  - {id: summary, type: eval.Summary, inputs: {in: ["unified.*"]}}
)";
  const char* labelings = "item,audio,vision\na,0,1\nb,0,1\nc,0,1\nd,1,0\ne,1,0\nf,1,0\n";
  const auto out =
      run_graph("summary_places", graph, {{"labels.csv", kLabels}, {"truth.csv", kTruth}, {"labelings.csv", labelings}});
  ASSERT_TRUE(out.ok()) << failure_text(out);
  const auto& u = out.results_json["summary"]["unified"];
  EXPECT_NEAR(u["information_gain"].get<double>(), 0.9182958340544896 / 2, 1e-12);
  EXPECT_TRUE(u.contains("baseline_mean") && u.contains("baseline_sd") && u.contains("purity") && u.contains("ari"))
      << u.dump();
  EXPECT_EQ(u["misclassified"], nlohmann::json::parse(R"(["f"])"));
  EXPECT_EQ(u["k"], 2);
  EXPECT_EQ(u["method"], "cspa");
}

TEST(TextType, ByteFormRoundTripsAndItsJsonIsTheString) {
  const PayloadType* text = PayloadTypeRegistry::instance().find("Text");
  ASSERT_TRUE(text && text->serializable());
  const data::Text t{"mcla"};
  auto back = text->deserialize(text->serialize(&t));
  ASSERT_TRUE(back);
  EXPECT_EQ(static_cast<const data::Text*>(back->get())->text, "mcla");
  EXPECT_EQ(text->to_json(&t), "mcla");
  EXPECT_FALSE(text->deserialize(std::string_view(text->serialize(&t)).substr(0, 3))) << "a truncated payload";
}

TEST(ExampleGraphs, RunOnTheirCsvData) {
  const auto ncut = run_example("ncut_csv");
  ASSERT_TRUE(ncut.ok()) << failure_text(ncut);
  EXPECT_EQ(results(ncut)["ncut"]["k"], 2);
  const auto consensus = run_example("consensus_csv");
  ASSERT_TRUE(consensus.ok()) << failure_text(consensus);
  EXPECT_GE(results(consensus)["consensus"]["clusters"].get<int>(), 2);
  const auto occurrence = run_example("occurrence_csv");
  ASSERT_TRUE(occurrence.ok()) << failure_text(occurrence);
  EXPECT_EQ(results(occurrence)["occurrence"]["objects"], 8);
  const auto eval = run_example("evaluate_csv");
  ASSERT_TRUE(eval.ok()) << failure_text(eval);
  // example_labels.csv puts the pail (a container) with the non-containers.
  EXPECT_EQ(results(eval)["information_gain"]["misclassified"][0]["item"], "pail");
  EXPECT_EQ(results(eval)["information_gain"]["misclassified"].size(), 1u);
}

}  // namespace
}  // namespace grounded
