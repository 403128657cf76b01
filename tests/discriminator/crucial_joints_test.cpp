#include "discriminator/crucial_joints.h"

#include <gtest/gtest.h>

namespace motiongen::discriminator {
namespace {

TEST(CrucialJoints, EveryDofOverTheThresholdOrTheBestRanked) {
  EXPECT_EQ(joint_of("lfemur.rx"), "lfemur");
  const std::vector<std::string> channels = {"a.x", "a.y", "b.x", "c.x"};
  const std::vector<double> accuracy = {1.0, 0.99, 1.0, 0.5};
  Settings s;
  s.crucial_threshold = 0.995;
  s.min_crucial_joints = 1;
  const CrucialChoice over = rank_joints(channels, accuracy, s);
  EXPECT_EQ(over.joints, (std::vector<std::string>{"b"}));  // a's worst DOF misses the threshold
  EXPECT_EQ(over.rule.rfind("1 joints have every DOF at or above the threshold", 0), 0u) << over.rule;
  s.min_crucial_joints = 2;
  const CrucialChoice ranked = rank_joints(channels, accuracy, s);
  EXPECT_EQ(ranked.joints, (std::vector<std::string>{"b", "a"}));  // by mean DOF accuracy
  EXPECT_EQ(ranked.rule.rfind("only 1 joints reach the threshold", 0), 0u) << ranked.rule;
}

}  // namespace
}  // namespace motiongen::discriminator
