#include <gtest/gtest.h>

#include "nodes/vision/object_crop.h"
#include "tests/nodes/vision/synthetic.h"

namespace grounded::vision {
namespace {

using namespace testing;

cv::Mat gradient_depth() {
  cv::Mat d(240, 320, CV_32FC1);
  for (int v = 0; v < 240; ++v)
    for (int u = 0; u < 320; ++u) d.at<float>(v, u) = float(0.5 + 0.001 * u + 0.0001 * v);
  return d;
}

TEST(ObjectCrop, CropOfADrawnObjectIsTheExpectedBlock) {
  const cv::Mat background = table();
  cv::Mat img = background.clone();
  cv::rectangle(img, cv::Rect(200, 100, 60, 60), cv::Scalar(30, 90, 200), cv::FILLED);
  img.at<cv::Vec3b>(400, 600) = cv::Vec3b(255, 255, 255);  // a speck of noise
  const cv::Mat depth = gradient_depth();
  const auto crop = crop_object(img, background, depth);
  ASSERT_TRUE(crop.has_value());
  EXPECT_EQ(crop->box, cv::Rect(200, 100, 60, 60));
  EXPECT_EQ(crop->depth_box, cv::Rect(100, 50, 30, 30));
  ASSERT_EQ(crop->depth.size(), cv::Size(30, 30));
  for (int v = 0; v < 30; ++v)
    for (int u = 0; u < 30; ++u) ASSERT_EQ(crop->depth.at<float>(v, u), depth.at<float>(50 + v, 100 + u)) << v << "," << u;
  const Eigen::RowVectorXd row = flatten_crop(crop->depth);
  ASSERT_EQ(row.size(), 900);
  EXPECT_EQ(row(31), double(depth.at<float>(51, 101)));  // row-major
}

TEST(ObjectCrop, LargerBoxIsAreaAveraged) {
  const cv::Mat background = table();
  cv::Mat img = background.clone();
  cv::rectangle(img, cv::Rect(100, 100, 120, 120), kRed, cv::FILLED);  // depth box 60x60 -> 2x2 averaging
  cv::Mat depth(240, 320, CV_32FC1, cv::Scalar(2.0f));
  depth(cv::Rect(50, 50, 60, 60)).setTo(1.0f);
  depth(cv::Rect(50, 50, 30, 60)).setTo(0.5f);  // left half nearer
  const auto crop = crop_object(img, background, depth);
  ASSERT_TRUE(crop);
  EXPECT_FLOAT_EQ(crop->depth.at<float>(0, 0), 0.5f);
  EXPECT_FLOAT_EQ(crop->depth.at<float>(29, 14), 0.5f);
  EXPECT_FLOAT_EQ(crop->depth.at<float>(10, 15), 1.0f);
  EXPECT_FLOAT_EQ(crop->depth.at<float>(29, 29), 1.0f);
}

TEST(ObjectCrop, MissingDepthIsFilledFromTheNeighbouringReadings) {
  cv::Mat d(5, 5, CV_32FC1, cv::Scalar(1.0f));
  d.at<float>(2, 2) = 0.0f;  // one hole among readings of 1 m
  d.at<float>(0, 0) = 0.0f;
  d.at<float>(0, 4) = 2.0f;
  d.at<float>(0, 3) = 0.0f;  // between a 1 m and a 2 m reading
  fill_missing_depth(d);
  EXPECT_EQ(d.at<float>(2, 2), 1.0f);
  EXPECT_EQ(d.at<float>(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(d.at<float>(0, 3), 6.0f / 5.0f);  // (1 + 2 + 1 + 1 + 1) / 5 neighbours with readings

  // a band two pixels wide fills outward, the second pass from the first's values
  cv::Mat band(1, 4, CV_32FC1, cv::Scalar(0.0f));
  band.at<float>(0, 0) = 3.0f;
  fill_missing_depth(band);
  for (int u = 0; u < 4; ++u) EXPECT_EQ(band.at<float>(0, u), 3.0f) << u;

  cv::Mat none(3, 3, CV_32FC1, cv::Scalar(0.0f));  // nothing to fill from
  fill_missing_depth(none);
  EXPECT_EQ(cv::countNonZero(none), 0);
  cv::Mat wrong(3, 3, CV_8UC1);
  EXPECT_THROW(fill_missing_depth(wrong), std::invalid_argument);
}

TEST(ObjectCrop, MissingDepthAtTheSilhouetteIsFilledUnlessAskedNotTo) {
  const cv::Mat background = table();
  cv::Mat img = background.clone();
  cv::rectangle(img, cv::Rect(200, 100, 60, 60), kRed, cv::FILLED);
  cv::Mat depth(240, 320, CV_32FC1, cv::Scalar(0.9f));
  depth.col(100).setTo(0.0f);  // the box's left column has no reading
  const auto filled = crop_object(img, background, depth);
  ASSERT_TRUE(filled);
  EXPECT_EQ(filled->depth.at<float>(10, 0), 0.9f);
  ObjectCropOptions raw;
  raw.fill_missing = false;
  const auto kept = crop_object(img, background, depth, raw);
  ASSERT_TRUE(kept);
  EXPECT_EQ(kept->depth.at<float>(10, 0), 0.0f);
  EXPECT_EQ(cv::countNonZero(depth.col(100)), 0);  // the input is not touched
}

TEST(ObjectCrop, NoForegroundGivesNothing) {
  const cv::Mat background = table();
  EXPECT_FALSE(crop_object(background, background, gradient_depth()).has_value());
}

TEST(ObjectCrop, RejectsBadInput) {
  const cv::Mat bg = table();
  EXPECT_THROW(crop_object(bg, table(320, 240), gradient_depth()), std::invalid_argument);
  EXPECT_THROW(crop_object(bg, bg, cv::Mat()), std::invalid_argument);
  ObjectCropOptions o;
  o.size = 0;
  EXPECT_THROW(crop_object(bg, bg, gradient_depth(), o), std::invalid_argument);
}

}  // namespace
}  // namespace grounded::vision
