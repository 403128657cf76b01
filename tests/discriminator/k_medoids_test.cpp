#include <gtest/gtest.h>

#include <cmath>

#include "motiongen/discriminator/k_medoids.h"
#include "motiongen/mocap/error.h"

namespace motiongen::discriminator {
namespace {

TEST(KMedoids, RecoversSeparatedGroupsDeterministically) {
  // Points on a line in three tight groups; distances |x_i - x_j|.
  const std::vector<double> x = {0.0, 0.2, 0.1, 10.0, 10.3, 9.9, 10.1, 20.0, 20.2, 0.3};
  const int n = static_cast<int>(x.size());
  std::vector<double> d(static_cast<std::size_t>(n * n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      d[static_cast<std::size_t>(i * n + j)] =
          std::abs(x[static_cast<std::size_t>(i)] - x[static_cast<std::size_t>(j)]);
  const Clustering c = k_medoids(d, n, 3);
  ASSERT_EQ(c.medoids.size(), 3u);
  const std::vector<int> expect = {0, 0, 0, 1, 1, 1, 1, 2, 2, 0};  // numbered by medoid position
  EXPECT_EQ(c.cluster, expect);
  for (int g = 0; g < 3; ++g) EXPECT_EQ(c.cluster[static_cast<std::size_t>(c.medoids[static_cast<std::size_t>(g)])], g);
  EXPECT_EQ(k_medoids(d, n, 3).cluster, c.cluster);
  // More clusters than items: one each.
  const Clustering all = k_medoids(std::vector<double>{0, 1, 1, 0}, 2, 5);
  EXPECT_EQ(all.medoids.size(), 2u);
  EXPECT_NE(all.cluster[0], all.cluster[1]);
  EXPECT_THROW(k_medoids({0, 1}, 2, 2), Error);  // wrong matrix size
}

}  // namespace
}  // namespace motiongen::discriminator
