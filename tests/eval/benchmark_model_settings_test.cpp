#include "motiongen/eval/benchmark_model_settings.h"

#include <gtest/gtest.h>

#include "motiongen/eval/cmu_mocap.h"

namespace motiongen::eval {
namespace {

TEST(BenchmarkModelSettings, AdaptsThePresetToTheBenchmarkFeatures) {
  const BenchmarkModelSettings residual = benchmark_model_settings(generator::Settings{});
  const generator::Settings& s = residual.generator;
  EXPECT_EQ(s.arch, generator::Arch::residual);
  EXPECT_EQ(s.window, kObserved);
  EXPECT_EQ(s.rate_step, 1);
  EXPECT_EQ(s.rollout, kPredicted);
  EXPECT_EQ(s.root, generator::RootFrame::world);
  EXPECT_EQ(s.tempo, std::vector<double>{1.0});
  EXPECT_TRUE(s.uniform_scale);
  EXPECT_TRUE(s.zero_init_output);
  EXPECT_EQ(s.layers, 1);
  EXPECT_EQ(s.hidden, 256);
  EXPECT_TRUE(residual.velocity_inputs);
  EXPECT_EQ(residual.max_train_files, 0);
  EXPECT_DOUBLE_EQ(residual.clamp_margin, 0.25);
}

TEST(BenchmarkModelSettings, KeepsWhatThePresetDecides) {
  generator::Settings paper;
  paper.arch = generator::Arch::paper;
  paper.rollout = 1;
  paper.clip_grad = 0;
  paper.relu_output = true;
  paper.window_stride = 4;
  const generator::Settings s = benchmark_model_settings(paper).generator;
  EXPECT_EQ(s.rollout, 1);  // the paper's one-step loss
  EXPECT_EQ(s.clip_grad, 0);
  EXPECT_TRUE(s.relu_output);
  EXPECT_EQ(s.window_stride, 2);  // the benchmark's windows, whatever the preset's
  EXPECT_EQ(s.window, kObserved);
}

}  // namespace
}  // namespace motiongen::eval
