#include "discriminator/samples.h"

#include <gtest/gtest.h>

#include <vector>

namespace motiongen::discriminator {
namespace {

// A feature clip of two channels: channel 0 counts frames, channel 1 is -frame.
Clip ramp(int frames) {
  std::vector<float> data;
  for (int t = 0; t < frames; ++t) {
    data.push_back(static_cast<float>(t));
    data.push_back(static_cast<float>(-t));
  }
  return Clip(nullptr, {"a.x", "b.x"}, 120, data);
}

TEST(Samples, WindowsAreChannelMajorCopies) {
  Settings s;
  s.window = 10;
  s.stride = 5;
  const std::vector<Sample> samples = cut_samples(ramp(22), 3, 1, s);
  ASSERT_EQ(samples.size(), 3u);  // starts 0, 5, 10 (the partial window is dropped)
  EXPECT_EQ(samples[1].start, 5);
  EXPECT_EQ(samples[1].len, 10);
  EXPECT_EQ(samples[1].clip, 3);
  EXPECT_EQ(samples[1].style, 1);
  EXPECT_FALSE(samples[1].whole);
  EXPECT_FLOAT_EQ(samples[1].channel(0)[0], 5.0f);
  EXPECT_FLOAT_EQ(samples[1].channel(0)[9], 14.0f);
  EXPECT_FLOAT_EQ(samples[1].channel(1)[2], -7.0f);
}

TEST(Samples, ShortClipsAreWholeSamplesAndCropsForTemplates) {
  Settings s;
  s.window = 40;
  s.short_crop = 0;
  const Clip clip = ramp(30);
  const std::vector<Sample> off = cut_samples(clip, 0, 0, s);
  ASSERT_EQ(off.size(), 1u);
  EXPECT_EQ(off[0].len, 30);
  EXPECT_FALSE(off[0].whole);  // without crops: compared along the diagonal
  EXPECT_EQ(template_samples(clip, 0, 0, s).size(), 1u);
  s.short_crop = 12;
  s.short_crop_stride = 8;
  const std::vector<Sample> whole = cut_samples(clip, 0, 0, s);
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_TRUE(whole[0].whole);
  const std::vector<Sample> crops = template_samples(clip, 0, 0, s);
  ASSERT_EQ(crops.size(), 3u);  // starts 0, 8, 16
  EXPECT_EQ(crops[2].start, 16);
  EXPECT_EQ(crops[2].len, 12);
  // Training samples: windows recognised by, crops as template material.
  const TrainingSamples training = cut_training_samples({clip, ramp(50)}, {0, 1}, s);
  EXPECT_TRUE(training.cropped);
  EXPECT_EQ(training.windows.size(), 2u);
  EXPECT_EQ(training.material().size(), 4u);  // three crops and the long clip's window
  EXPECT_EQ(pointers(training.windows)[1], &training.windows[1]);
}

TEST(Samples, ShiftsCoverTheWholeClip) {
  std::vector<int> starts;
  for_each_shift(20, 8, 4, [&](int sh) { starts.push_back(sh); });
  EXPECT_EQ(starts, (std::vector<int>{0, 4, 8, 12}));
  Sample smp;
  smp.whole = true;
  smp.len = 20;
  EXPECT_TRUE(shifts(smp, 8, {3, false}));
  EXPECT_FALSE(shifts(smp, 8, {3, true}));  // full band: no shifts
  EXPECT_FALSE(shifts(smp, 20, {3, false}));
  smp.whole = false;
  EXPECT_FALSE(shifts(smp, 8, {3, false}));
  EXPECT_EQ(shift_step({3, false}), 4);
}

}  // namespace
}  // namespace motiongen::discriminator
