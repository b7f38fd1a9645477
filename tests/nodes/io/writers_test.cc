// io.AppendCsv and io.WriteImage through the graph engine, fed by a test
// source whose packets carry interaction metadata; and vision.ObjectCrop's
// colour_crop written as a thumbnail.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "nodes/data/image.h"
#include "tests/nodes/signals_graph_util.h"

namespace grounded::io {
namespace {

struct Run {
  std::filesystem::path out;
  RunOutcome outcome;
  std::string error() const {
    return outcome.diagnostics.to_string() + (outcome.status ? "" : outcome.status.error().to_string());
  }
};

Run run(const std::string& name, const std::string& yaml) {
  const auto dir = sigtest::temp_dir("io-writers-" + name);
  return {dir / "out", sigtest::run(dir, yaml)};
}

using sigtest::read_text;

TEST(AppendCsv, WritesEveryPacketsRowsWithTheirInteraction) {
  const auto r = run("append", R"(
graph: append
nodes:
  - id: src
    type: test.sig.Emit
    params:
      packets:
        - {object: cup, trial: 0, block: ball, columns: [edges], matrix: [[0], [1], [3]]}
        - {object: cup/flipped, trial: 2, block: "odd, name", behaviour: trial, columns: [edges], matrix: [[0.1], [2]]}
        - {columns: [edges], matrix: []}
        - {object: bowl, columns: [edges], matrix: [[-1.5]]}
    outputs: {matrix: m}
  - {id: write, type: io.AppendCsv, params: {path: series/edges.csv}, inputs: {in: m}}
)");
  ASSERT_TRUE(r.outcome.ok()) << r.error();
  EXPECT_EQ(read_text(r.out / "series" / "edges.csv"),
            "item,object,trial,block,behaviour,row,edges\n"
            "cup/0,cup,0,ball,,0,0\n"
            "cup/0,cup,0,ball,,1,1\n"
            "cup/0,cup,0,ball,,2,3\n"
            "cup/flipped/2,cup/flipped,2,\"odd, name\",trial,0,0.1\n"
            "cup/flipped/2,cup/flipped,2,\"odd, name\",trial,1,2\n"
            "bowl,bowl,,,,0,-1.5\n");
  const auto& result = r.outcome.results_json["results"]["write"];
  EXPECT_EQ(result["packets"], 4);
  EXPECT_EQ(result["rows"], 6);
  EXPECT_EQ(result["file"], "series/edges.csv");
}

TEST(AppendCsv, UnnamedColumnsAreNumbered) {
  const auto r = run("append-unnamed", R"(
graph: append_unnamed
nodes:
  - {id: src, type: test.sig.Emit, params: {packets: [{object: a, trial: 1, matrix: [[1, 2]]}]}, outputs: {matrix: m}}
  - {id: write, type: io.AppendCsv, params: {path: t.csv}, inputs: {in: m}}
)");
  ASSERT_TRUE(r.outcome.ok()) << r.error();
  EXPECT_EQ(read_text(r.out / "t.csv"), "item,object,trial,block,behaviour,row,c0,c1\na/1,a,1,,,0,1,2\n");
}

TEST(AppendCsv, ADifferentColumnCountIsAnErrorNamingThePacket) {
  const auto r = run("append-ragged", R"(
graph: append_ragged
nodes:
  - id: src
    type: test.sig.Emit
    params: {packets: [{object: a, trial: 0, matrix: [[1]]}, {object: b, trial: 3, matrix: [[1, 2]]}]}
    outputs: {matrix: m}
  - {id: write, type: io.AppendCsv, params: {path: t.csv}, inputs: {in: m}}
)");
  ASSERT_FALSE(r.outcome.ok());
  EXPECT_NE(r.error().find("packet 1 (b/3) has 2 columns, the first had 1"), std::string::npos) << r.error();
}

// Pixel-exact comparison of a written PNG with the expected frame.
::testing::AssertionResult same_png(const std::filesystem::path& file, const cv::Mat& want) {
  const cv::Mat got = cv::imread(file.string(), cv::IMREAD_COLOR);
  if (got.empty()) return ::testing::AssertionFailure() << file << " missing or unreadable";
  if (got.size() != want.size())
    return ::testing::AssertionFailure() << file << " is " << got.cols << "x" << got.rows << ", expected "
                                         << want.cols << "x" << want.rows;
  if (cv::norm(got, want, cv::NORM_INF) != 0) return ::testing::AssertionFailure() << file << " differs";
  return ::testing::AssertionSuccess();
}

cv::Mat frame(cv::Rect rect, cv::Scalar bgr) {
  cv::Mat img(48, 64, CV_8UC3, cv::Scalar(128, 128, 128));
  cv::rectangle(img, rect, bgr, cv::FILLED);
  return img;
}

TEST(WriteImage, OncePerObjectKeepsTheFirstFrameOfEachObject) {
  const auto r = run("image-once", R"(
graph: image_once
nodes:
  - id: src
    type: test.sig.Emit
    params:
      packets:
        - {object: cup, trial: 0, image: {rect: [1, 2, 10, 5], bgr: [0, 0, 255]}}
        - {object: cup, trial: 1, image: {rect: [30, 20, 10, 5], bgr: [0, 255, 0]}}
        - {object: cup/flipped, trial: 0, image: {rect: [5, 5, 20, 20], bgr: [255, 0, 0]}}
    outputs: {image: img}
  - {id: thumbs, type: io.WriteImage, params: {path: "thumbs/{object}.png", once_per: object}, inputs: {in: img}}
)");
  ASSERT_TRUE(r.outcome.ok()) << r.error();
  EXPECT_TRUE(same_png(r.out / "thumbs" / "cup.png", frame({1, 2, 10, 5}, {0, 0, 255})));
  EXPECT_TRUE(same_png(r.out / "thumbs" / "cup" / "flipped.png", frame({5, 5, 20, 20}, {255, 0, 0})));
  EXPECT_EQ(r.outcome.results_json["results"]["thumbs"]["files"],
            nlohmann::json::parse(R"(["thumbs/cup.png", "thumbs/cup/flipped.png"])"));
}

TEST(WriteImage, PatternFieldsNameEveryPacket) {
  const auto r = run("image-fields", R"(
graph: image_fields
nodes:
  - id: src
    type: test.sig.Emit
    params:
      packets:
        - {object: cup, trial: 0, behaviour: look, image: {rect: [1, 2, 10, 5], bgr: [0, 0, 255]}}
        - {object: cup, trial: 1, behaviour: look, image: {rect: [30, 20, 10, 5], bgr: [0, 255, 0]}}
    outputs: {image: img}
  - {id: frames, type: io.WriteImage, params: {path: "{behaviour}/{object}_{trial}_{n}.png"}, inputs: {in: img}}
)");
  ASSERT_TRUE(r.outcome.ok()) << r.error();
  EXPECT_TRUE(same_png(r.out / "look" / "cup_0_0.png", frame({1, 2, 10, 5}, {0, 0, 255})));
  EXPECT_TRUE(same_png(r.out / "look" / "cup_1_1.png", frame({30, 20, 10, 5}, {0, 255, 0})));
}

TEST(WriteImage, TwoPacketsOnOneFileAreAnError) {
  const auto r = run("image-clash", R"(
graph: image_clash
nodes:
  - id: src
    type: test.sig.Emit
    params: {packets: [{object: cup, trial: 0, image: {}}, {object: cup, trial: 1, image: {}}]}
    outputs: {image: img}
  - {id: frames, type: io.WriteImage, params: {path: "{object}.png"}, inputs: {in: img}}
)");
  ASSERT_FALSE(r.outcome.ok());
  EXPECT_NE(r.error().find("packets 0 and 1 both map to 'cup.png'"), std::string::npos) << r.error();
}

TEST(WriteImage, PathMustBePng) {
  const auto r = run("image-ext", R"(
graph: image_ext
nodes:
  - {id: src, type: test.sig.Emit, params: {packets: [{object: cup, image: {}}]}, outputs: {image: img}}
  - {id: frames, type: io.WriteImage, params: {path: "{object}.jpg"}, inputs: {in: img}}
)");
  ASSERT_FALSE(r.outcome.diagnostics.ok()) << "validation should find it: " << r.error();
  EXPECT_NE(r.outcome.diagnostics.to_string().find("param 'path': must end in .png"), std::string::npos) << r.error();
}

// The first frame is the empty table (ObjectCrop's background); the next shows a 10x8 object.
TEST(ObjectCropColourCrop, IsTheColourFrameUnderTheBoxWithAMargin) {
  const auto r = run("colour-crop", R"(
graph: colour_crop
nodes:
  - id: src
    type: test.sig.Emit
    params:
      packets:
        - {object: cup, trial: 0, image: {}}
        - {object: cup, trial: 0, image: {rect: [20, 10, 10, 8], bgr: [30, 90, 200]}}
        - {object: cup, trial: 0, image: {rect: [2, 2, 10, 8], bgr: [30, 90, 200]}}
    outputs: {image: img, depth: dep}
  - id: crop
    type: vision.ObjectCrop
    params: {emit: first, min_area: 10, margin: 3}
    inputs: {image: img, depth: dep}
    outputs: {colour_crop: thumb}
  - {id: thumbs, type: io.WriteImage, params: {path: "{object}.png", once_per: object}, inputs: {in: thumb}}
)");
  ASSERT_TRUE(r.outcome.ok()) << r.error();
  cv::Mat want(14, 16, CV_8UC3, cv::Scalar(128, 128, 128));
  cv::rectangle(want, cv::Rect(3, 3, 10, 8), cv::Scalar(30, 90, 200), cv::FILLED);
  EXPECT_TRUE(same_png(r.out / "cup.png", want));
}

TEST(ObjectCropColourCrop, TheMarginIsClippedAtTheFrameEdge) {
  const auto r = run("colour-crop-edge", R"(
graph: colour_crop_edge
nodes:
  - id: src
    type: test.sig.Emit
    params: {packets: [{object: cup, trial: 0, image: {}}, {object: cup, trial: 0, image: {rect: [1, 0, 10, 8], bgr: [30, 90, 200]}}]}
    outputs: {image: img, depth: dep}
  - {id: crop, type: vision.ObjectCrop, params: {min_area: 10, margin: 3}, inputs: {image: img, depth: dep}, outputs: {colour_crop: thumb}}
  - {id: thumbs, type: io.WriteImage, params: {path: "{object}.png"}, inputs: {in: thumb}}
)");
  ASSERT_TRUE(r.outcome.ok()) << r.error();
  cv::Mat want(11, 14, CV_8UC3, cv::Scalar(128, 128, 128));  // x 0..13 (1 - 3 clipped to 0), y 0..10
  cv::rectangle(want, cv::Rect(1, 0, 10, 8), cv::Scalar(30, 90, 200), cv::FILLED);
  EXPECT_TRUE(same_png(r.out / "cup.png", want));
}

}  // namespace
}  // namespace grounded::io
