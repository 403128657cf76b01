// The nested protocol cannot see an outer test fold: a candidate rigged to be
// right on exactly the outer test clips (and wrong on the rest) never wins.
#include "motiongen/eval/nested_eval.h"

#include <gtest/gtest.h>

#include <set>

#include "recognition/fake_methods.h"

namespace motiongen::eval {
namespace {

TEST(Nested, ARiggedCandidateThatWinsOnlyOnTheTestFoldIsNeverChosen) {
  // Three subjects x two styles x two clips; clip identity = frame count.
  std::vector<ManifestRow> rows;
  for (int subject = 0; subject < 3; ++subject)
    for (const char* style : {"a", "b"})
      for (int k = 0; k < 2; ++k) {
        ManifestRow r;
        r.path = "clip" + std::to_string(rows.size());
        r.subject = "s" + std::to_string(subject);
        r.style = style;
        rows.push_back(r);
      }
  std::vector<DatasetClip> known;
  for (std::size_t i = 0; i < rows.size(); ++i)
    known.push_back({&rows[i], recognition::test::clip_of(10 + static_cast<int>(i))});
  const auto truth = [&](int frames) { return rows[static_cast<std::size_t>(frames - 10)].style; };
  const auto other = [](const std::string& s) { return s == "a" ? std::string("b") : std::string("a"); };
  std::set<int> outer_test;  // frame counts of the current outer split's test clips
  const auto honest = [&](int f) { return f % 4 == 0 ? other(truth(f)) : truth(f); };  // right 3 times in 4
  const auto rigged = [&](int f) { return outer_test.count(f) ? truth(f) : other(truth(f)); };
  const std::vector<Split> splits = leave_one_subject_out(known, {"s0", "s1", "s2"});
  ASSERT_EQ(splits.size(), 3u);
  NestedSettings s;
  s.candidates = recognition::test::honest_and_rigged();
  s.svm_baseline = false;
  // The rigged method knows the outer test clips of the split being worked
  // on (the log names the split before its inner selection starts).
  s.trainer = recognition::test::fake_trainer(honest, rigged);
  const Log log = [&](const std::string& line) {
    for (const Split& sp : splits)
      if (line.rfind(sp.name + ": choosing", 0) == 0) {
        outer_test.clear();
        for (int i : sp.test) outer_test.insert(10 + i);
      }
  };
  const NestedReport r = evaluate_nested(known, {}, {"a", "b"}, splits, s, log);
  ASSERT_EQ(r.folds.size(), 3u);
  for (const NestedFold& f : r.folds) {
    EXPECT_EQ(f.chosen, s.candidates[1].label()) << f.split;
    EXPECT_NE(f.inner_rule.find("by subject"), std::string::npos);
  }
  // The rigged kind, scored on the outer test clips, would have been perfect.
  const auto& methods = r.methods;
  const auto rigged_row =
      std::find_if(methods.begin(), methods.end(), [](const auto& m) { return m.name == "minirocket"; });
  ASSERT_NE(rigged_row, methods.end());
  for (double a : rigged_row->closed_set) EXPECT_DOUBLE_EQ(a, 1.0);
  // "auto" reports the honest method's outer figures.
  const auto honest_row =
      std::find_if(methods.begin(), methods.end(), [](const auto& m) { return m.name == "knn_dtw"; });
  EXPECT_EQ(methods[0].name, "auto");
  EXPECT_EQ(methods[0].closed_set, honest_row->closed_set);
  for (double a : methods[0].closed_set) EXPECT_LT(a, 1.0);
}

}  // namespace
}  // namespace motiongen::eval
