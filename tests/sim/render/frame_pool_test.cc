// FramePool: released frames' memory is reused, live frames are never shared, frames may
// outlive their pool, and the pool holds no more than its budget.
#include "sim/render/frame_pool.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <utility>
#include <vector>

namespace grounded::sim {
namespace {

TEST(FramePool, ReleasedFrameMemoryIsReusedForTheNextFrameOfThatSize) {
  FramePool pool;
  cv::Mat a = pool.make(480, 640, CV_8UC3);
  ASSERT_TRUE(a.isContinuous());
  ASSERT_EQ(a.size(), cv::Size(640, 480));
  ASSERT_EQ(a.type(), CV_8UC3);
  const uchar* where = a.data;
  a.release();
  EXPECT_EQ(pool.free_bytes(), 640u * 480u * 3u);
  const cv::Mat b = pool.make(480, 640, CV_8UC3);
  EXPECT_EQ(b.data, where);
  EXPECT_EQ(pool.free_bytes(), 0u);
  const cv::Mat other_size = pool.make(240, 320, CV_32F);  // nothing of that size is free
  EXPECT_NE(other_size.data, where);
}

TEST(FramePool, LiveFramesNeverShareMemory) {
  FramePool pool;
  std::vector<cv::Mat> frames;
  for (int i = 0; i < 4; ++i) {
    frames.push_back(pool.make(100, 100, CV_32F));
    frames.back().setTo(static_cast<float>(i));
  }
  cv::Mat shared = frames[1];  // a second reference keeps the buffer out of the pool
  frames[1].release();
  EXPECT_EQ(pool.free_bytes(), 0u);
  const cv::Mat fresh = pool.make(100, 100, CV_32F);
  EXPECT_NE(fresh.data, shared.data);
  for (int i : {0, 2, 3}) EXPECT_EQ(frames[i].at<float>(50, 50), static_cast<float>(i));
  EXPECT_EQ(shared.at<float>(99, 99), 1.f);
  const cv::Mat copy = shared.clone();  // copies are plain OpenCV memory
  shared.release();
  EXPECT_EQ(pool.free_bytes(), 100u * 100u * 4u);
  EXPECT_EQ(copy.at<float>(0, 0), 1.f);
}

TEST(FramePool, KeepsNoMoreThanItsBudget) {
  FramePool pool(/*max_free_bytes=*/250000);
  std::vector<cv::Mat> frames;
  for (int i = 0; i < 5; ++i) frames.push_back(pool.make(100, 1000, CV_8U));  // 100 kB each
  frames.clear();
  EXPECT_EQ(pool.free_bytes(), 200000u);
}

TEST(FramePool, FramesOutliveTheirPoolAndMovedPoolsWork) {
  cv::Mat survivor;
  {
    FramePool pool;
    survivor = pool.make(10, 10, CV_8UC3);
    survivor.setTo(cv::Scalar(1, 2, 3));
    FramePool moved = std::move(pool);
    EXPECT_THROW(pool.make(1, 1, CV_8U), std::logic_error);  // NOLINT(bugprone-use-after-move): tested
    cv::Mat recycled = moved.make(10, 10, CV_8U);
  }  // the pool is gone; `survivor` still owns valid memory (ASan checks the rest)
  EXPECT_EQ(survivor.at<cv::Vec3b>(9, 9), cv::Vec3b(1, 2, 3));
  survivor.create(20, 20, CV_8U);  // a later create() uses OpenCV's allocator, not the dead pool
  survivor.setTo(7);
  EXPECT_EQ(survivor.at<uchar>(19, 19), 7);
}

}  // namespace
}  // namespace grounded::sim
