// The drop-point distributions of chapters 4, 5 and 6: support, moments, determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "hal/behaviours/drop_points.h"

namespace grounded::hal {
namespace {

struct Moments { Eigen::Vector2d mean, sd, min, max; };
Moments draw(const DropPointDistribution& d, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Eigen::Vector2d s = Eigen::Vector2d::Zero(), s2 = s, mn = Eigen::Vector2d::Constant(1e9), mx = -mn;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d p = d.sample(rng);
    s += p;
    s2 += p.cwiseProduct(p);
    mn = mn.cwiseMin(p);
    mx = mx.cwiseMax(p);
  }
  const Eigen::Vector2d mean = s / n;
  return {mean, (s2 / n - mean.cwiseProduct(mean)).cwiseSqrt(), mn, mx};
}

TEST(DropPoints, Chapter4IsUniformOverFortyByFortyCentimetres) {
  const Moments m = draw(DropPointDistribution::ch4(), 20000, 3);
  EXPECT_GE(m.min.minCoeff(), -0.20);
  EXPECT_LE(m.max.maxCoeff(), 0.20);
  EXPECT_LT(m.min.maxCoeff(), -0.199);  // the whole square is used
  EXPECT_GT(m.max.minCoeff(), 0.199);
  EXPECT_NEAR(m.sd.x(), 0.40 / std::sqrt(12.0), 0.002);  // uniform s.d. = width / sqrt(12)
  EXPECT_NEAR(m.mean.norm(), 0.0, 0.004);
}

TEST(DropPoints, Chapter6IsUniformOverTenByTenCentimetres) {
  const Moments m = draw(DropPointDistribution::ch6(), 20000, 4);
  EXPECT_GE(m.min.minCoeff(), -0.05);
  EXPECT_LE(m.max.maxCoeff(), 0.05);
  EXPECT_NEAR(m.sd.y(), 0.10 / std::sqrt(12.0), 0.0006);
}

TEST(DropPoints, Chapter5IsGaussianWithSdProportionalToWidth) {
  const DropPointDistribution d = DropPointDistribution::ch5(0.24, 0.25);
  EXPECT_DOUBLE_EQ(d.sd_m, 0.06);
  const Moments m = draw(d, 40000, 5);
  EXPECT_NEAR(m.sd.x(), 0.06, 0.0012);
  EXPECT_NEAR(m.sd.y(), 0.06, 0.0012);
  EXPECT_NEAR(m.mean.norm(), 0.0, 0.0015);
  EXPECT_THROW(DropPointDistribution::ch5(0.0), std::invalid_argument);
  EXPECT_THROW(DropPointDistribution::ch5(0.2, -1), std::invalid_argument);
}

TEST(DropPoints, SameSeedSameDraws) {
  std::mt19937_64 a(9), b(9);
  const DropPointDistribution d = DropPointDistribution::ch5(0.2);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(d.sample(a), d.sample(b));
  // The uniform is the top 53 bits of one draw: a hand-worked value.
  std::mt19937_64 c(1);
  const std::uint64_t first = std::mt19937_64(1)();
  EXPECT_EQ(uniform01(c), static_cast<double>(first >> 11) / 9007199254740992.0);
}

}  // namespace
}  // namespace grounded::hal
