// The features a model compares: of the training set (rate, channels,
// normaliser) and of a clip to recognise (resampled to the model's rate).
#include <gtest/gtest.h>

#include <random>

#include "discriminator/test_clips.h"
#include "discriminator/training_features.h"
#include "motiongen/mocap/error.h"

namespace motiongen::discriminator {
namespace {

TEST(Model, FirstSetOfAStyle) {
  Model m;
  m.template_style = {1, 0, 1, 2};
  EXPECT_EQ(m.first_set(1), 0);
  EXPECT_EQ(m.first_set(0), 1);
  EXPECT_EQ(m.first_set(2), 3);
  EXPECT_EQ(m.first_set(3), -1);
  EXPECT_EQ(m.sets(), 4);
}

TEST(Model, TrainingFeaturesTakeTheFirstClipsRateAndFitTheNormalizer) {
  MOTIONGEN_REQUIRE_DATA();
  const auto sk = cmu_skeleton();
  std::mt19937 rng(3);
  std::vector<TrainingClip> input = slow_and_fast(sk, 2, rng);
  input.push_back({"c0", "s", "unknown", synthetic(sk, 60, 30, rng)});              // not a model style: ignored
  input.push_back({"d0", "s", "slow", resample(synthetic(sk, 120, 30, rng), 60)});  // another rate: resampled
  Model model;
  model.styles = {"slow", "fast"};
  const TrainingFeatures tf = training_features(input, model);
  ASSERT_EQ(tf.clips.size(), 5u);
  EXPECT_EQ(tf.style, (std::vector<int>{0, 1, 0, 1, 0}));
  EXPECT_DOUBLE_EQ(model.fps, 120);
  EXPECT_DOUBLE_EQ(tf.clips.back().fps(), 120);
  EXPECT_NEAR(tf.clips.back().frames(), 240, 2);
  EXPECT_EQ(model.channels, tf.clips[0].channel_names());
  ASSERT_EQ(model.normalizer.min.size(), model.channels.size());
  // Fitted on these clips: every normalised value lies in [0, 1].
  for (const Clip& c : tf.clips)
    for (int f = 0; f < c.frames(); ++f)
      for (int ch = 0; ch < c.channels(); ++ch) {
        ASSERT_GE(c.at(f, ch), -1e-5f);
        ASSERT_LE(c.at(f, ch), 1 + 1e-5f);
      }
}

TEST(Model, AStyleWithoutClipsIsAnError) {
  MOTIONGEN_REQUIRE_DATA();
  const auto sk = cmu_skeleton();
  std::mt19937 rng(4);
  Model model;
  model.styles = {"slow", "fast", "jump"};
  try {
    training_features(slow_and_fast(sk, 1, rng), model);
    FAIL() << "no error for a style without clips";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no training clip of style 'jump'"), std::string::npos) << e.what();
  }
}

TEST(Model, FeaturesOfAClipAreResampledToTheModelsRateAndNormalised) {
  MOTIONGEN_REQUIRE_DATA();
  const auto sk = cmu_skeleton();
  std::mt19937 rng(5);
  Model model;
  model.styles = {"slow", "fast"};
  training_features(slow_and_fast(sk, 2, rng), model);
  const Clip at_120 = synthetic(sk, 120, 30, rng);
  const Clip features = model_features(model, resample(at_120, 30));
  EXPECT_DOUBLE_EQ(features.fps(), model.fps);
  EXPECT_NEAR(features.frames(), at_120.frames(), 4);
  EXPECT_EQ(features.channel_names(), model.channels);
  // The same clip at the model's own rate: normalised by the same normaliser.
  Clip expected = feature_clip(at_120, model.settings);
  model.normalizer.apply(expected);
  const Clip same_rate = model_features(model, at_120);
  ASSERT_EQ(same_rate.frames(), expected.frames());
  for (int f = 0; f < expected.frames(); f += 17)
    for (int ch = 0; ch < expected.channels(); ++ch) ASSERT_FLOAT_EQ(same_rate.at(f, ch), expected.at(f, ch));
}

}  // namespace
}  // namespace motiongen::discriminator
