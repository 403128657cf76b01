// Per-style rejection limits, quantiles and AUROC.
#include "motiongen/recognition/limits.h"

#include <gtest/gtest.h>

#include <cmath>

namespace motiongen::recognition {
namespace {

TEST(Limits, QuantileInterpolatesLikeNumpy) {
  EXPECT_DOUBLE_EQ(quantile({3, 1, 2, 4}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4, 5}, 0.05), 1.2);
  EXPECT_DOUBLE_EQ(quantile({7}, 0.3), 7);
  EXPECT_THROW(quantile({}, 0.5), std::exception);
}

TEST(Limits, OwnLimitWithEnoughRightClipsElsePooled) {
  std::vector<Scores> oof;
  std::vector<int> truth;
  for (int i = 0; i < 20; ++i) {  // style 0: 20 right clips scored 1..20
    oof.push_back(scores_from({static_cast<double>(i + 1), 0.0}));
    truth.push_back(0);
  }
  for (int i = 0; i < 3; ++i) {  // style 1: 3 right clips, scored 100
    oof.push_back(scores_from({0.0, 100.0}));
    truth.push_back(1);
  }
  oof.push_back(scores_from({-50.0, -60.0}));  // a style-1 clip named 0: left out of every limit
  truth.push_back(1);
  const RejectionLimits r = fit_limits(oof, truth, 2, 0.05);
  EXPECT_DOUBLE_EQ(r.limit[0], quantile({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20}, 0.05));
  EXPECT_EQ(r.basis[0], "own 20 clips");
  EXPECT_EQ(r.basis[1], "pooled 23 clips");
  EXPECT_LT(r.limit[1], 3.0);  // the pooled quantile
  EXPECT_TRUE(r.accepts(scores_from({0.0, 50.0})));
  EXPECT_FALSE(r.accepts(scores_from({0.5, 0.0})));
  EXPECT_LT(r.margin(scores_from({0.5, 0.0})), 0);
}

TEST(Limits, NoRightClipAcceptsEverything) {
  const RejectionLimits r = fit_limits({scores_from({1.0, 0.0})}, {1}, 2, 0.05);
  EXPECT_TRUE(std::isinf(r.limit[0]));
  EXPECT_TRUE(r.accepts(scores_from({-1e9, -1e10})));
}

TEST(Limits, Auroc) {
  EXPECT_DOUBLE_EQ(auroc({3, 4}, {1, 2}), 1.0);
  EXPECT_DOUBLE_EQ(auroc({1, 2}, {3, 4}), 0.0);
  EXPECT_DOUBLE_EQ(auroc({1, 3}, {2, 2}), 0.5);
  EXPECT_DOUBLE_EQ(auroc({1}, {1}), 0.5);
  EXPECT_DOUBLE_EQ(auroc({}, {1}), 0.5);
}

}  // namespace
}  // namespace motiongen::recognition
