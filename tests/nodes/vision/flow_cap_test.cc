#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <thread>

#include "nodes/vision/color_blob_tracker.h"
#include "nodes/vision/flow_cap.h"
#include "tests/nodes/vision/synthetic.h"

namespace grounded::vision {
namespace {

using namespace testing;

// A textured green block (stripes of two greens, so the flow has something to
// follow inside it) on a textured table.
// 320x240 keeps Farneback (single-threaded) fast.
cv::Mat frame(cv::Point block, bool flicker, cv::Point flicker_at = {260, 180}) {
  cv::Mat img = table(320, 240);
  for (int y = 0; y < img.rows; y += 16) cv::line(img, {0, y}, {img.cols, y}, cv::Scalar(100, 100, 100), 2);
  for (int x = 0; x < img.cols; x += 16) cv::line(img, {x, 0}, {x, img.rows}, cv::Scalar(150, 150, 150), 2);
  const cv::Rect r(block.x - 25, block.y - 25, 51, 51);
  cv::rectangle(img, r, cv::Scalar(0, 200, 0), cv::FILLED);
  for (int k = 0; k < 51; k += 8) cv::line(img, {r.x + k, r.y}, {r.x + k, r.y + 50}, cv::Scalar(0, 140, 0), 3);
  // A colour flicker: a larger patch of the block's colour somewhere else for one frame.
  if (flicker) cv::rectangle(img, cv::Rect(flicker_at.x - 40, flicker_at.y - 40, 81, 81), cv::Scalar(0, 200, 0), cv::FILLED);
  return img;
}

struct FlowRun {
  std::vector<double> raw_x, out_x, max_flow;
};

FlowRun track(const std::vector<cv::Point>& path, int flicker_frame, const FlowCapOptions& options) {
  BlobTrackerOptions o;
  o.features = {{"block", green_range(), 0.0}};
  ColorBlobTracker tracker(o);
  FlowCap cap(options);
  FlowRun run;
  for (size_t t = 0; t < path.size(); ++t) {
    const cv::Mat img = frame(path[t], int(t) == flicker_frame);
    const auto& obs = tracker.update(img);
    const RawPosition raw{Eigen::Vector2d(obs[0].x, obs[0].y), obs[0].box};
    const auto out = cap.update(img, {raw});
    run.raw_x.push_back(obs[0].x);
    run.out_x.push_back(out[0](0));
    run.max_flow.push_back(t == 0 ? 0.0 : cap.max_flow_in(obs[0].box));
  }
  return run;
}

// The cap's behaviour does not depend on which dense flow feeds it.
class FlowCapWith : public ::testing::TestWithParam<FlowMethod> {
 protected:
  FlowCapOptions options(int roi_margin = -1) const {
    FlowCapOptions o;
    o.method = GetParam();
    o.roi_margin = roi_margin;
    return o;
  }
};
INSTANTIATE_TEST_SUITE_P(Methods, FlowCapWith, ::testing::Values(FlowMethod::farneback, FlowMethod::dis),
                         [](const ::testing::TestParamInfo<FlowMethod>& i) {
                           return std::string(i.param == FlowMethod::dis ? "dis" : "farneback");
                         });

TEST_P(FlowCapWith, StillBlobIgnoresAColourFlicker) {
  std::vector<cv::Point> path(8, cv::Point(100, 100));
  const FlowRun r = track(path, 4, options());
  EXPECT_NEAR(r.raw_x[4], 260, 1.0);  // the tracker jumps to the flicker
  EXPECT_NEAR(r.raw_x[0], 100, 1.0);
  for (size_t t = 0; t < path.size(); ++t) EXPECT_EQ(r.out_x[t], r.raw_x[0]) << "frame " << t;
}

TEST_P(FlowCapWith, MovingBlobPassesThroughAndAFlickerJumpIsCapped) {
  std::vector<cv::Point> path;
  for (int t = 0; t < 10; ++t) path.emplace_back(60 + 4 * t, 100);
  const FlowRun clean = track(path, -1, options());
  for (size_t t = 1; t < path.size(); ++t) {
    EXPECT_GT(clean.max_flow[t], 2.0) << "the flow sees the motion, frame " << t;
    EXPECT_NEAR(clean.out_x[t], path[t].x, 1.0) << "frame " << t;
  }
  const FlowRun flick = track(path, 6, options());
  EXPECT_NEAR(flick.raw_x[6], 260, 1.0);
  const double step = flick.out_x[6] - flick.out_x[5];
  EXPECT_GT(step, 0.0);
  EXPECT_LE(step, 1.5 * 6.0 + 1e-9) << "capped at 1.5 x the largest flow (a few px), not a 300 px jump";
  EXPECT_LT(std::abs(flick.out_x[6] - path[6].x), 10.0);
}

// Flow computed only around the blobs (roi_margin) gives the same capped track as over the whole
// frame: a moving blob passes, a flicker far away is still capped (its box joins the region).
// Farneback's fields agree within 0.5 px in the blob; DIS's within 2 px: its largest vector in a
// box is a noisier statistic (3.1-5.9 px for this 4 px/frame motion), and the number of its
// coarse-to-fine scales follows the image's size, so a region is not solved as the frame is. Where
// a patch of colour appears from nothing (the flicker frame) DIS's largest vector there is
// anything (1.4 px over the frame, 9.3 px in the region); the capped position still agrees.
TEST_P(FlowCapWith, FlowAroundTheBlobsOnlyGivesTheSameTrack) {
  std::vector<cv::Point> path;
  for (int t = 0; t < 10; ++t) path.emplace_back(60 + 4 * t, 100);
  for (int flicker : {-1, 6}) {
    const FlowRun whole = track(path, flicker, options()), roi = track(path, flicker, options(64));
    const double tolerance = GetParam() == FlowMethod::dis ? 2.0 : 0.5;
    for (size_t t = 0; t < path.size(); ++t) {
      EXPECT_NEAR(roi.out_x[t], whole.out_x[t], tolerance) << "frame " << t << " flicker " << flicker;
      const bool appears = int(t) == flicker && GetParam() == FlowMethod::dis;
      if (t > 0 && !appears) {
        EXPECT_NEAR(roi.max_flow[t], whole.max_flow[t], tolerance) << "frame " << t;
      }
    }
  }
}

TEST_P(FlowCapWith, RegionsOnOtherThreadsGiveTheSameBytes) {
  // Two features (the moving block and a still patch of the grid): with roi_margin the regions
  // are separate flow problems; run on two threads, last first, the output is bit for bit the
  // serial one.
  const ParallelFor reversed_on_threads = [](std::size_t n, const std::function<void(std::size_t)>& body) {
    std::vector<std::thread> threads;
    for (std::size_t i = n; i-- > 0;) threads.emplace_back(body, i);
    for (auto& t : threads) t.join();
  };
  auto run = [&](bool parallel) {
    FlowCap cap(options(64));
    std::vector<double> out;
    int calls = 0;
    const ParallelFor counted = [&](std::size_t n, const std::function<void(std::size_t)>& body) {
      ++calls;
      reversed_on_threads(n, body);
    };
    for (int t = 0; t < 8; ++t) {
      const cv::Point at(60 + 5 * t, 100);
      const cv::Mat img = frame(at, false);
      const std::vector<RawPosition> raw{{Eigen::Vector2d(at.x, at.y), cv::Rect(at.x - 25, at.y - 25, 51, 51)},
                                         {Eigen::Vector2d(250, 180), cv::Rect(230, 160, 40, 40)}};
      for (const auto& p : cap.update(img, raw, parallel ? counted : ParallelFor(serial_for))) {
        out.push_back(p(0));
        out.push_back(p(1));
      }
      out.push_back(cap.max_flow_in(raw[0].box));
      out.push_back(cap.max_flow_in(raw[1].box));
    }
    if (parallel) {
      EXPECT_EQ(calls, 7) << "every frame after the first has two regions";
    }
    return out;
  };
  const std::vector<double> serial = run(false), parallel = run(true);
  ASSERT_EQ(serial.size(), parallel.size());
  for (std::size_t i = 0; i < serial.size(); ++i) EXPECT_EQ(serial[i], parallel[i]) << i;
  EXPECT_GT(serial[serial.size() - 2], 1.0) << "the block moved: its region has flow";
}

TEST_P(FlowCapWith, ABatchGivesWhatFrameByFrameGives) {
  // push() a whole interaction (a moving block, a still patch, an occlusion, a jump to cap), then
  // drain() once on two threads, last task first: the same bits as update() frame by frame, with
  // regions around the blobs and over the whole frame. A second batch goes on from the first.
  const ParallelFor reversed_on_threads = [](std::size_t n, const std::function<void(std::size_t)>& body) {
    std::vector<std::thread> threads;
    for (std::size_t i = n; i-- > 0;) threads.emplace_back(body, i);
    for (auto& t : threads) t.join();
  };
  auto raw_at = [](int t) {
    const cv::Point at(60 + 5 * t, 100);
    const Eigen::Vector2d jump = t == 5 ? Eigen::Vector2d(80, 0) : Eigen::Vector2d::Zero();
    return std::vector<RawPosition>{
        {Eigen::Vector2d(at.x, at.y) + jump, t == 3 ? cv::Rect() : cv::Rect(at.x - 25, at.y - 25, 51, 51)},
        {Eigen::Vector2d(250, 180), cv::Rect(230, 160, 40, 40)}};
  };
  for (const int margin : {64, -1}) {
    SCOPED_TRACE(margin);
    FlowCap one(options(margin)), batch(options(margin));
    std::vector<std::vector<Eigen::VectorXd>> expected, got;
    for (int t = 0; t < 9; ++t) expected.push_back(one.update(frame({60 + 5 * t, 100}, false), raw_at(t)));
    for (int t = 0; t < 9; ++t) {
      batch.push(frame({60 + 5 * t, 100}, false), raw_at(t));
      if (t == 5) {
        EXPECT_EQ(batch.queued(), 6u);
        for (auto& o : batch.drain(reversed_on_threads)) got.push_back(o);
        EXPECT_EQ(batch.queued(), 0u);
      }
    }
    for (auto& o : batch.drain(reversed_on_threads)) got.push_back(o);
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t t = 0; t < got.size(); ++t)
      for (std::size_t f = 0; f < got[t].size(); ++f)
        EXPECT_EQ(got[t][f], expected[t][f]) << "frame " << t << ", feature " << f;
    EXPECT_EQ(batch.max_flow_in(raw_at(8)[0].box), one.max_flow_in(raw_at(8)[0].box));
    EXPECT_GT(one.max_flow_in(raw_at(8)[0].box), 1.0) << "the block moved: its region has flow";
  }
}

TEST_P(FlowCapWith, PushRefusesABadFrameAsUpdateDoes) {
  // The error comes at the frame that has it, not when the batch is drained.
  using ::testing::HasSubstr, ::testing::ThrowsMessage;
  FlowCap cap(options(64));
  const std::vector<RawPosition> raw{{Eigen::Vector2d(100, 100), cv::Rect(75, 75, 51, 51)}};
  cap.push(frame({100, 100}, false), raw);
  cap.push(frame({104, 100}, false), raw);
  EXPECT_THAT([&] { cap.push(cv::Mat(120, 160, CV_8UC3, cv::Scalar::all(0)), raw); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("size changed within an interaction")));
  EXPECT_THAT([&] { cap.push(frame({108, 100}, false), {raw[0], raw[0]}); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("feature count changed")));
  EXPECT_THAT([&] { cap.push(frame({108, 100}, false), {{Eigen::Vector3d(1, 2, 3), raw[0].box}}); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("dims of feature 0 changed")));
  EXPECT_EQ(cap.queued(), 2u) << "a refused frame is not queued";
  EXPECT_THROW(cap.update(frame({108, 100}, false), raw), std::logic_error) << "update() would drain them unseen";
  EXPECT_EQ(cap.queued(), 2u);
  EXPECT_EQ(cap.drain().size(), 2u);
}

TEST_P(FlowCapWith, CapIsOneAndAHalfTimesTheLargestFlow) {
  // A position 100 px off is pulled back to exactly prev + 1.5 m along the jump.
  FlowCap cap(options());
  const cv::Mat a = frame({100, 100}, false), b = frame({104, 100}, false);
  const cv::Rect box(75, 75, 51, 51);
  cap.update(a, {{Eigen::Vector2d(100, 100), box}});
  const auto out = cap.update(b, {{Eigen::Vector2d(200, 100), box}});
  const double m = cap.max_flow_in(box);
  EXPECT_GT(m, 2.0);
  EXPECT_NEAR(out[0](0), 100 + 1.5 * m, 1e-9);
  EXPECT_NEAR(out[0](1), 100, 1e-9);
}

TEST(FlowCap, ZPassesThroughAndOcclusionHolds) {
  FlowCap cap;
  const cv::Mat a = frame({100, 100}, false);
  cap.update(a, {{Eigen::Vector3d(200, 200, 1.0), cv::Rect()}});
  const auto out = cap.update(a, {{Eigen::Vector3d(230, 200, 1.25), cv::Rect()}});
  EXPECT_EQ(out[0](0), 200.0);
  EXPECT_EQ(out[0](2), 1.25);
}

// DIS needs 16 px at least: a blob box of a few px at the frame's corner is grown to that inside
// the frame (and its flow read, DIS refusing nothing); a frame smaller than that is refused by name.
TEST(FlowCap, DisGrowsASmallRegionAtTheCornerAndRefusesATinyFrame) {
  FlowCapOptions o;
  o.method = FlowMethod::dis;
  o.roi_margin = 0;
  FlowCap cap(o);
  const cv::Mat a = frame({100, 100}, false), b = frame({104, 100}, false);
  const cv::Rect corner(0, 0, 3, 2);
  cap.update(a, {{Eigen::Vector2d(1, 1), corner}});
  const auto out = cap.update(b, {{Eigen::Vector2d(1, 1), corner}});
  EXPECT_EQ(out[0](0), 1.0);
  EXPECT_TRUE(std::isfinite(cap.max_flow_in(corner)));
  FlowCap small(o);
  try {
    small.update(cv::Mat(12, 40, CV_8UC3, cv::Scalar::all(90)), {});
    ADD_FAILURE() << "a 40 x 12 frame was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("at least 16 x 16 px, got 40 x 12"));
  }
}

TEST(FlowCap, RejectsBadOptionsAndInputs) {
  FlowCapOptions o;
  o.cap_factor = 0;
  EXPECT_THROW(FlowCap{o}, std::invalid_argument);
  o = {};
  o.poly_n = 6;
  EXPECT_THROW(FlowCap{o}, std::invalid_argument);
  FlowCap cap;
  EXPECT_THROW(cap.update(cv::Mat(), {}), std::invalid_argument);
  cap.update(table(), {{Eigen::Vector2d(1, 1), {}}});
  EXPECT_THROW(cap.update(table(320, 240), {{Eigen::Vector2d(1, 1), {}}}), std::invalid_argument);
  EXPECT_THROW(cap.update(table(), {{Eigen::Vector2d(NAN, 1), {}}}), std::invalid_argument);
}

}  // namespace
}  // namespace grounded::vision
