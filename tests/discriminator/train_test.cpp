#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "motiongen/discriminator/discriminator.h"
#include "test_clips.h"

namespace motiongen::discriminator {
namespace {

TEST(Recognition, ShortCyclicClipsAreComparedAtEveryShift) {
  MOTIONGEN_REQUIRE_DATA();
  // Whole clips along the length-normalised diagonal compare phases, not
  // shapes: a clip that starts half a cycle later than a template is far from
  // it whatever its style. Crops (template sets settle on phases) compared at
  // every shift name the shape.
  const auto sk = parse_asf(read_file(test::data_path("cmu/35/35.asf")));
  std::mt19937 rng(21);
  std::vector<TrainingClip> training;
  for (int k = 0; k < 8; ++k) {
    training.push_back({"p" + std::to_string(k), "s", "plain", short_cycle(sk, false, 130 + 3 * k, rng)});
    training.push_back({"h" + std::to_string(k), "s", "harmonic", short_cycle(sk, true, 130 + 3 * k, rng)});
  }
  Settings s;
  s.calibration_folds = 4;
  s.short_crop = 0;
  const Model whole = train(training, {"plain", "harmonic"}, s);
  s.short_crop = 96;
  const Model crops = train(training, {"plain", "harmonic"}, s);
  s.short_crop = Settings::kAutoShortCrop;
  const Model chosen = train(training, {"plain", "harmonic"}, s);
  EXPECT_EQ(whole.diagnostics.short_clips, "whole clips (asked)");
  EXPECT_EQ(chosen.settings.short_crop, 96) << chosen.diagnostics.short_clips;
  EXPECT_EQ(chosen.diagnostics.short_clips.rfind("crops of 96 frames (auto: ", 0), 0u)
      << chosen.diagnostics.short_clips;
  EXPECT_EQ(chosen.templates, crops.templates);
  int right_whole = 0, right_crops = 0;
  const int probes = 20;
  for (int k = 0; k < probes; ++k) {
    const bool harmonic = k % 2 == 1;
    const Clip probe = short_cycle(sk, harmonic, 125 + 2 * k, rng);
    const char* truth = harmonic ? "harmonic" : "plain";
    right_whole += whole.styles[static_cast<std::size_t>(recognize(whole, probe).nearest)] == truth ? 1 : 0;
    const Recognition one = recognize(crops, probe, 1), two = recognize(crops, probe, 2);
    right_crops += crops.styles[static_cast<std::size_t>(one.nearest)] == truth ? 1 : 0;
    // The shifted comparisons of the packed templates equal the pair batch's.
    EXPECT_EQ(one.style_distance, two.style_distance);
    EXPECT_EQ(one.votes, two.votes);
  }
  EXPECT_GE(right_crops, probes - 1);
  EXPECT_LT(right_whole, right_crops) << "whole clips " << right_whole << ", crops " << right_crops;
  std::printf("short cyclic clips named right: whole clips %d/%d, crops at every shift %d/%d\n", right_whole, probes,
              right_crops, probes);
  // No clip shorter than a window: auto trains once, whole clips.
  s.window = 120;
  s.stride = 60;
  EXPECT_EQ(train(training, {"plain", "harmonic"}, s).diagnostics.short_clips,
            "no training clip is shorter than a window");
}

}  // namespace
}  // namespace motiongen::discriminator
