#include "nodes/movement/co_movement.h"
#include "nodes/movement/detect.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace grounded::movement {
namespace {

TEST(Detect, RawMovementIsStrictlyAboveDelta) {
  Eigen::MatrixXd track(4, 2);
  track << 0, 0, 3, 4, 3, 4, 3, 4.1;
  EXPECT_EQ(raw_movement(track, 4.9), (Signal{0, 1, 0, 0}));
  EXPECT_EQ(raw_movement(track, 5.0), (Signal{0, 0, 0, 0}));  // displacement 5 is not > 5
  EXPECT_EQ(raw_movement(track, 0.05), (Signal{0, 1, 0, 1}));
  Eigen::MatrixXd xyz(3, 3);  // z counts in the norm (chapter 4: [x, y, z])
  xyz << 0, 0, 0, 0, 0, 11, 6, 8, 11;
  EXPECT_EQ(raw_movement(xyz, 10.0), (Signal{0, 1, 0}));
}

TEST(Detect, BoxFilterIsACentredMajority) {
  EXPECT_EQ(box_filter({0, 1, 0, 0, 0, 1, 1, 1, 0}, 3), (Signal{0, 0, 0, 0, 0, 1, 1, 1, 0}));
  EXPECT_EQ(box_filter({1, 1, 0, 1, 1}, 5), (Signal{1, 1, 1, 1, 1}));  // ends: 2 of 3, 3 of 4
  EXPECT_EQ(box_filter({1, 0, 1, 0, 0, 0}, 5), (Signal{1, 0, 0, 0, 0, 0}));
  EXPECT_EQ(box_filter({1, 0, 1}, 1), (Signal{1, 0, 1}));
  EXPECT_EQ(box_filter({}, 5), Signal{});
}

TEST(Detect, DetectFiltersTheRawSignal) {
  // x moves 3 px per frame for frames 1..6, with a one-frame 20 px jump at 10.
  Eigen::MatrixXd track = Eigen::MatrixXd::Zero(14, 2);
  for (int t = 1; t < 14; ++t) track(t, 0) = track(t - 1, 0) + (t <= 6 ? 3.0 : 0.0);
  track.block(10, 1, 4, 1).setConstant(20);  // one jump, a single raw event
  DetectOptions chapter5{2.5, 3};
  EXPECT_EQ(raw_movement(track, 2.5), (Signal{0, 1, 1, 1, 1, 1, 1, 0, 0, 0, 1, 0, 0, 0}));
  EXPECT_EQ(detect_movement(track, chapter5), (Signal{0, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0}));
}

TEST(Detect, RejectsBadInput) {
  Eigen::MatrixXd track = Eigen::MatrixXd::Zero(5, 2);
  EXPECT_THROW(detect_movement(track, {10.0, 4}), std::invalid_argument);
  EXPECT_THROW(detect_movement(track, {-1.0, 5}), std::invalid_argument);
  EXPECT_THROW(detect_movement(Eigen::MatrixXd::Zero(5, 4)), std::invalid_argument);
  track(3, 1) = NAN;
  try {
    detect_movement(track);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("row 3, column 1"), std::string::npos) << e.what();
  }
}

TEST(CoMovement, FeaturesByHand) {
  Eigen::MatrixXd block(5, 2), object(5, 2);
  block << 0, 0, 1, 0, 2, 0, 3, 0, 4, 0;  // net (4, 0)
  object << 10, 10, 10, 10, 11, 10, 12, 10, 13, 13;  // net (3, 3)
  const Signal block_moving{0, 1, 1, 1, 1}, object_moving{0, 0, 1, 1, 1};
  const CoMovement f = co_movement(block, object, block_moving, object_moving);
  EXPECT_DOUBLE_EQ(f.f1, 1.0);  // the block moved in all 3 object-moving frames
  EXPECT_DOUBLE_EQ(f.f2, std::sqrt(1.0 + 9.0));
  EXPECT_DOUBLE_EQ(co_movement(block, object, Signal{0, 0, 0, 1, 1}, object_moving).f1, 2.0 / 3.0);
  EXPECT_EQ(co_movement(block, object, block_moving, Signal(5, 0)).f1, 0.0);  // object never moved
  EXPECT_THROW(co_movement(block, object, block_moving, Signal(4, 0)), std::invalid_argument);
  EXPECT_THROW(co_movement(block, Eigen::MatrixXd::Zero(5, 3), block_moving, object_moving), std::invalid_argument);
}

TEST(CoMovement, DetectingOverloadAndSequence) {
  Eigen::MatrixXd block = Eigen::MatrixXd::Zero(8, 2), object = Eigen::MatrixXd::Zero(8, 2);
  for (int t = 1; t < 8; ++t) {
    block(t, 0) = block(t - 1, 0) + 12;  // moves every frame
    object(t, 0) = object(t - 1, 0) + (t >= 4 ? 12 : 0);
  }
  const CoMovement f = co_movement(block, object);  // chapter 4 defaults: 10 px, width 5
  EXPECT_DOUBLE_EQ(f.f1, 1.0);
  EXPECT_DOUBLE_EQ(f.f2, 84.0 - 48.0);
  const Eigen::MatrixXd m = movement_sequence({1, 0, 1}, {0, 0, 1});
  Eigen::MatrixXd expected(2, 3);
  expected << 1, 0, 1, 0, 0, 1;
  EXPECT_EQ(m, expected);
  EXPECT_THROW(movement_sequence({1}, {1, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace grounded::movement
