#include <gtest/gtest.h>

#include <cmath>

#include "nodes/vision/color_blob_tracker.h"
#include "tests/nodes/vision/synthetic.h"

namespace grounded::vision {
namespace {

using namespace testing;

BlobTrackerOptions two_features() {
  BlobTrackerOptions o;
  o.features = {{"block", red_range(), 0.0}, {"object", blue_range(), 0.0}};
  return o;
}

TEST(LargestBlob, PicksTheLargestAndItsExactCentroid) {
  cv::Mat img = table();
  disk(img, {100, 100}, 5, kRed);
  cv::rectangle(img, cv::Rect(300, 200, 40, 20), kRed, cv::FILLED);  // centroid (319.5, 209.5)
  const Blob b = largest_blob(colour_mask(img, red_range()));
  ASSERT_TRUE(b.found);
  EXPECT_EQ(b.area, 800);
  EXPECT_DOUBLE_EQ(b.x, 319.5);
  EXPECT_DOUBLE_EQ(b.y, 209.5);
  EXPECT_EQ(b.box, cv::Rect(300, 200, 40, 20));
}

TEST(LargestBlob, TieGoesToTheTopmostThenLeftmost) {
  cv::Mat img = table();
  cv::rectangle(img, cv::Rect(400, 50, 10, 10), kRed, cv::FILLED);
  cv::rectangle(img, cv::Rect(100, 50, 10, 10), kRed, cv::FILLED);
  cv::rectangle(img, cv::Rect(10, 300, 10, 10), kRed, cv::FILLED);
  const Blob b = largest_blob(colour_mask(img, red_range()));
  EXPECT_DOUBLE_EQ(b.x, 104.5);
  EXPECT_DOUBLE_EQ(b.y, 54.5);
}

// The tracker's one-pass segmentation must be exactly the per-range masks it replaced: the same
// pixels, the same boxes, the same largest blobs. Random HSV noise with seeded blobs of several
// colours, ranges that wrap around red, an empty range and one that holds everywhere.
TEST(RangeBits, AreExactlyThePerRangeMasks) {
  cv::RNG rng(7);
  const std::vector<HsvRange> ranges = {red_range(),
                                        blue_range(),
                                        green_range(),
                                        {175, 3, 0, 255, 0, 255},    // wraps, every S and V
                                        {0, 179, 0, 255, 0, 255},    // holds everywhere
                                        {90, 90, 255, 255, 255, 255},  // one exact colour
                                        {20, 40, 60, 200, 30, 90},
                                        {179, 0, 100, 255, 100, 255}};  // the two ends of H
  for (int trial = 0; trial < 20; ++trial) {
    cv::Mat bgr = table(160 + trial, 120 + 2 * trial);
    if (trial % 2) rng.fill(bgr, cv::RNG::UNIFORM, 0, 256);  // every colour at random
    for (int k = 0; k < 6; ++k)
      disk(bgr, {rng.uniform(0, bgr.cols), rng.uniform(0, bgr.rows)}, rng.uniform(1, 20),
           k % 3 == 0 ? kRed : k % 3 == 1 ? kBlue : kGreen);
    const cv::Mat hsv = hsv_image(bgr);
    const RangeBits bits = hsv_range_bits(hsv, ranges);
    ASSERT_EQ(bits.boxes.size(), ranges.size());
    for (size_t f = 0; f < ranges.size(); ++f) {
      const cv::Mat mask = hsv_mask(hsv, ranges[f]);
      cv::Mat from_bits;
      cv::bitwise_and(bits.bits, cv::Scalar(double(1u << f)), from_bits);
      EXPECT_EQ(cv::countNonZero((mask != 0) != (from_bits != 0)), 0) << "trial " << trial << " range " << f;
      EXPECT_EQ(bits.boxes[f], cv::boundingRect(mask)) << "trial " << trial << " range " << f;
      for (int min_area : {1, 20}) {
        const Blob a = largest_blob(mask, min_area), b = largest_blob(bits, int(f), min_area);
        EXPECT_EQ(a.found, b.found);
        EXPECT_EQ(a.area, b.area);
        EXPECT_EQ(a.box, b.box);
        EXPECT_EQ(a.x, b.x);  // bit for bit
        EXPECT_EQ(a.y, b.y);
      }
    }
  }
}

TEST(RangeBits, RejectMoreThanEightRangesAndANonHsvImage) {
  const cv::Mat hsv = hsv_image(table(8, 8));
  EXPECT_THROW(hsv_range_bits(hsv, std::vector<HsvRange>(9)), std::invalid_argument);
  EXPECT_THROW(hsv_range_bits(cv::Mat(8, 8, CV_8UC1, cv::Scalar(0)), {red_range()}), std::invalid_argument);
  EXPECT_THROW(largest_blob(hsv_range_bits(hsv, {red_range()}), 1), std::invalid_argument);
}

// More features than one pass holds (8): the ninth is found as the first.
TEST(ColorBlobTracker, TracksMoreThanEightFeatures) {
  BlobTrackerOptions o;
  for (int i = 0; i < 9; ++i) o.features.push_back({"f" + std::to_string(i), i == 8 ? red_range() : blue_range(), 0.0});
  ColorBlobTracker tracker(o);
  cv::Mat img = table();
  disk(img, {100, 200}, 10, kRed);
  disk(img, {400, 300}, 10, kBlue);
  const auto& obs = tracker.update(img);
  ASSERT_EQ(obs.size(), 9u);
  EXPECT_DOUBLE_EQ(obs[8].x, 100.0);
  EXPECT_DOUBLE_EQ(obs[0].x, 400.0);
  EXPECT_DOUBLE_EQ(obs[7].y, 300.0);
}

TEST(ColorBlobTracker, CentroidsFollowKnownPathsWithinAPixel) {
  ColorBlobTracker tracker(two_features());
  for (int t = 0; t < 20; ++t) {
    cv::Mat img = table();
    const cv::Point block(100 + 7 * t, 300 - 3 * t), object(500 - 4 * t, 120 + 5 * t);
    disk(img, block, 12, kRed);
    cv::rectangle(img, cv::Rect(object.x - 30, object.y - 20, 61, 41), kBlue, cv::FILLED);
    const auto& obs = tracker.update(img);
    ASSERT_EQ(obs.size(), 2u);
    EXPECT_TRUE(obs[0].visible);
    EXPECT_NEAR(obs[0].x, block.x, 1.0) << "frame " << t;
    EXPECT_NEAR(obs[0].y, block.y, 1.0) << "frame " << t;
    EXPECT_NEAR(obs[1].x, object.x, 1.0) << "frame " << t;
    EXPECT_NEAR(obs[1].y, object.y, 1.0) << "frame " << t;
    EXPECT_DOUBLE_EQ(obs[1].confidence, 1.0);
  }
  const auto tracks = tracker.finish();
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_EQ(tracks[0].name, "block");
  EXPECT_EQ(tracks[0].positions.rows(), 20);
  EXPECT_EQ(tracks[0].positions.cols(), 2);  // no depth given
  EXPECT_NEAR(tracks[0].positions(19, 0), 100 + 7 * 19, 1.0);
  EXPECT_EQ(tracker.frames(), 0u);
}

TEST(ColorBlobTracker, OcclusionKeepsTheLastPositionAndDropsConfidence) {
  BlobTrackerOptions o = two_features();
  ColorBlobTracker tracker(o);
  for (int t = 0; t < 12; ++t) {
    cv::Mat img = table();
    disk(img, {200 + 5 * t, 240}, 15, kRed);
    disk(img, {450, 240}, 20, kBlue);
    if (t >= 4 && t < 8) cv::rectangle(img, cv::Rect(150, 180, 150, 120), cv::Scalar(40, 40, 40), cv::FILLED);  // hand over it
    if (t == 9) cv::rectangle(img, cv::Rect(450, 200, 40, 80), cv::Scalar(40, 40, 40), cv::FILLED);  // right half hidden
    const auto& obs = tracker.update(img);
    if (t >= 4 && t < 8) {
      EXPECT_FALSE(obs[0].visible) << t;
      EXPECT_EQ(obs[0].confidence, 0.0) << t;
      EXPECT_NEAR(obs[0].x, 200 + 5 * 3, 1.0) << "last known x at frame " << t;
    } else {
      EXPECT_TRUE(obs[0].visible) << t;
      EXPECT_NEAR(obs[0].x, 200 + 5 * t, 1.0) << t;
      EXPECT_DOUBLE_EQ(obs[0].confidence, 1.0) << t;
    }
    if (t == 9) {
      EXPECT_TRUE(obs[1].visible);
      EXPECT_GT(obs[1].confidence, 0.4);  // about half the first sighting's area
      EXPECT_LT(obs[1].confidence, 0.6);
      EXPECT_NEAR(obs[1].x, 450 - 4 * 20 / (3 * M_PI), 1.0);  // centroid of the left half-disk
    }
  }
  const auto tracks = tracker.finish();
  EXPECT_EQ(tracks[0].confidence(5), 0.0);
  EXPECT_NEAR(tracks[0].positions(6, 0), 215, 1.0);
}

TEST(ColorBlobTracker, ExpectedAreaGivesConfidence) {
  BlobTrackerOptions o;
  o.features = {{"block", red_range(), 800.0}};
  ColorBlobTracker tracker(o);
  cv::Mat img = table();
  cv::rectangle(img, cv::Rect(10, 10, 20, 20), kRed, cv::FILLED);  // 400 px
  EXPECT_DOUBLE_EQ(tracker.update(img)[0].confidence, 0.5);
}

TEST(ColorBlobTracker, DepthIsReadAtScaledCoordinates) {
  // 640x480 colour, 320x240 depth whose value encodes its pixel: z = 1 + u/1000 + v/100000.
  cv::Mat depth(240, 320, CV_32FC1);
  for (int v = 0; v < 240; ++v)
    for (int u = 0; u < 320; ++u) depth.at<float>(v, u) = float(1.0 + u / 1000.0 + v / 100000.0);
  BlobTrackerOptions o;
  o.features = {{"block", red_range(), 0.0}};
  ColorBlobTracker tracker(o);
  cv::Mat img = table();
  disk(img, {300, 160}, 10, kRed);
  const auto& obs = tracker.update(img, depth);
  EXPECT_FLOAT_EQ(float(obs[0].z), depth.at<float>(80, 150));
  // A missing reading under the centroid: the median of the blob's depth box.
  cv::Mat holes(240, 320, CV_32FC1, cv::Scalar(2.0f));
  holes.at<float>(80, 150) = 0.0f;
  EXPECT_FLOAT_EQ(float(tracker.update(img, holes)[0].z), 2.0f);
  // Depth the same size as colour reads the same pixel.
  cv::Mat same(480, 640, CV_32FC1, cv::Scalar(0.0f));
  same.at<float>(160, 300) = 0.75f;
  EXPECT_FLOAT_EQ(float(tracker.update(img, same)[0].z), 0.75f);
  const auto tracks = tracker.finish();
  ASSERT_EQ(tracks[0].positions.cols(), 3);
  EXPECT_NEAR(tracks[0].positions(1, 2), 2.0, 1e-6);
}

TEST(ColorBlobTracker, FramesBeforeFirstSightingAreBackFilledAndUnseenFeaturesAreZero) {
  ColorBlobTracker tracker(two_features());
  for (int t = 0; t < 5; ++t) {
    cv::Mat img = table();
    if (t >= 2) disk(img, {320, 240}, 15, kRed);
    tracker.update(img);
  }
  const auto tracks = tracker.finish();
  EXPECT_TRUE(tracks[0].seen);
  EXPECT_NEAR(tracks[0].positions(0, 0), 320, 1e-9);
  EXPECT_NEAR(tracks[0].positions(0, 1), 240, 1e-9);
  EXPECT_EQ(tracks[0].confidence(0), 0.0);
  EXPECT_FALSE(tracks[1].seen);
  EXPECT_TRUE(tracks[1].positions.isZero());
}

TEST(ColorBlobTracker, FinishForgetsTheLastPosition) {
  ColorBlobTracker tracker(two_features());
  cv::Mat img = table();
  disk(img, {100, 100}, 15, kRed);
  tracker.update(img);
  tracker.finish();
  tracker.update(table());
  const auto tracks = tracker.finish();
  EXPECT_FALSE(tracks[0].seen);
  EXPECT_TRUE(tracks[0].positions.isZero());
}

TEST(ColorBlobTracker, RejectsBadInputWithNames) {
  BlobTrackerOptions o;
  EXPECT_THROW(ColorBlobTracker{o}, std::invalid_argument);
  o.features = {{"a", red_range(), 0}, {"a", blue_range(), 0}};
  try {
    ColorBlobTracker t(o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("features[1].name: duplicate 'a'"), std::string::npos) << e.what();
  }
  o.features = {{"a", {0, 10, 200, 100, 0, 255}, 0}};
  EXPECT_THROW(ColorBlobTracker{o}, std::invalid_argument);
  o.features = {{"a", {0, 200, 0, 255, 0, 255}, 0}};
  try {
    ColorBlobTracker t(o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("h_max = 200"), std::string::npos) << e.what();
  }
  ColorBlobTracker ok(two_features());
  EXPECT_THROW(ok.update(cv::Mat(10, 10, CV_8UC1)), std::invalid_argument);
  EXPECT_THROW(ok.update(table(), cv::Mat(10, 10, CV_16UC1)), std::invalid_argument);
  ok.update(table());
  EXPECT_THROW(ok.update(table(), cv::Mat(240, 320, CV_32FC1, cv::Scalar(1.0f))), std::invalid_argument);
}

TEST(ColorBlobTracker, SameResultOnAnyOpenCvThreadCount) {
  auto run = [](int threads) {
    cv::setNumThreads(threads);
    ColorBlobTracker tracker(two_features());
    for (int t = 0; t < 6; ++t) {
      cv::Mat img = table();
      for (int k = 0; k < 30; ++k) disk(img, {20 + 20 * k, 40 + 13 * ((k * 7 + t) % 30)}, 3 + (k % 5), kRed);
      tracker.update(img);
    }
    return tracker.finish()[0].positions;
  };
  const Eigen::MatrixXd a = run(1), b = run(4);
  cv::setNumThreads(-1);
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace grounded::vision
