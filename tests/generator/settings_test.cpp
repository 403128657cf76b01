#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "motiongen/generator/generator.h"
#include "motiongen/mocap/error.h"

namespace motiongen::generator {
namespace {

TEST(GeneratorSettings, Validate) {
  Settings s;
  s.hidden = 0;
  EXPECT_THROW(s.validate(), Error);
  EXPECT_NO_THROW(Settings::paper().validate());
  EXPECT_EQ(Settings::paper().window, 240);
  EXPECT_EQ(Settings::paper().root, RootFrame::world);  // the paper's features
  EXPECT_EQ(Settings{}.root, RootFrame::heading);
  EXPECT_THROW(arch_from_name("lstm"), Error);
  for (double ema : {-0.1, 1.0}) {
    Settings bad;
    bad.ema = ema;
    EXPECT_THROW(bad.validate(), Error) << ema;
  }
}

TEST(GeneratorSettings, Presets) {
  EXPECT_EQ(preset_name(Preset::paper), "paper");
  EXPECT_EQ(preset_name(Preset::residual), "residual");
  for (const Preset p : {Preset::paper, Preset::residual}) EXPECT_EQ(preset_from_name(preset_name(p)), p);
  EXPECT_THROW(preset_from_name("benchmark"), Error);
  const Settings paper = Settings::preset(Preset::paper);
  EXPECT_EQ(paper.arch, Arch::paper);
  EXPECT_EQ(paper.window, Settings::paper().window);
  EXPECT_EQ(paper.rate_step, 1);
  EXPECT_EQ(paper.rollout, 1);
  EXPECT_TRUE(paper.relu_output);
  EXPECT_EQ(paper.root, RootFrame::world);
  const Settings residual = Settings::preset(Preset::residual);
  EXPECT_EQ(residual.arch, Arch::residual);
  EXPECT_EQ(residual.window, Settings{}.window);
  EXPECT_EQ(residual.rate_step, 4);
  EXPECT_EQ(residual.rollout, Settings::kAutoRollout);
  EXPECT_EQ(residual.root, RootFrame::heading);
  EXPECT_NO_THROW(residual.validate());
  Settings negative;
  negative.rollout = -1;
  EXPECT_THROW(negative.validate(), Error);
}

// Clips of `frames` frames each (one channel; resolve_rollout reads only the length).
std::vector<TrainingClip> clips_of(const std::vector<int>& frames) {
  std::vector<TrainingClip> out;
  for (std::size_t i = 0; i < frames.size(); ++i)
    out.push_back({"c" + std::to_string(i),
                   Clip(nullptr, {"a"}, 120.0, std::vector<float>(static_cast<std::size_t>(frames[i]), 0.0f),
                        AngleUnit::degrees)});
  return out;
}

TEST(GeneratorSettings, ResolveRollout) {
  Settings s = Settings::preset(Preset::residual);  // window 60 at rate step 4: 15 model frames
  ASSERT_EQ(s.model_window(), 15);
  // Room beyond the window (model frames): 3, 10, 20, 100; the quarter
  // shortest is 10, so three quarters of the clips give a window.
  const auto clips = clips_of({4 * 18, 4 * 25 + 3, 4 * 35, 4 * 115});
  EXPECT_EQ(resolve_rollout(s, clips), 10);
  EXPECT_EQ(resolve_rollout(s, clips_of({4 * 200, 4 * 300})), kMaxAutoRollout);
  EXPECT_EQ(resolve_rollout(s, clips_of({8, 8, 8})), 1);  // too short for any: at least 1
  EXPECT_THROW(resolve_rollout(s, {}), Error);
  s.rate_step = 2;  // the model rate and window follow the settings: 30 model frames
  EXPECT_EQ(resolve_rollout(s, clips_of({2 * 42, 2 * 40})), 10);
  s.rollout = 7;
  EXPECT_EQ(resolve_rollout(s, clips), 7);  // given: kept
  EXPECT_EQ(resolve_rollout(Settings::preset(Preset::paper), clips), Settings::paper().rollout);
  Settings paper_auto = Settings::paper();
  paper_auto.rollout = Settings::kAutoRollout;
  EXPECT_EQ(resolve_rollout(paper_auto, clips), 1);
}

}  // namespace
}  // namespace motiongen::generator
