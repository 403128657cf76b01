#include "discriminator/calibration.h"

#include <gtest/gtest.h>

#include <set>

namespace motiongen::discriminator {
namespace {

TEST(Calibration, QuantileInterpolates) {
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(quantile({}, 0.5), 0.0);
}

TEST(Calibration, FoldsBySubjectWhenEveryStyleHasTwo) {
  const Folds by_subject = assign_folds({0, 0, 1, 1}, {"x", "y", "x", "y"}, 5);
  EXPECT_TRUE(by_subject.by_subject);
  EXPECT_EQ(by_subject.count, 2);
  EXPECT_EQ(by_subject.of_clip, (std::vector<int>{0, 1, 0, 1}));
  EXPECT_EQ(by_subject.description(), "folds by subject (2)");
  const Folds by_clip = assign_folds({0, 0, 0, 1, 1, 1}, {"x", "x", "x", "x", "x", "y"}, 3);
  EXPECT_FALSE(by_clip.by_subject);
  EXPECT_EQ(by_clip.count, 3);
  EXPECT_EQ(std::set<int>(by_clip.of_clip.begin(), by_clip.of_clip.end()), (std::set<int>{0, 1, 2}));
  EXPECT_EQ(by_clip.description(), "folds by clip (3)");
}

}  // namespace
}  // namespace motiongen::discriminator
