#include "motiongen/dtw/dtw.h"

#include <gtest/gtest.h>

#include <random>

#include "dtw/random_walk.h"
#include "dtw/reference_dtw.h"
#include "motiongen/mocap/error.h"

namespace motiongen::dtw {
namespace {

using test::random_walk;

TEST(Dtw, FullBandEqualsClassicDtw) {
  std::mt19937 rng(1);
  Workspace ws;
  for (int t = 0; t < 200; ++t) {
    const auto a = random_walk(rng, 1 + static_cast<int>(rng() % 60));
    const auto b = random_walk(rng, 1 + static_cast<int>(rng() % 60));
    const double want = test::classic_dtw(a, b);
    EXPECT_NEAR(distance(a, b, {3, true}, ws), want, 1e-4 * (1 + want));
    EXPECT_NEAR(test::reference_dtw(a, b, 3, true), want, 1e-9 * (1 + want));
  }
}

TEST(Dtw, BandedEqualsTextbookReference) {
  std::mt19937 rng(2);
  Workspace ws;
  for (int radius : {0, 1, 3, 10}) {
    for (int t = 0; t < 150; ++t) {
      const int n = 1 + static_cast<int>(rng() % 80);
      const int m = 1 + static_cast<int>(rng() % 80);
      const auto a = random_walk(rng, n), b = random_walk(rng, m);
      const double want = test::reference_dtw(a, b, radius, false);
      ASSERT_TRUE(std::isfinite(want));
      EXPECT_NEAR(distance(a, b, {radius, false}, ws), want, 1e-4 * (1 + want)) << n << "x" << m << " r=" << radius;
    }
  }
}

TEST(Dtw, NarrowBandCostsAtLeastTheFullBand) {
  std::mt19937 rng(3);
  Workspace ws;
  for (int t = 0; t < 100; ++t) {
    const auto a = random_walk(rng, 50), b = random_walk(rng, 70);
    EXPECT_GE(distance(a, b, {3, false}, ws) + 1e-3f, distance(a, b, {3, true}, ws));
  }
}

TEST(Dtw, PathIsMonotoneConnectedAndSumsToTheDistance) {
  std::mt19937 rng(4);
  Workspace ws;
  for (int t = 0; t < 100; ++t) {
    const int n = 1 + static_cast<int>(rng() % 40), m = 1 + static_cast<int>(rng() % 40);
    const auto a = random_walk(rng, n), b = random_walk(rng, m);
    std::vector<std::pair<int, int>> path;
    const float d = distance_with_path(a.data(), n, 1, b.data(), m, 1, {3, false}, ws, path);
    EXPECT_NEAR(d, distance(a, b, {3, false}, ws), 1e-4 * (1 + d));
    ASSERT_EQ(path.front(), std::make_pair(0, 0));
    ASSERT_EQ(path.back(), std::make_pair(n - 1, m - 1));
    double sum = 0;
    for (std::size_t k = 0; k < path.size(); ++k) {
      sum += std::abs(a[static_cast<std::size_t>(path[k].first)] - b[static_cast<std::size_t>(path[k].second)]);
      if (k == 0) continue;
      const int di = path[k].first - path[k - 1].first, dj = path[k].second - path[k - 1].second;
      ASSERT_TRUE((di == 1 && dj == 0) || (di == 0 && dj == 1) || (di == 1 && dj == 1));
    }
    EXPECT_NEAR(sum, d, 1e-3 * (1 + d));
  }
}

TEST(Dtw, StridedInputReadsEveryStrideValue) {
  const std::vector<float> a = {1, 9, 2, 9, 3, 9};  // 1 2 3 at stride 2
  const std::vector<float> b = {1, 2, 4};
  Workspace ws;
  EXPECT_FLOAT_EQ(distance(a.data(), 3, 2, b.data(), 3, 1, {1, false}, ws), 1.0f);
}

TEST(Dtw, InvalidInput) {
  Workspace ws;
  const std::vector<float> e, a = {1, 2};
  EXPECT_THROW(distance(e, a, {3, false}, ws), Error);
  EXPECT_THROW(distance(a, a, {-1, false}, ws), Error);
}

}  // namespace
}  // namespace motiongen::dtw
