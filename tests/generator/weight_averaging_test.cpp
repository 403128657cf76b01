#include <gtest/gtest.h>

#include <vector>

#include "generator/tiny_walk_fixture.h"
#include "support/test_data.h"

namespace motiongen::generator {
namespace {

// The averaged weights (Settings::ema) are used, and saved with the settings.
TEST_F(TinyWalk, AveragedWeightsAreNotTheRawOnes) {
  MOTIONGEN_REQUIRE_DATA();
  std::vector<std::vector<float>> generated;
  for (double ema : {0.0, 0.9}) {
    Settings s = tiny();
    s.epochs = 4;
    s.dropout = 0.3;
    s.layers = 2;
    s.ema = ema;
    const Model full = train(*clips_, "walk", s);
    const Clip& seed = (*clips_)[2].clip;
    generated.push_back(full.generate(seed, 100).data());
    EXPECT_EQ(full.settings().ema, ema);
  }
  EXPECT_NE(generated[0], generated[1]) << "the averaged weights are the raw ones";
}

}  // namespace
}  // namespace motiongen::generator
