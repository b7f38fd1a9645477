// The chapters' visual models on the shipped objects, apart from the learning that labels their
// training views: taught the true classes of the training objects (the test, not a node, knows
// them), each must tell the novel objects apart by sight.
// Chapter 5's (thesis §5.5): one depth crop per object from the simulated ZCam, PCA to 90% of the
// variance, 3-NN. With the silhouettes' missing depth read as 0 m (fill_missing: false) it gets 23
// of 30: the outlines, not the open tops, then decide the nearest neighbours.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/objects/object_spec.h"
#include "tests/nodes/signals_graph_util.h"

namespace grounded {
namespace {

namespace fs = std::filesystem;

// A look at each object of `set`, upright and flipped, as the chapter graphs' look steps take it.
std::string look_protocol(const std::string& set, const std::string& zcam) {
  return "protocol: look_" + set + "\nobjects: " + set +
         "\nblocks: [small_block]\ntrials: 1\norder: object_by_object\nlook_first: false\n"
         "sequence:\n  - {behaviour: look, record: [rgbd]}\n" + zcam;
}

int class_of(const sim::LabelledObject& o) { return o.label == sim::Label::Container ? 1 : 0; }

// The training objects' classes from the object-set file, items named as the crops name their
// rows (<object>/<trial>).
std::string true_labels(const std::string& set) {
  std::string items, labels;
  for (const auto& o : sim::load_shipped_object_set(set)) {
    items += (items.empty() ? "" : ", ") + o.spec.name + "/0";
    labels += (labels.empty() ? "" : ", ") + std::to_string(class_of(o));
  }
  return "{labels: [" + labels + "], items: [" + items + "]}";
}

struct NovelResult {
  int correct = 0, total = 0;
  std::string wrong;  // the items named wrong
};

// One view of each training object (`set`) and of each novel one (`novel_protocol`, whose object
// set has the protocol's name), cropped with `crop_params`; `model` is the node that learns from
// `views` labelled `classes` and names `novel_views` as `predicted`.
NovelResult name_the_novel_objects(const std::string& name, const std::string& set, const std::string& zcam,
                                   const std::string& novel_protocol, const std::string& crop_params,
                                   const std::string& model) {
  const fs::path dir = sigtest::temp_dir(name);
  sigtest::write_file(dir / "look.yaml", look_protocol(set, zcam));
  const RunOutcome out = sigtest::run(dir, R"(graph: )" + name + R"(
hal: {binding: sim}
nodes:
  - {id: session, type: hal.Session, params: {protocol: )" + (dir / "look.yaml").string() + R"(},
     outputs: {rgb: rgb, depth: depth, background: background}}
  - {id: crop, type: vision.ObjectCrop, params: {)" + crop_params + R"(}, inputs: {image: rgb, depth: depth, background: background}, outputs: {crop: views}}
  - {id: novel_session, type: hal.Session, params: {protocol: )" + novel_protocol + R"(}, outputs: {rgb: novel_rgb, depth: novel_depth, background: novel_background}}
  - {id: novel_crop, type: vision.ObjectCrop, params: {)" + crop_params + R"(}, inputs: {image: novel_rgb, depth: novel_depth, background: novel_background}, outputs: {crop: novel_views}}
  - {id: classes, type: test.sig.Emit, params: {packets: [)" + true_labels(set) + R"(]}, outputs: {labels: classes}}
)" + model + R"(
  - {id: predicted_json, type: io.WriteJson, inputs: {in: predicted}}
)");
  NovelResult r;
  EXPECT_TRUE(out.ok()) << sigtest::describe(out);
  if (!out.ok()) return r;
  const auto& predicted = out.results_json["results"]["predicted_json"];
  const auto novel = sim::load_shipped_object_set(novel_protocol);
  r.total = int(predicted["items"].size());
  for (int i = 0; i < r.total; ++i) {
    const std::string item = predicted["items"][std::size_t(i)];
    const std::string object = item.substr(0, item.rfind('/'));  // "<object>/<trial>"
    if (predicted["labels"][std::size_t(i)].get<int>() == class_of(sim::find_object(novel, object))) ++r.correct;
    else r.wrong += " " + item;
  }
  return r;
}

TEST(Chapter5VisualModel, TaughtTheClassesItTellsTheNovelObjectsApartBySight) {
  const NovelResult r = name_the_novel_objects("ch5_visual_model", "ch5", "", "ch5_novel", "emit: first", R"(
  - {id: pca, type: learn.Pca, params: {variance_fraction: 0.9}, inputs: {samples: views, queries: novel_views}, outputs: {projected: views_pca, projected_queries: novel_views_pca}}
  - {id: knn, type: learn.Knn, params: {k: 3}, inputs: {train: views_pca, train_labels: classes, queries: novel_views_pca}, outputs: {labels: predicted}})");
  EXPECT_EQ(r.total, 30);
  // 28 of 30 at this commit (the tall narrow coffee tin and the waste basket taken for flipped)
  EXPECT_GE(r.correct, 27) << "wrong:" << r.wrong;
}

// Chapter 4's (thesis §4.2.6): the ZCam's 8-bit depth crop of each object, sparse coding with 2
// bases, 1-NN on the codes, as ch4_push's visual_model; taught the true classes of the 10
// training objects. With gamma read in the rows' own units (absolute), 0.4 is no penalty on 8-bit
// images: the two bases are any rotation of the best 2-D subspace, whichever the initial bases'
// seed gives, and 16-20 of the 20 novel objects came out right over seeds 0-6. With gamma_scale
// data_sd the L1 term picks a container basis and a flipped one (codes with zeros): 19-20 for
// every seed.
TEST(Chapter4VisualModel, TaughtTheClassesItTellsTheNovelObjectsApartBySightForAnySeed) {
  const std::string zcam = "zcam: {eye: [0.30, -0.05, 1.30], look_at: [0.55, -0.10, 0.0]}\n";  // protocols/ch4.yaml
  for (int seed = 0; seed < 4; ++seed) {
    const NovelResult r = name_the_novel_objects(
        "ch4_visual_model_" + std::to_string(seed), "ch4", zcam, "ch4_novel",
        "emit: first, depth_units: grey, fill_missing: false",
        "  - {id: model, type: learn.SparseCoding, params: {bases: 2, gamma_scale: data_sd, seed: " +
            std::to_string(seed) +
            "}, inputs: {train: views, train_labels: classes, queries: novel_views}, outputs: {labels: predicted}}");
    EXPECT_EQ(r.total, 20);
    EXPECT_GE(r.correct, 19) << "seed " << seed << ", wrong:" << r.wrong;
  }
}

}  // namespace
}  // namespace grounded
