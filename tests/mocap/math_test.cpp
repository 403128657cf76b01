#include "motiongen/mocap/math.h"

#include <gtest/gtest.h>

#include <random>

#include "motiongen/mocap/skeleton.h"

namespace motiongen {
namespace {

Mat3 compose(std::array<int, 3> axes, std::array<double, 3> deg) {
  return axis_rotation(axes[0], deg2rad(deg[0])) * axis_rotation(axes[1], deg2rad(deg[1])) *
         axis_rotation(axes[2], deg2rad(deg[2]));
}

double max_diff(const Mat3& a, const Mat3& b) {
  double d = 0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(a.m[r][c] - b.m[r][c]));
  return d;
}

TEST(Math, EulerDecompositionRecomposesForEveryOrder) {
  const std::array<std::array<int, 3>, 6> orders = {{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-180, 180);
  for (const auto& axes : orders) {
    for (int i = 0; i < 200; ++i) {
      const std::array<double, 3> e{angle(rng), angle(rng) / 2, angle(rng)};
      const Mat3 r = compose(axes, e);
      const auto got = euler_from_matrix(r, axes, {0, 0, 0});
      EXPECT_LT(max_diff(compose(axes, got), r), 1e-9);
    }
  }
}

TEST(Math, EulerDecompositionPicksTheSolutionNearestThePreviousFrame) {
  const std::array<int, 3> zyx{2, 1, 0};
  const std::array<double, 3> e{170, 20, -175};
  const Mat3 r = compose(zyx, e);
  const auto near = euler_from_matrix(r, zyx, {185, 21, 184});
  EXPECT_NEAR(near[0], 170, 1e-9);
  EXPECT_NEAR(near[2], 185, 1e-9);  // -175 + 360
  // The other branch (a+180, 180-b, c+180) is also exact and chosen near it.
  const auto other = euler_from_matrix(r, zyx, {350, 160, 5});
  EXPECT_NEAR(other[0], 350, 1e-9);
  EXPECT_NEAR(other[1], 160, 1e-9);
  EXPECT_NEAR(other[2], 5, 1e-9);
}

TEST(Math, EulerDecompositionAtGimbalLock) {
  const std::array<int, 3> zyx{2, 1, 0};
  const Mat3 r = compose(zyx, {30, 90, 10});
  const auto got = euler_from_matrix(r, zyx, {0, 90, 10});
  EXPECT_LT(max_diff(compose(zyx, got), r), 1e-7);
}

TEST(Math, AcclaimAxisOrderAppliesFirstLetterFirst) {
  // "XYZ" -> C = Rz * Ry * Rx.
  const Mat3 c = acclaim_axis_matrix({10, 20, 30}, "XYZ");
  EXPECT_LT(max_diff(c, compose({2, 1, 0}, {30, 20, 10})), 1e-12);
  const Mat3 d = acclaim_axis_matrix({10, 20, 30}, "ZYX");
  EXPECT_LT(max_diff(d, compose({0, 1, 2}, {10, 20, 30})), 1e-12);
}

}  // namespace
}  // namespace motiongen
