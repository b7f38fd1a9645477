// The vision nodes through the graph engine, fed by a test source that draws
// synthetic colour and depth frames with known positions.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/graph_runner.h"
#include "engine/progress_display.h"
#include "engine/registry.h"
#include "nodes/data/image.h"
#include "tests/nodes/vision/synthetic.h"

namespace grounded::vision {
namespace {

using namespace testing;

// vision_test.Scene: `interactions` interactions of `frames` frames each
// (object "cup", trials 0, 1, ...), 50 ms apart. A red disk (the block) moves
// along x = 100 + 10 t, y = 200 (t = frame in the interaction), 0.8 m away on
// a 1.0 m table; a blue square (the object) stands at (400, 300), hidden by a
// dark hand at frames 2 and 3 of every interaction. scenario "flicker": the
// disk is still at (100, 200) and a big red patch flashes at frame 3.
// scenario "crop": frame 0 of the stream is the empty table, then a 60x60
// object at (200, 100) over a depth gradient.
class SceneSource : public Node {
 public:
  static Contract contract() {
    return Contract("vision_test.Scene", "synthetic RGB-D frames")
        .output("image", "Image", "640x480 colour")
        .output("depth", "DepthImage", "320x240 depth")
        .param_int("frames", 6, "frames per interaction", 1, 1000)
        .param_int("interactions", 2, "interactions", 1, 100)
        .param_enum("scenario", {"move", "flicker", "crop"}, "move", "what to draw");
  }
  Status process(Context& ctx) override {
    const int frames = ctx.param<int>("frames"), total = frames * ctx.param<int>("interactions");
    if (next_ >= total) {
      ctx.stop();
      return {};
    }
    const int t = next_ % frames;
    auto meta = std::make_shared<Metadata>();
    meta->object = "cup";
    meta->trial = next_ / frames;
    meta->behaviour = "push";
    const std::string scenario = ctx.param<std::string>("scenario");
    cv::Mat img = table();
    cv::Mat depth(240, 320, CV_32FC1, cv::Scalar(1.0f));
    if (scenario == "crop") {
      for (int v = 0; v < 240; ++v)
        for (int u = 0; u < 320; ++u) depth.at<float>(v, u) = float(0.5 + 0.001 * u + 0.0001 * v);
      if (next_ > 0) cv::rectangle(img, cv::Rect(200, 100, 60, 60), cv::Scalar(30, 90, 200), cv::FILLED);
    } else {
      const cv::Point block = scenario == "move" ? cv::Point(100 + 10 * t, 200) : cv::Point(100, 200);
      disk(img, block, 15, kRed);
      cv::circle(depth, block / 2, 7, cv::Scalar(0.8f), cv::FILLED);
      cv::rectangle(img, cv::Rect(380, 280, 41, 41), kBlue, cv::FILLED);
      if (scenario == "move" && (t == 2 || t == 3))
        cv::rectangle(img, cv::Rect(360, 260, 80, 80), cv::Scalar(40, 40, 40), cv::FILLED);
      if (scenario == "flicker" && t == 3) cv::rectangle(img, cv::Rect(480, 40, 90, 90), kRed, cv::FILLED);
    }
    const Timestamp ts = Timestamp(next_) * 50'000'000;
    ctx.emit_at("image", data::Image{img}, ts, meta);
    ctx.emit_at("depth", data::DepthImage{depth}, ts, meta);
    ++next_;
    return {};
  }

 private:
  int next_ = 0;
};
GROUNDED_REGISTER_NODE(SceneSource);

RunOutcome run(const std::string& name, const std::string& yaml, ProgressDisplay* display = nullptr) {
  const auto dir = std::filesystem::path(GROUNDED_BINARY_DIR) / "test-tmp" / ("vision-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "graph.yaml") << yaml;
  RunRequest req;
  req.graph_path = (dir / "graph.yaml").string();
  req.output_dir = dir / "out";
  req.progress = display;
  return run_graph_file(req);
}

std::string error_text(const RunOutcome& out) {
  return out.diagnostics.to_string() + (out.status ? "" : out.status.error().to_string());
}

const char* kFeatures = R"(features: [{name: block, h: [170, 10], s: [100, 255], v: [80, 255]},
                                   {name: object, h: [95, 115], s: [100, 255], v: [80, 255], expected_area: 1681}])";

TEST(VisionGraph, TrackerEmitsOneTrackPerInteractionWithDepthAndOcclusion) {
  const auto out = run("tracker", std::string(R"(
graph: tracker
nodes:
  - {id: scene, type: vision_test.Scene, outputs: {image: img, depth: dep}}
  - id: tracker
    type: vision.ColorBlobTracker
    params: {)") + kFeatures + R"(}
    inputs: {image: img, depth: dep}
    outputs: {track: track, confidence: conf}
  - {id: tracks, type: io.WriteJson, params: {all: true}, inputs: {in: track}}
  - {id: conf, type: io.WriteJson, params: {all: true}, inputs: {in: conf}}
  - {id: move, type: movement.Detect, params: {delta: 5, width: 1}, inputs: {track: track}, outputs: {movement: mv}}
  - {id: moving, type: io.WriteJson, params: {all: true}, inputs: {in: mv}}
)");
  ASSERT_TRUE(out.ok()) << error_text(out);
  const auto& r = out.results_json["results"];
  ASSERT_EQ(r["tracks"].size(), 2u);  // trials 0 and 1
  for (const auto& track : r["tracks"]) {
    ASSERT_EQ(track["block"].size(), 6u);
    for (int t = 0; t < 6; ++t) {
      EXPECT_NEAR(track["block"][t][0].get<double>(), 100 + 10 * t, 1.0);
      EXPECT_NEAR(track["block"][t][1].get<double>(), 200, 1.0);
      EXPECT_NEAR(track["block"][t][2].get<double>(), 0.8, 1e-6);  // z from the 320x240 depth image
      EXPECT_NEAR(track["object"][t][0].get<double>(), 400, 1.0);  // last known while hidden
      EXPECT_NEAR(track["object"][t][2].get<double>(), 1.0, 1e-6);
    }
  }
  const auto& conf = r["conf"][0]["values"];
  EXPECT_DOUBLE_EQ(conf[1][1].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(conf[2][1].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(conf[3][1].get<double>(), 0.0);
  // movement.Detect consumes the Track: the block moves 10 px per frame, the object never.
  const auto& mv = r["moving"][0];
  EXPECT_EQ(mv["rows"], nlohmann::json::parse(R"(["block", "object"])"));
  EXPECT_EQ(mv["values"][0], nlohmann::json::parse("[0, 1, 1, 1, 1, 1]"));
  EXPECT_EQ(mv["values"][1], nlohmann::json::parse("[0, 0, 0, 0, 0, 0]"));
}

// A feature the camera never shows is one note for the run, not one per interaction: a block
// hidden in a tall container is never seen in hundreds of a chapter's interactions.
TEST(VisionGraph, TrackerSaysOnceWhichInteractionsNeverShowedAFeature) {
  std::string printed;
  ProgressDisplay::Options o;
  o.mode = ProgressDisplay::Mode::Lines;
  o.write = [&](std::string_view s) { printed += s; };
  ProgressDisplay display(std::move(o));
  const auto out = run("tracker-never-seen", R"(
graph: tracker_never_seen
nodes:
  - {id: scene, type: vision_test.Scene, params: {interactions: 5}, outputs: {image: img}}
  - id: tracker
    type: vision.ColorBlobTracker
    params: {features: [{name: block, h: [170, 10], s: [100, 255], v: [80, 255]},
                        {name: ghost, h: [50, 70], s: [100, 255], v: [80, 255]}]}
    inputs: {image: img}
    outputs: {track: track}
  - {id: tracks, type: io.WriteJson, params: {all: true}, inputs: {in: track}}
)", &display);
  ASSERT_TRUE(out.ok()) << error_text(out);
  EXPECT_EQ(out.results_json["results"]["tracks"].size(), 5u);
  EXPECT_NE(printed.find("[tracker] feature 'ghost' never seen in 5 of 5 interactions (their tracks of it are all "
                         "zeros): cup/0, cup/1, cup/2 and 2 more\n"),
            std::string::npos)
      << printed;
  EXPECT_EQ(printed.find("'block'"), std::string::npos) << printed;
}

// Either dense flow, chosen by the graph file (DIS around the blobs, as chapter 6 runs it).
TEST(VisionGraph, FlowCapHoldsAStillBlobThroughAColourFlicker) {
  for (const std::string params : {"{}", "{method: dis, roi_margin: 64}"}) {
    SCOPED_TRACE(params);
    const auto out = run("flowcap", std::string(R"(
graph: flowcap
nodes:
  - {id: scene, type: vision_test.Scene, params: {scenario: flicker, interactions: 1}, outputs: {image: img}}
  - id: tracker
    type: vision.ColorBlobTracker
    params: {)") + kFeatures + R"(}
    inputs: {image: img}
    outputs: {track: raw, frames: rows}
  - {id: cap, type: vision.FlowCap, params: )" + params + R"(, inputs: {image: img, frames: rows}, outputs: {track: capped}}
  - {id: raw, type: io.WriteJson, inputs: {in: raw}}
  - {id: capped, type: io.WriteJson, inputs: {in: capped}}
)");
    ASSERT_TRUE(out.ok()) << error_text(out);
    const auto& r = out.results_json["results"];
    EXPECT_GT(r["raw"]["block"][3][0].get<double>(), 500.0);  // the tracker jumped to the flicker
    for (int t = 0; t < 6; ++t) {
      EXPECT_NEAR(r["capped"]["block"][t][0].get<double>(), 100, 1.0) << t;
      EXPECT_NEAR(r["capped"]["block"][t][1].get<double>(), 200, 1.0) << t;
    }
  }
}

TEST(VisionGraph, ObjectCropGivesTheDepthUnderTheObject) {
  const auto out = run("crop", R"(
graph: crop
nodes:
  - {id: scene, type: vision_test.Scene, params: {scenario: crop, frames: 3, interactions: 2}, outputs: {image: img, depth: dep}}
  - {id: crop, type: vision.ObjectCrop, params: {emit: first}, inputs: {image: img, depth: dep}, outputs: {crop: c}}
  - {id: crops, type: io.WriteJson, params: {all: true}, inputs: {in: c}}
)");
  ASSERT_TRUE(out.ok()) << error_text(out);
  const auto& r = out.results_json["results"];
  ASSERT_EQ(r["crops"].size(), 2u);  // one per interaction
  EXPECT_EQ(r["crops"][0]["rows"], nlohmann::json::parse(R"(["cup/0"])"));
  EXPECT_EQ(r["crops"][1]["rows"], nlohmann::json::parse(R"(["cup/1"])"));
  const auto& row = r["crops"][0]["values"][0];
  ASSERT_EQ(row.size(), 900u);
  for (int v = 0; v < 30; v += 7)
    for (int u = 0; u < 30; u += 7)
      EXPECT_EQ(row[v * 30 + u].get<double>(), double(float(0.5 + 0.001 * (100 + u) + 0.0001 * (50 + v))));
  EXPECT_EQ(r["crop"]["crops"], 2);
}

TEST(VisionGraph, BadFeatureParameterIsNamed) {
  const auto out = run("badparam", R"(
graph: badparam
nodes:
  - {id: scene, type: vision_test.Scene, outputs: {image: img}}
  - {id: tracker, type: vision.ColorBlobTracker, params: {features: [{name: block, h: [0, 300]}]}, inputs: {image: img}, outputs: {track: t}}
  - {id: out, type: io.WriteJson, inputs: {in: t}}
)");
  ASSERT_FALSE(out.diagnostics.ok()) << "validation should find it: " << error_text(out);
  EXPECT_NE(out.diagnostics.to_string().find("node 'tracker': param 'features': features[0] ('block'): h_max = 300 outside [0, 179]"),
            std::string::npos)
      << error_text(out);
}

TEST(ImageTypes, ByteFormsRoundTripAndJsonSummaries) {
  const PayloadType* image = PayloadTypeRegistry::instance().find("Image");
  const PayloadType* depth = PayloadTypeRegistry::instance().find("DepthImage");
  ASSERT_TRUE(image && depth);
  ASSERT_TRUE(image->serializable() && depth->serializable());
  data::Image img{table(64, 48)};
  disk(img.bgr, {20, 20}, 5, kRed);
  const auto bytes = image->serialize(&img);
  auto back = image->deserialize(bytes);
  ASSERT_TRUE(back);
  const auto& got = *static_cast<const data::Image*>(back->get());
  EXPECT_EQ(cv::norm(got.bgr, img.bgr, cv::NORM_INF), 0.0);
  EXPECT_EQ(image->to_json(&img)["width"], 64);

  data::DepthImage d{cv::Mat(24, 32, CV_32FC1, cv::Scalar(1.5f))};
  d.metres.at<float>(3, 4) = 0.0f;
  auto dback = depth->deserialize(depth->serialize(&d));
  ASSERT_TRUE(dback);
  EXPECT_EQ(cv::norm(static_cast<const data::DepthImage*>(dback->get())->metres, d.metres, cv::NORM_INF), 0.0);
  const auto j = depth->to_json(&d);
  EXPECT_EQ(j["missing"], 1);
  EXPECT_DOUBLE_EQ(j["min_m"].get<double>(), 1.5);
  // A truncated payload is an error, not a crash; so is the wrong pixel type.
  EXPECT_FALSE(depth->deserialize(std::string_view(depth->serialize(&d)).substr(0, 100)));
  EXPECT_FALSE(image->deserialize(depth->serialize(&d)));
}

}  // namespace
}  // namespace grounded::vision
