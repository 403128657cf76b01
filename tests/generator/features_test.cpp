#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "generator/tiny_walk_fixture.h"
#include "motiongen/mocap/error.h"
#include "support/test_data.h"

namespace motiongen::generator {
namespace {

TEST_F(TinyWalk, HeadingFrameFeaturesDoNotDependOnWhichWayThePerformerFaces) {
  MOTIONGEN_REQUIRE_DATA();
  const Clip& seed = (*clips_)[0].clip;
  const Clip seed_turned = turned(seed, 100);
  // Features: the same whichever way the walker faces.
  const Clip fa = generator_features(seed, RootFrame::heading),
             fb = generator_features(seed_turned, RootFrame::heading);
  ASSERT_EQ(fa.channel_names(), fb.channel_names());
  EXPECT_EQ(fa.find_channel("root.rx"), -1);
  EXPECT_GE(fa.find_channel("root.heading_offset"), 0);
  for (int f = 0; f < fa.frames(); ++f)
    for (int c = 0; c < fa.channels(); ++c)
      ASSERT_NEAR(fa.at(f, c), fb.at(f, c), 2e-3) << fa.channel_names()[static_cast<std::size_t>(c)];
  // ... while the world-frame features differ.
  const Clip wa = generator_features(seed), wb = generator_features(seed_turned);
  EXPECT_GT(std::abs(wa.at(10, wa.find_channel("root.vz")) - wb.at(10, wb.find_channel("root.vz"))), 1e-3);
  EXPECT_THROW(root_frame_from_name("local"), Error);
}

}  // namespace
}  // namespace motiongen::generator
