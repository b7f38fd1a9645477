// Images handed from a trial worker to the session through shared memory (shared_frames.h,
// trial_workers.h): a frame arrives as the bytes that were put, in a slot that is free again when
// the session's last Mat of it goes; when no slot is free, or a frame fits none, the worker is
// told so and the pipe carries it; either way a unit arrives byte for byte.
#include <gtest/gtest.h>

#include <unistd.h>

#include <opencv2/core.hpp>

#include "hal/session/shared_frames.h"
#include "hal/session/trial_workers.h"

namespace grounded::hal {
namespace {

cv::Mat noise_image(int rows, int cols, int type, int seed) {
  cv::Mat m(rows, cols, type);
  cv::RNG rng(std::uint64_t(seed) + 1);
  rng.fill(m, cv::RNG::UNIFORM, 0, 255);
  return m;
}

bool same_bytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a.reshape(1) != b.reshape(1)) == 0;
}

TEST(SharedFrames, AFrameArrivesAsPutAndItsSlotIsFreeWhenReleased) {
  SharedFrames shared({{std::size_t{64} << 10, 2}, {std::size_t{1} << 20, 2}});
  EXPECT_EQ(shared.slots(), 4u);
  const cv::Mat colour = noise_image(480, 640, CV_8UC3, 1), depth = noise_image(100, 120, CV_32F, 2);
  const long c = shared.put(colour), d = shared.put(depth);
  EXPECT_EQ(c, 2);  // 0.9 MB fits only the 1 MiB class, whose slots are 2 and 3
  EXPECT_EQ(d, 0);  // 48 KB fits the 64 KiB class
  EXPECT_EQ(shared.free_slots(), 2u);
  {
    const cv::Mat got = shared.take(c, 480, 640, CV_8UC3);
    EXPECT_TRUE(same_bytes(got, colour));
    cv::Mat copy = got;  // a second reference: the slot stays taken until both go
    EXPECT_EQ(shared.free_slots(), 2u);
  }
  EXPECT_EQ(shared.free_slots(), 3u);
  EXPECT_TRUE(same_bytes(shared.take(d, 100, 120, CV_32F), depth));
  EXPECT_EQ(shared.free_slots(), 4u);
}

TEST(SharedFrames, AFullArenaOrAFrameTooLargeIsRefusedNotWaitedFor) {
  SharedFrames shared({{std::size_t{4} << 10, 1}});
  const cv::Mat small = noise_image(32, 32, CV_8UC1, 3), large = noise_image(64, 128, CV_8UC1, 4);
  EXPECT_EQ(shared.put(large), -1);  // 8 KB into 4 KiB slots
  const long s = shared.put(small);
  EXPECT_EQ(s, 0);
  EXPECT_EQ(shared.put(small), -1);  // the one slot holds a frame the session has not taken
  cv::Mat held = shared.take(s, 32, 32, CV_8UC1);
  EXPECT_EQ(shared.put(small), -1);  // ... and then a frame the session holds
  held.release();
  EXPECT_EQ(shared.put(small), 0);   // released: the lowest free slot again
}

TEST(SharedFrames, ANonContinuousImageArrivesContinuous) {
  SharedFrames shared({{std::size_t{1} << 20, 1}});
  const cv::Mat whole = noise_image(100, 200, CV_8UC3, 5);
  const cv::Mat part = whole(cv::Rect(10, 20, 90, 50));
  ASSERT_FALSE(part.isContinuous());
  const cv::Mat got = shared.take(shared.put(part), 50, 90, CV_8UC3);
  EXPECT_TRUE(got.isContinuous());
  EXPECT_TRUE(same_bytes(got, part));
}

TEST(SharedFrames, ASlotThatHoldsNoFrameOrIsTooSmallIsAnError) {
  SharedFrames shared({{std::size_t{4} << 10, 2}});
  EXPECT_THROW(shared.take(0, 8, 8, CV_8UC1), std::runtime_error);   // nothing put there
  EXPECT_THROW(shared.take(7, 8, 8, CV_8UC1), std::runtime_error);   // no such slot
  EXPECT_THROW(shared.take(-1, 8, 8, CV_8UC1), std::runtime_error);
  const long s = shared.put(noise_image(8, 8, CV_8UC1, 6));
  EXPECT_THROW(shared.take(s, 64, 128, CV_8UC1), std::runtime_error);  // larger than its slot
  const cv::Mat once = shared.take(s, 8, 8, CV_8UC1);
  EXPECT_THROW(shared.take(s, 8, 8, CV_8UC1), std::runtime_error);     // taken already
}

TEST(SharedFrames, FramesOutliveTheArena) {
  cv::Mat kept;
  const cv::Mat image = noise_image(64, 64, CV_8UC3, 7);
  {
    SharedFrames shared({{std::size_t{64} << 10, 1}});
    kept = shared.take(shared.put(image), 64, 64, CV_8UC3);
  }
  EXPECT_TRUE(same_bytes(kept, image));  // the mapping goes with the last frame (ASan: no leak, no use after free)
}

// Through the workers: units of ZCam depth images, more of them than a worker's shared slots hold
// while the session keeps every unit it took (worker 0's two units, 600 images, against its 512
// slots of 512 KiB), so part go through shared memory and part through the pipe, beside small
// images that always take the pipe; every byte arrives either way.
TEST(TrialWorkers, ImagesArriveByteForByteThroughSharedMemoryOrThePipe) {
  constexpr int kFrames = 300;
  const auto depth_of = [](std::size_t u, int f) { return cv::Mat(240, 320, CV_32F, cv::Scalar(0.5 + 0.001 * f + double(u))); };
  const auto colour_of = [](std::size_t u, int f) { return cv::Mat(8, 8, CV_8UC3, cv::Scalar::all(double((int(u) * 31 + f) % 251))); };
  const auto unit = [&](std::size_t u) {
    UnitResult r;
    RecordedInteraction x;
    x.object = "unit " + std::to_string(u);
    for (int f = 0; f < kFrames; ++f) x.rgbd.push_back({0, std::uint64_t(f), colour_of(u, f), depth_of(u, f)});
    r.interactions.push_back(std::move(x));
    return r;
  };
  for (const bool share : {true, false}) {
    TrialWorkers workers(2, 3, unit, share);
    std::vector<UnitResult> kept;  // held, as a graph slow to consume them would
    for (std::size_t u = 0; u < 3; ++u) {
      UnitResult r = workers.take(u);
      ASSERT_EQ(r.interactions.size(), 1u);
      const auto& x = r.interactions[0];
      EXPECT_EQ(x.object, "unit " + std::to_string(u));
      ASSERT_EQ(x.rgbd.size(), std::size_t(kFrames));
      for (int f = 0; f < kFrames; ++f) {
        const RgbdSample& s = x.rgbd[std::size_t(f)];
        ASSERT_EQ(s.index, std::uint64_t(f));
        ASSERT_TRUE(same_bytes(s.colour, colour_of(u, f))) << "share " << share << " unit " << u << " frame " << f;
        ASSERT_TRUE(same_bytes(s.depth, depth_of(u, f))) << "share " << share << " unit " << u << " frame " << f;
      }
      kept.push_back(std::move(r));
    }
  }
}

}  // namespace
}  // namespace grounded::hal
