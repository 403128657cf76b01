#include "motiongen/eval/repair_baselines.h"

#include <gtest/gtest.h>

#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/error.h"
#include "support/test_data.h"

namespace motiongen::eval {
namespace {

TEST(RepairBaselines, ExactOnAStraightLineAndOnlyInsideTheGap) {
  MOTIONGEN_REQUIRE_DATA();
  const auto sk = load_asf(test::data_path("cmu/35/35.asf"));
  const Clip clip = load_amc(test::data_path("cmu/35/35_01.amc"), sk);
  const int c0 = clip.skeleton()->bone(clip.skeleton()->find_bone("lfemur")).first_channel;
  // The interpolation baselines are exact on a straight line.
  Clip line = clip;
  for (int f = 0; f < line.frames(); ++f) line.at(f, c0) = static_cast<float>(f);
  EXPECT_FLOAT_EQ(repair_linear(line, {"lfemur"}, 10, 20).at(15, c0), 15.0f);
  EXPECT_NEAR(repair_cubic(line, {"lfemur"}, 10, 20).at(15, c0), 15.0f, 1e-3);
  // Only the bone's channels inside the gap change.
  for (const Clip& fixed : {repair_linear(clip, {"lfemur"}, 100, 159), repair_cubic(clip, {"lfemur"}, 100, 159)}) {
    int changed_outside = 0;
    for (int f = 0; f < clip.frames(); ++f)
      for (int c = 0; c < clip.channels(); ++c) {
        const bool in_gap = f >= 100 && f <= 159 && c >= c0 && c < c0 + 3;
        if (!in_gap && fixed.at(f, c) != clip.at(f, c)) ++changed_outside;
      }
    EXPECT_EQ(changed_outside, 0);
  }
  EXPECT_THROW(repair_linear(clip, {"lfemur"}, 20, 10), Error);
  EXPECT_THROW(repair_cubic(clip, {"lfemur"}, 0, clip.frames()), Error);
}

}  // namespace
}  // namespace motiongen::eval
