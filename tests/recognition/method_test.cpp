// Every method trained on synthetic styles names new clips of them; scores
// are deterministic; the ensemble's combination.
#include "motiongen/recognition/method.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "discriminator/test_clips.h"
#include "motiongen/recognition/selection.h"

namespace motiongen::recognition {
namespace {

TEST(Methods, EveryKindNamesNewClipsOfTwoSyntheticStyles) {
  MOTIONGEN_REQUIRE_DATA();
  const auto sk = discriminator::cmu_skeleton();
  std::mt19937 rng(3);
  const auto train = discriminator::slow_and_fast(sk, 4, rng);
  const std::vector<std::string> styles{"slow", "fast"};
  for (MethodKind kind : {MethodKind::paper, MethodKind::voter, MethodKind::knn_dtw, MethodKind::minirocket}) {
    MethodSpec spec;
    spec.kind = kind;
    spec.settings.templates_per_style = 1;
    spec.settings.calibration_folds = 2;
    const auto m = train_method(spec, train, styles, 1);
    ASSERT_EQ(m->styles(), styles);
    for (int k = 0; k < 3; ++k) {
      const Scores slow = m->score(discriminator::synthetic(sk, 120, 30, rng));
      const Scores fast = m->score(discriminator::synthetic(sk, 40, 30, rng));
      ASSERT_EQ(slow.score.size(), 2u);
      EXPECT_EQ(slow.style, 0) << spec.label();
      EXPECT_EQ(fast.style, 1) << spec.label();
    }
  }
}

TEST(Methods, MiniRocketIsDeterministicGivenItsSeed) {
  MOTIONGEN_REQUIRE_DATA();
  const auto sk = discriminator::cmu_skeleton();
  std::mt19937 rng(4);
  const auto train = discriminator::slow_and_fast(sk, 3, rng);
  const Clip probe = discriminator::synthetic(sk, 80, 30, rng);
  MethodSpec spec;
  spec.kind = MethodKind::minirocket;
  const Scores a = train_method(spec, train, {"slow", "fast"}, 2)->score(probe);
  const Scores b = train_method(spec, train, {"slow", "fast"}, 1)->score(probe);
  EXPECT_EQ(a.score, b.score);
  spec.minirocket.seed = 9;
  EXPECT_NE(train_method(spec, train, {"slow", "fast"}, 1)->score(probe).score, a.score);
}

TEST(Methods, EnsembleStandardisesEachMemberAcrossStyles) {
  const Scores s = combine_scores({scores_from({0.0, 10.0, 20.0}), scores_from({3.0, 2.0, 1.0})});
  EXPECT_NEAR(s.score[0], 0.0, 1e-12);
  EXPECT_NEAR(s.score[2], 0.0, 1e-12);
  EXPECT_NEAR(s.score[1], 0.0, 1e-12);
  const Scores t = combine_scores({scores_from({0.0, 10.0, 20.0}), scores_from({1.0, 2.0, 30.0})});
  EXPECT_EQ(t.style, 2);
  // A style one member could not score stays last; the others still combine.
  const Scores u = combine_scores(
      {scores_from({0.0, 10.0, -std::numeric_limits<double>::infinity()}), scores_from({1.0, 2.0, 3.0})});
  EXPECT_EQ(u.style, 1);
  EXPECT_TRUE(std::isinf(u.score[2]));
  EXPECT_TRUE(std::isfinite(u.score[0]));
  MethodSpec lonely;
  lonely.kind = MethodKind::ensemble;
  EXPECT_THROW(lonely.validate(), std::exception);
  EXPECT_EQ(method_kind_from_name("minirocket"), MethodKind::minirocket);
  EXPECT_THROW(method_kind_from_name("svm2"), std::exception);
}

}  // namespace
}  // namespace motiongen::recognition

namespace motiongen::recognition {
namespace {

TEST(Methods, NestedSelectionOnRealMethodsIsDeterministic) {
  MOTIONGEN_REQUIRE_DATA();
  const auto sk = discriminator::cmu_skeleton();
  std::mt19937 rng(5);
  const auto clips = discriminator::slow_and_fast(sk, 3, rng);
  const std::vector<std::string> styles{"slow", "fast"};
  discriminator::Settings base;
  base.templates_per_style = 1;
  base.calibration_folds = 2;
  const InnerFolds folds = inner_folds(clips, styles, 1, 3);
  const Selection a = select_method(named_grid("quick", base), clips, styles, folds, 0.05, 1);
  const Selection b = select_method(named_grid("quick", base), clips, styles, folds, 0.05, 2);
  ASSERT_EQ(a.candidates.size(), b.candidates.size());
  // Three clips a style leave the voter too few for its own calibration
  // folds on some inner folds: it is left out with the reason, the others run.
  EXPECT_NE(a.candidates[0].error.find("calibration"), std::string::npos) << a.candidates[0].error;
  EXPECT_TRUE(a.candidates[0].oof.empty());
  EXPECT_FALSE(a.candidates[1].oof.empty());
  for (std::size_t i = 0; i < a.candidates.size(); ++i) {
    EXPECT_EQ(a.candidates[i].error, b.candidates[i].error);
    EXPECT_EQ(a.candidates[i].accuracy, b.candidates[i].accuracy);
    ASSERT_EQ(a.candidates[i].oof.size(), b.candidates[i].oof.size());
    for (std::size_t k = 0; k < a.candidates[i].oof.size(); ++k)
      EXPECT_EQ(a.candidates[i].oof[k].score, b.candidates[i].oof[k].score);
  }
  EXPECT_EQ(a.chosen, b.chosen);
  EXPECT_EQ(a.limits.limit, b.limits.limit);
  EXPECT_GE(a.winner().accuracy, 5.0 / 6.0);  // two sine periods are easy to tell apart
}

}  // namespace
}  // namespace motiongen::recognition
