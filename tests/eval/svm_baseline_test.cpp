#include "motiongen/eval/svm_baseline.h"

#include <gtest/gtest.h>

#include <random>

#include "motiongen/mocap/error.h"

namespace motiongen::eval {
namespace {

TEST(SvmBaseline, FixedLengthVectorInterpolatesFrameMajor) {
  const Clip c(nullptr, {"a.rx", "b.rx"}, 120, {0, 10, 1, 20, 2, 40});
  // Samples at frames 0, 0.5, 1, 1.5, 2.
  const std::vector<double> five = fixed_length_vector(c, 5);
  const std::vector<double> want = {0, 10, 0.5, 15, 1, 20, 1.5, 30, 2, 40};
  ASSERT_EQ(five.size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) EXPECT_DOUBLE_EQ(five[k], want[k]) << k;
  EXPECT_EQ(fixed_length_vector(c, 1), (std::vector<double>{0, 10}));  // one sample: the first frame
  const std::vector<double> same = fixed_length_vector(c, 3);
  EXPECT_EQ(same, (std::vector<double>{0, 10, 1, 20, 2, 40}));
  // A one-frame clip repeats its frame.
  const Clip one(nullptr, {"a.rx"}, 120, {7});
  EXPECT_EQ(fixed_length_vector(one, 3), (std::vector<double>{7, 7, 7}));
}

// Three classes a nearest-mean rule tells apart: level near 0, level near 1,
// a rising ramp; clips of different lengths (the vector resamples them).
Clip example(int kind, int frames, std::mt19937& rng) {
  std::normal_distribution<float> noise(0, 0.05f);
  std::vector<float> d;
  for (int f = 0; f < frames; ++f) {
    const float t = static_cast<float>(f) / static_cast<float>(frames - 1);
    const float base = kind == 0 ? 0.0f : kind == 1 ? 1.0f : t;
    d.push_back(base + noise(rng));
    d.push_back(-base + noise(rng));
  }
  return Clip(nullptr, {"a.rx", "b.rx"}, 120, std::move(d));
}

TEST(SvmBaseline, SeparableClassesArePredictedWithTheirOwnLabels) {
  std::mt19937 rng(3);
  const int labels_of_kind[3] = {4, 9, 2};  // any integers
  std::vector<Clip> train_clips, test_clips;
  std::vector<int> labels, truth;
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 6; ++i) {
      train_clips.push_back(example(k, 30 + 5 * i, rng));
      labels.push_back(labels_of_kind[k]);
      if (i < 3) {
        test_clips.push_back(example(k, 25 + 9 * i, rng));
        truth.push_back(labels_of_kind[k]);
      }
    }
  std::vector<const Clip*> train, test;
  for (const Clip& c : train_clips) train.push_back(&c);
  for (const Clip& c : test_clips) test.push_back(&c);
  SvmBaseline svm;
  svm.frames = 8;
  EXPECT_EQ(svm.fit_predict(train, labels, test), truth);
  EXPECT_TRUE(svm.fit_predict(train, labels, {}).empty());
}

TEST(SvmBaseline, NeedsTrainingClips) {
  std::mt19937 rng(1);
  const Clip c = example(0, 10, rng);
  try {
    SvmBaseline{}.fit_predict({}, {}, {&c});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.reason(), "SVM baseline without training clips");
  }
}

}  // namespace
}  // namespace motiongen::eval
