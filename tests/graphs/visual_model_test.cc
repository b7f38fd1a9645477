// Chapter 5's visual model on the shipped objects, apart from the learning that labels its
// training views (thesis §5.5): one depth crop per object from the simulated ZCam, PCA to 90% of
// the variance, 3-NN. Taught the true classes of the 20 training objects (the test, not a node,
// knows them), it must tell the 30 novel objects apart by sight. With the silhouettes' missing
// depth read as 0 m (fill_missing: false) it gets 23 of 30: the outlines, not the open tops, then
// decide the nearest neighbours.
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

// A look at each chapter-5 object, upright and flipped, as ch5_multimodal's look_first takes it.
constexpr const char* kLookProtocol = R"(protocol: look_ch5
objects: ch5
blocks: [small_block]
trials: 1
order: object_by_object
look_first: false
sequence:
  - {behaviour: look, record: [rgbd]}
)";

int class_of(const sim::LabelledObject& o) { return o.label == sim::Label::Container ? 1 : 0; }

// The training objects' classes from the object-set file, items named as the crops name their
// rows (<object>/<trial>).
std::string true_labels() {
  std::string items, labels;
  for (const auto& o : sim::load_shipped_object_set("ch5")) {
    items += (items.empty() ? "" : ", ") + o.spec.name + "/0";
    labels += (labels.empty() ? "" : ", ") + std::to_string(class_of(o));
  }
  return "{labels: [" + labels + "], items: [" + items + "]}";
}

TEST(Chapter5VisualModel, TaughtTheClassesItTellsTheNovelObjectsApartBySight) {
  const fs::path dir = sigtest::temp_dir("ch5-visual-model");
  sigtest::write_file(dir / "look_ch5.yaml", kLookProtocol);
  const RunOutcome out = sigtest::run(dir, R"(graph: ch5_visual_model
hal: {binding: sim}
nodes:
  - {id: session, type: hal.Session, params: {protocol: )" + (dir / "look_ch5.yaml").string() + R"(},
     outputs: {rgb: rgb, depth: depth, background: background}}
  - {id: crop, type: vision.ObjectCrop, params: {emit: first}, inputs: {image: rgb, depth: depth, background: background}, outputs: {crop: views}}
  - {id: novel_session, type: hal.Session, params: {protocol: ch5_novel}, outputs: {rgb: novel_rgb, depth: novel_depth, background: novel_background}}
  - {id: novel_crop, type: vision.ObjectCrop, params: {emit: first}, inputs: {image: novel_rgb, depth: novel_depth, background: novel_background}, outputs: {crop: novel_views}}
  - {id: classes, type: test.sig.Emit, params: {packets: [)" + true_labels() + R"(]}, outputs: {labels: classes}}
  - {id: pca, type: learn.Pca, params: {variance_fraction: 0.9}, inputs: {samples: views, queries: novel_views}, outputs: {projected: views_pca, projected_queries: novel_views_pca}}
  - {id: knn, type: learn.Knn, params: {k: 3}, inputs: {train: views_pca, train_labels: classes, queries: novel_views_pca}, outputs: {labels: predicted}}
  - {id: predicted_json, type: io.WriteJson, inputs: {in: predicted}}
)");
  ASSERT_TRUE(out.ok()) << sigtest::describe(out);
  const auto& predicted = out.results_json["results"]["predicted_json"];
  ASSERT_EQ(predicted["items"].size(), 30u) << predicted.dump();
  const auto novel = sim::load_shipped_object_set("ch5_novel");
  int correct = 0;
  std::string wrong;
  for (std::size_t i = 0; i < 30; ++i) {
    const std::string item = predicted["items"][i];
    const std::string object = item.substr(0, item.rfind('/'));  // "<object>/<trial>"
    if (predicted["labels"][i].get<int>() == class_of(sim::find_object(novel, object))) ++correct;
    else wrong += " " + item;
  }
  // 28 of 30 at this commit (the tall narrow coffee tin and the waste basket taken for flipped)
  EXPECT_GE(correct, 27) << "wrong:" << wrong;
}

}  // namespace
}  // namespace grounded
