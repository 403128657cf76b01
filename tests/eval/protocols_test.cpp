#include "motiongen/eval/protocols.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

namespace motiongen::eval {
namespace {

TEST(Protocols, DatasetNamesRoundTrip) {
  for (const std::string& name : dataset_names()) EXPECT_EQ(dataset_name(dataset_from_name(name)), name);
  EXPECT_THROW(dataset_from_name("mpii"), std::invalid_argument);
  EXPECT_EQ(manifest_dataset(Dataset::cmu), "CMU");
  EXPECT_EQ(manifest_dataset(Dataset::hdm05), "HDM05");
}

TEST(Protocols, KnownStyles) {
  EXPECT_EQ(known_styles(Dataset::cmu).size(), 6u);
  EXPECT_EQ(known_styles(Dataset::hdm05).size(), 10u);
  EXPECT_EQ(hdm05_actors(), (std::vector<std::string>{"bd", "bk", "dg", "mm"}));
  // The Fig. 5 styles are known CMU styles.
  for (const std::string& style : template_figure_styles())
    EXPECT_NE(std::find(cmu_styles().begin(), cmu_styles().end(), style), cmu_styles().end()) << style;
}

TEST(Protocols, SplitsDescribeTheirPerformers) {
  const std::string hdm05 = what_the_splits_measure(Dataset::hdm05);
  for (const std::string& actor : hdm05_actors()) EXPECT_NE(hdm05.find(actor), std::string::npos) << actor;
  EXPECT_NE(std::string(what_the_splits_measure(Dataset::cmu)).find("70/30"), std::string::npos);
}

TEST(Protocols, GeneratorTrialSplitsAreDisjoint) {
  for (const TrialSplit* split : {&walk_trials(), &run_trials()}) {
    EXPECT_FALSE(split->train.empty());
    EXPECT_FALSE(split->test.empty());
    for (const std::string& trial : split->test)
      EXPECT_EQ(std::find(split->train.begin(), split->train.end(), trial), split->train.end()) << trial;
  }
  EXPECT_EQ(table4_takes().size(), 5u);
  EXPECT_GT(kTimeSplitTrainFraction, 0.0);
  EXPECT_LT(kTimeSplitTrainFraction, 1.0);
}

}  // namespace
}  // namespace motiongen::eval
