// The named presets of `motiongen reproduce`.
#include "motiongen/reproduce/reproduce.h"

#include <gtest/gtest.h>

#include "motiongen/mocap/error.h"

namespace motiongen::reproduce {
namespace {

TEST(ReproduceMode, NamesRoundTrip) {
  for (const ReproduceMode mode : {ReproduceMode::quick, ReproduceMode::full, ReproduceMode::tiny})
    EXPECT_EQ(mode_from_name(mode_name(mode)), mode);
  EXPECT_THROW(mode_from_name("huge"), Error);
}

TEST(ReproduceConfig, PresetsDiffer) {
  const auto quick = ReproduceConfig::preset(ReproduceMode::quick), full = ReproduceConfig::preset(ReproduceMode::full),
             tiny = ReproduceConfig::preset(ReproduceMode::tiny);
  EXPECT_LT(quick.model_minutes, full.model_minutes);
  EXPECT_LT(tiny.model_minutes, quick.model_minutes);
  EXPECT_FALSE(quick.walk_world_root_ablation);
  EXPECT_FALSE(quick.slow_walk_ablations);
  EXPECT_TRUE(full.disc_variants);
  EXPECT_EQ(tiny.benchmark_minutes, 0);
}

}  // namespace
}  // namespace motiongen::reproduce
