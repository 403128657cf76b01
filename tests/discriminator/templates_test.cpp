#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "discriminator/template_sets.h"
#include "motiongen/discriminator/discriminator.h"
#include "test_clips.h"

namespace motiongen::discriminator {
namespace {

std::vector<float> bump(int n, double center, double width, double shift) {
  std::vector<float> v(static_cast<std::size_t>(n));
  for (int t = 0; t < n; ++t)
    v[static_cast<std::size_t>(t)] = static_cast<float>(std::exp(-std::pow((t - center - shift) / width, 2)));
  return v;
}

double max_abs_diff(const std::vector<float>& a, const std::vector<float>& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(static_cast<double>(a[i]) - b[i]));
  return d;
}

TEST(Templates, PaperAndDbaRecoverTheShapeOfTimeShiftedCurves) {
  // The same bump, shifted by up to +-3 frames: a naive frame-wise mean smears
  // it; DTW averaging (band 3) keeps its height and width.
  const int n = 60;
  std::vector<std::vector<float>> seqs;
  for (double s : {0.0, 2.0, -3.0, 1.0, -2.0, 3.0}) seqs.push_back(bump(n, 30, 4, s));
  std::vector<float> naive(static_cast<std::size_t>(n), 0);
  for (const auto& s : seqs)
    for (int t = 0; t < n; ++t)
      naive[static_cast<std::size_t>(t)] += s[static_cast<std::size_t>(t)] / static_cast<float>(seqs.size());
  const auto truth = bump(n, 30, 4, 0);
  for (TemplateMethod m : {TemplateMethod::paper, TemplateMethod::dba}) {
    const auto t = build_template(seqs, m, {3, false}, 10);
    ASSERT_EQ(t.size(), static_cast<std::size_t>(n));
    const double peak = *std::max_element(t.begin(), t.end());
    EXPECT_GT(peak, 0.97) << method_name(m);
    EXPECT_LT(max_abs_diff(t, truth), max_abs_diff(naive, truth)) << method_name(m);
    EXPECT_LT(max_abs_diff(t, truth), 0.2) << method_name(m);
  }
  EXPECT_LT(*std::max_element(naive.begin(), naive.end()), 0.85f);
}

TEST(Templates, PaperRuleWeightsTheLastSequenceByOneHalf) {
  // Identical time axes: Eq. 2 is the mean of the running template and the
  // next sequence, so the last of three constant curves weighs 1/2.
  const std::vector<std::vector<float>> seqs = {{0, 0, 0}, {4, 4, 4}, {8, 8, 8}};
  const auto t = build_template(seqs, TemplateMethod::paper, {3, false});
  EXPECT_FLOAT_EQ(t[1], 5.0f);  // ((0 + 4) / 2 + 8) / 2
  const auto d = build_template(seqs, TemplateMethod::dba, {3, false}, 5);
  EXPECT_FLOAT_EQ(d[1], 4.0f);  // DBA: the plain mean
}

TEST(Recognition, TemplateSetsSeparateTwoModesOfOneStyle) {
  MOTIONGEN_REQUIRE_DATA();
  // Style "a" comes in two different tempi; style "b" sits in between. One
  // mean template per style blurs "a"'s two modes; two template sets per
  // style keep them and name every clip right.
  const auto sk = parse_asf(read_file(test::data_path("cmu/35/35.asf")));
  std::mt19937 rng(5);
  std::vector<TrainingClip> training;
  for (int k = 0; k < 6; ++k) {
    training.push_back({"a" + std::to_string(k), "s", "a", synthetic(sk, k % 2 ? 30 : 200, 30, rng)});
    training.push_back({"b" + std::to_string(k), "s", "b", synthetic(sk, 60, 30, rng)});
  }
  Settings s;
  s.calibration_folds = 3;
  s.templates_per_style = 1;
  const Model one = train(training, {"a", "b"}, s);
  s.templates_per_style = 2;
  const Model model = train(training, {"a", "b"}, s);
  // With one template per style, "a"'s two tempi blur: a fast "a" clip is
  // farther from its own style than with two sets.
  std::mt19937 probe_rng(11);
  const Clip fast_a = synthetic(sk, 30, 30, probe_rng);
  const Recognition r1 = recognize(one, fast_a), r2 = recognize(model, fast_a);
  EXPECT_LT(r2.style_distance[0], 0.8 * r1.style_distance[0]) << r1.style_distance[0] << " vs " << r2.style_distance[0];
  EXPECT_EQ(model.template_style, (std::vector<int>{0, 0, 1, 1}));
  ASSERT_EQ(model.templates.size(), 4 * model.channels.size());
  EXPECT_EQ(model.first_set(1), 2);
  for (double period : {30.0, 200.0, 60.0}) {
    const Recognition r = recognize(model, synthetic(sk, period, 30, rng));
    EXPECT_EQ(model.styles[static_cast<std::size_t>(r.nearest)], period == 60.0 ? "b" : "a") << period;
    EXPECT_EQ(r.style_distance.size(), 2u);
  }
  // One thread uses the packed templates, two the pair batch, a model without
  // packed templates packs them on the fly: the same distances and votes.
  ASSERT_EQ(model.packed.sets, 4);
  ASSERT_FALSE(model.packed.empty());
  Model unpacked = model;
  unpacked.packed = {};
  const Clip probe = synthetic(sk, 45, 30, rng);
  const Recognition p1 = recognize(model, probe, 1), p2 = recognize(model, probe, 2),
                    p3 = recognize(unpacked, probe, 1);
  EXPECT_EQ(p1.style_distance, p2.style_distance);
  EXPECT_EQ(p1.style_distance, p3.style_distance);
  EXPECT_EQ(p1.votes, p2.votes);
  EXPECT_EQ(p1.novelty, p2.novelty);
  // Templates edited after packing (Model is a public struct): one thread
  // notices and repacks, so it still equals the pair batch.
  Model edited = model;
  for (int set = 0; set < edited.sets(); ++set)
    for (float& v : edited.templates[static_cast<std::size_t>(set) * edited.channels.size() +
                                     static_cast<std::size_t>(edited.crucial_channels[0])])
      v += 0.25f;
  EXPECT_NE(packing_fingerprint(edited), edited.packed.fingerprint);
  const Recognition e1 = recognize(edited, probe, 1), e2 = recognize(edited, probe, 2);
  EXPECT_EQ(e1.style_distance, e2.style_distance);
  EXPECT_NE(e1.style_distance, p1.style_distance);
}

TEST(Recognition, ManyWindowsPerStyleAreClusteredFromAnEvenSample) {
  MOTIONGEN_REQUIRE_DATA();
  // 148 windows per style, of which 40 are clustered directly; the rest join
  // their nearest medoid, and the model still names both styles.
  const auto sk = parse_asf(read_file(test::data_path("cmu/35/35.asf")));
  std::mt19937 rng(7);
  const std::vector<TrainingClip> training = slow_and_fast(sk, 4, rng);
  Settings s;
  s.window = 60;
  s.stride = 5;
  s.max_clustered_windows = 40;
  s.calibration_folds = 2;
  s.templates_per_style = 3;
  const Model model = train(training, {"slow", "fast"}, s);
  EXPECT_EQ(model.diagnostics.training_windows, 2 * 4 * 37);
  EXPECT_EQ(model.template_style, (std::vector<int>{0, 0, 0, 1, 1, 1}));
  EXPECT_EQ(model.styles[static_cast<std::size_t>(recognize(model, synthetic(sk, 120, 30, rng)).nearest)], "slow");
  EXPECT_EQ(model.styles[static_cast<std::size_t>(recognize(model, synthetic(sk, 40, 30, rng)).nearest)], "fast");
}

TEST(Templates, CrossDistancesOfASetWithItselfAreSymmetric) {
  Sample a, b, c;
  a.len = 4;
  a.data = {0, 1, 2, 3, 3, 2, 1, 0};
  b.len = 6;
  b.data = {0, 0, 1, 2, 3, 3, 3, 3, 2, 1, 0, 0};
  c.len = 5;
  c.data = {5, 5, 5, 5, 5, 1, 1, 1, 1, 1};
  const std::vector<const Sample*> all = {&a, &b, &c};
  Settings s;
  s.threads = 1;
  const std::vector<double> full = cross_distances(all, all, 2, s);
  const std::vector<double> mirrored = cross_distances(all, all, 2, s, true);
  ASSERT_EQ(mirrored.size(), 9u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(mirrored[i * 3 + i], 0.0);
    for (std::size_t j = i + 1; j < 3; ++j) {
      EXPECT_EQ(mirrored[i * 3 + j], full[i * 3 + j]);
      EXPECT_EQ(mirrored[j * 3 + i], full[i * 3 + j]);
    }
  }
  EXPECT_GT(full[0 * 3 + 2], full[0 * 3 + 1]);  // c is far from a, b is a slower a
}

}  // namespace
}  // namespace motiongen::discriminator
