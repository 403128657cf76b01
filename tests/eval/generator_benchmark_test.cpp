#include "motiongen/eval/generator_benchmark.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "motiongen/mocap/error.h"

namespace motiongen::eval {
namespace {

TEST(GeneratorBenchmark, PresetsDifferOnlyWhereThePresetDecides) {
  const generator::Settings residual = benchmark_model_settings(generator::Preset::residual).generator;
  const generator::Settings paper = benchmark_model_settings(generator::Preset::paper).generator;
  EXPECT_EQ(residual.arch, generator::Arch::residual);
  EXPECT_EQ(paper.arch, generator::Arch::paper);
  EXPECT_EQ(residual.rollout, kPredicted);
  EXPECT_EQ(paper.rollout, generator::Settings::preset(generator::Preset::paper).rollout);
  EXPECT_EQ(residual.clip_grad, 1.0);
  EXPECT_EQ(paper.clip_grad, 0.0);
  for (const generator::Settings* s : {&residual, &paper}) {
    EXPECT_EQ(s->window, kObserved);
    EXPECT_EQ(s->layers, 1);
    EXPECT_EQ(s->hidden, 256);
    EXPECT_EQ(s->window_stride, 2);
  }
}

TEST(GeneratorBenchmark, FeaturesAreValuesThenClampedScaledChanges) {
  // 3 frames of 2 values; channels: value 1, change of value 1.
  const double rows[] = {0.0, 1.0, 0.0, 1.1, 0.0, 3.0};
  const std::vector<BenchmarkChannel> channels = benchmark_channels({1}, true);
  ASSERT_EQ(channels.size(), 2u);
  EXPECT_EQ(channel_name(channels[0]), "d1");
  EXPECT_EQ(channel_name(channels[1]), "v1");
  const std::vector<float> f = benchmark_features(rows, 3, 2, channels);
  ASSERT_EQ(f.size(), 6u);
  EXPECT_FLOAT_EQ(f[0], 1.0f);
  EXPECT_NEAR(f[1], 0.1 * kVelocityGain, 1e-5);  // frame 0 repeats frame 1's change
  EXPECT_NEAR(f[3], 0.1 * kVelocityGain, 1e-5);
  EXPECT_FLOAT_EQ(f[5], static_cast<float>(kVelocityClamp * kVelocityGain));  // a jump of 1.9 is clamped
  EXPECT_EQ(benchmark_channels({1, 4}, false).size(), 2u);
}

TEST(GeneratorBenchmark, VaryingDimsSkipTheGlobalOnesAndConstants) {
  SplitFile file;
  file.path = "a.txt";
  file.seq.values = 9;
  file.seq.frames = 2;
  file.seq.data.assign(18, 0.0);
  file.seq.data[0] = 5.0;       // dim 0 (global) varies: ignored
  file.seq.data[9 + 7] = 0.5;   // dim 7 varies
  file.seq.data[9 + 8] = 1e-5;  // dim 8: within the 1e-4 threshold
  EXPECT_EQ(varying_dims({file}), std::vector<int>{7});
  SplitFile other = file;
  other.seq.values = 8;
  EXPECT_THROW(varying_dims({file, other}), Error);
}

// A tiny model on synthetic series with the given feature names.
generator::Model tiny_model(const std::vector<std::string>& names) {
  generator::Settings s = benchmark_model_settings(generator::Preset::residual).generator;
  s.hidden = 4;
  s.epochs = 1;
  std::vector<generator::TrainingSeries> series;
  for (int id = 0; id < 3; ++id) {
    std::vector<float> values(100 * names.size());
    for (std::size_t i = 0; i < values.size(); ++i)
      values[i] = static_cast<float>(std::sin(0.1 * static_cast<double>(i) + id));
    series.push_back({"s" + std::to_string(id), Clip(nullptr, names, 25.0, values, AngleUnit::radians)});
  }
  return generator::train_series(series, "cmu-mocap", s);
}

TEST(GeneratorBenchmark, ModelChannelsComeFromItsFeatureNames) {
  const generator::Model model = tiny_model({"d7", "v7"});
  const std::vector<BenchmarkChannel> channels = channels_of(model, "bench.gen");
  ASSERT_EQ(channels.size(), 2u);
  EXPECT_EQ(channels[0].dim, 7);
  EXPECT_FALSE(channels[0].velocity);
  EXPECT_TRUE(channels[1].velocity);
  EXPECT_THROW(channels_of(tiny_model({"lfemur.rx"}), "walk.gen"), Error);
  // The predictor fills the model's dims and repeats the last observed value elsewhere.
  const int values = 9;
  std::vector<double> observed(static_cast<std::size_t>(kObserved) * values, 0.5);
  const Predictor predict = benchmark_predictor(model, channels, std::numeric_limits<float>::infinity());
  const std::vector<double> out = predict(observed.data(), kObserved, values);
  ASSERT_EQ(out.size(), static_cast<std::size_t>(kPredicted) * values);
  EXPECT_DOUBLE_EQ(out[0], 0.5);
  EXPECT_TRUE(std::isfinite(out[7]));
  EXPECT_THROW(predict(observed.data(), kObserved, 5), Error);  // dim 7 is beyond a 5-value row
  // The 3D protocol observes 10 frames: the prediction still has 25.
  EXPECT_EQ(predict(observed.data(), kObserved3d, values).size(), static_cast<std::size_t>(kPredicted) * values);
}

}  // namespace
}  // namespace motiongen::eval
