#include "discriminator/scoring.h"

#include <gtest/gtest.h>

#include <vector>

#include "motiongen/discriminator/model.h"
#include "motiongen/discriminator/recognizer.h"

namespace motiongen::discriminator {
namespace {

Sample one_channel(std::vector<float> values) {
  Sample smp;
  smp.len = static_cast<int>(values.size());
  smp.data = std::move(values);
  return smp;
}

TEST(Scoring, VotesCompareSummedPathCostsNotPerCellDistances) {
  const Sample smp = one_channel(std::vector<float>(10, 0.0f));
  const std::vector<std::vector<float>> templates = {std::vector<float>(10, 0.0f), std::vector<float>(30, 0.0f)};
  const std::vector<int> style = {0, 1};
  const SetsView sets(templates, style);
  const float nearer_long[] = {1.0f, 0.4f};  // path costs 20 and 16
  EXPECT_EQ(voted_set(nearer_long, smp, sets, 1, 0), 1u);
  const float nearer_short[] = {0.4f, 0.3f};  // path costs 8 and 12
  EXPECT_EQ(voted_set(nearer_short, smp, sets, 1, 0), 0u);
}

TEST(Scoring, AClipOnItsOwnTemplatesGetsEveryVote) {
  const std::vector<float> wave = {0, 1, 2, 3, 2, 1, 0, 1, 2, 3};
  const Sample smp = one_channel(wave);
  const std::vector<std::vector<float>> templates = {wave, std::vector<float>(10, 5.0f)};
  const std::vector<int> style = {0, 1};
  const ClipScore cs = score_samples({&smp, &smp}, SetsView(templates, style), 2, 1, {0}, {3, false}, 1);
  EXPECT_EQ(cs.votes, (std::vector<int>{2, 0}));
  EXPECT_EQ(cs.best, 0);
  EXPECT_EQ(cs.nearest, 0);
  EXPECT_DOUBLE_EQ(cs.agreement, 1.0);
  EXPECT_DOUBLE_EQ(cs.distance, 0.0);
  EXPECT_DOUBLE_EQ(cs.nearest_agreement, 1.0);
  ASSERT_EQ(cs.style_distance.size(), 2u);
  EXPECT_GT(cs.style_distance[1], 0.0);
  ASSERT_EQ(cs.windows.size(), 2u);
  EXPECT_EQ(cs.windows[0].style, 0);
}

TEST(Scoring, NoveltyAndTheCalibratedVoteThreshold) {
  EXPECT_DOUBLE_EQ(novelty(1.0, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(novelty(1.0, 0.001), 1.0 / kMinAgreement);  // shares below the floor count as the floor
  Model model;
  model.novelty_limit = 2.0;
  model.crucial_channels = {0, 1, 2};
  Recognition r;
  r.windows = 2;
  r.nearest_distance = 1.0;
  EXPECT_DOUBLE_EQ(calibrated_vote_threshold(model, r), 0.5 * 3 * 2);
  r.nearest_distance = 0.01;  // near enough that any vote count is accepted
  EXPECT_DOUBLE_EQ(calibrated_vote_threshold(model, r), 0.0);
}

}  // namespace
}  // namespace motiongen::discriminator
