// Inner folds, selection over candidates, the named grids.
#include "motiongen/recognition/selection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "recognition/fake_methods.h"

namespace motiongen::recognition {
namespace {

using test::clip_of;

std::vector<discriminator::TrainingClip> clips(const std::vector<std::pair<std::string, std::string>>& style_subject) {
  std::vector<discriminator::TrainingClip> out;
  int frames = 10;
  for (const auto& [style, subject] : style_subject)
    out.push_back({"t" + std::to_string(frames), subject, style, clip_of(frames++)});
  return out;
}

TEST(InnerFolds, BySubjectWhenEveryStyleHasTwoSubjectsElseByTrial) {
  const auto by_subject = clips({{"a", "1"}, {"a", "2"}, {"b", "1"}, {"b", "2"}, {"a", "3"}, {"b", "3"}});
  const InnerFolds f = inner_folds(by_subject, {"a", "b"});
  EXPECT_EQ(f.folds.size(), 3u);
  EXPECT_NE(f.rule.find("by subject"), std::string::npos);
  for (const InnerFold& fold : f.folds) {
    std::set<std::string> held;
    for (int v : fold.validation) held.insert(by_subject[static_cast<std::size_t>(v)].subject);
    EXPECT_EQ(held.size(), 1u);
    for (int t : fold.train) EXPECT_EQ(held.count(by_subject[static_cast<std::size_t>(t)].subject), 0u);
  }
  const auto one_subject = clips({{"a", "1"}, {"a", "1"}, {"a", "1"}, {"b", "2"}, {"b", "3"}});
  const InnerFolds g = inner_folds(one_subject, {"a", "b"}, 1, 5);
  EXPECT_NE(g.rule.find("by trial"), std::string::npos);
  std::vector<int> seen(one_subject.size(), 0);
  for (const InnerFold& fold : g.folds) {
    for (int v : fold.validation) ++seen[static_cast<std::size_t>(v)];
    // Every fold still trains on both styles.
    std::set<std::string> styles;
    for (int t : fold.train) styles.insert(one_subject[static_cast<std::size_t>(t)].style);
    EXPECT_EQ(styles.size(), 2u);
  }
  for (int s : seen) EXPECT_EQ(s, 1);  // each clip validated once
}

TEST(InnerFolds, AStyleWithOneClipTrainsInEveryFoldAndTheRuleSaysSo) {
  const auto c = clips({{"walk", "1"}, {"walk", "2"}, {"walk", "3"}, {"hop", "1"}});
  const InnerFolds f = inner_folds(c, {"walk", "hop"}, 1, 3);
  EXPECT_NE(f.rule.find("style 'hop' has a single clip: trained on in every fold, never validated"), std::string::npos)
      << f.rule;
  ASSERT_EQ(f.folds.size(), 3u);
  for (const InnerFold& fold : f.folds) {
    EXPECT_NE(std::find(fold.train.begin(), fold.train.end(), 3), fold.train.end());
    EXPECT_EQ(std::find(fold.validation.begin(), fold.validation.end(), 3), fold.validation.end());
  }
  try {
    inner_folds(c, {"walk", "hop", "jog"});
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("'jog' has no training clip"), std::string::npos) << e.what();
  }
  EXPECT_THROW(inner_folds(clips({{"a", "1"}, {"b", "2"}}), {"a", "b"}), std::exception);
}

TEST(Selection, ChoosesTheCandidateRightMoreOftenOutOfFoldAndItsLimits) {
  const auto c = clips({{"a", "1"}, {"a", "2"}, {"a", "3"}, {"b", "1"}, {"b", "2"}, {"b", "3"}});
  // Honest: right except clip 10; rigged: wrong on everything.
  const auto truth = [&](int frames) { return c[static_cast<std::size_t>(frames - 10)].style; };
  const auto honest = [&](int f) { return f == 10 ? std::string("b") : truth(f); };
  const auto wrong = [&](int f) { return truth(f) == "a" ? std::string("b") : std::string("a"); };
  const Selection s = select_method(test::honest_and_rigged(), c, {"a", "b"}, inner_folds(c, {"a", "b"}), 0.05, 1, {},
                                    test::fake_trainer(honest, wrong));
  ASSERT_EQ(s.candidates.size(), 2u);
  EXPECT_EQ(s.winner().spec.kind, MethodKind::knn_dtw);
  EXPECT_NEAR(s.winner().accuracy, 5.0 / 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.candidates[0].accuracy, 0.0);
  EXPECT_EQ(s.best_of(MethodKind::minirocket), 0);
  EXPECT_EQ(s.limits.limit.size(), 2u);
  for (const Scores& o : s.winner().oof) EXPECT_GE(o.style, 0);  // every clip scored out of fold
}

TEST(Selection, NamedGrids) {
  const discriminator::Settings base;
  const auto full = named_grid("full", base), quick = named_grid("quick", base);
  EXPECT_GE(full.size(), 16u);
  EXPECT_LE(full.size(), 32u);
  EXPECT_EQ(quick.size(), 4u);
  std::set<std::string> labels;
  for (const auto& m : full) {
    EXPECT_TRUE(labels.insert(m.label()).second) << "twice: " << m.label();
    if (m.kind != MethodKind::ensemble) {
      EXPECT_NO_THROW(m.validate());
    }
  }
  for (MethodKind k :
       {MethodKind::paper, MethodKind::voter, MethodKind::knn_dtw, MethodKind::minirocket, MethodKind::ensemble})
    EXPECT_TRUE(std::any_of(full.begin(), full.end(), [&](const auto& m) { return m.kind == k; }));
  EXPECT_THROW(named_grid("huge", base), std::exception);
}

}  // namespace
}  // namespace motiongen::recognition
