// The job names the plan and the report share.
#include "reproduce/job_names.h"

#include <gtest/gtest.h>

#include <set>

namespace motiongen::reproduce::job_names {
namespace {

TEST(JobNames, Composed) {
  EXPECT_EQ(discriminator_eval(eval::Dataset::cmu, DiscriminatorVariant::paper), "disc-cmu-paper");
  EXPECT_EQ(discriminator_eval(eval::Dataset::hdm05, DiscriminatorVariant::ours), "disc-hdm05-default");
  EXPECT_EQ(discriminator_eval(eval::Dataset::hdm05, DiscriminatorVariant::expmap_dba_w300),
            "disc-hdm05-expmap-dba-w300");
  EXPECT_EQ(grid_model(2, 240), "grid-2x240");
  EXPECT_EQ(table1_eval(2, 240, false), "table1-2x240-train");
  EXPECT_EQ(table1_eval(1, 4, true), "table1-1x4-test");
  EXPECT_EQ(ablation_model(WalkAblation::no_rollout), "ablation-no-rollout");
  EXPECT_EQ(ablation_eval(WalkAblation::world_root), "goal-walk-world-root");
  EXPECT_EQ(ablation_model(SlowWalkAblation::short_window), "ablation-slow-short-window");
  EXPECT_EQ(ablation_eval(SlowWalkAblation::no_tempo), "goal-slow-no-tempo");
}

TEST(JobNames, ListsAreDistinct) {
  std::set<std::string> names;
  for (const auto v : discriminator_variants()) EXPECT_TRUE(names.insert(variant_name(v)).second);
  EXPECT_EQ(names.size(), 5u);
  names.clear();
  for (const auto a : walk_ablations()) EXPECT_TRUE(names.insert(ablation_eval(a)).second);
  for (const auto a : slow_walk_ablations()) EXPECT_TRUE(names.insert(ablation_eval(a)).second);
  EXPECT_EQ(names.size(), 9u);
}

}  // namespace
}  // namespace motiongen::reproduce::job_names
