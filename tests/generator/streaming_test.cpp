// train_streamed: clips read from their sources a chunk at a time.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "generator/tiny_walk_fixture.h"
#include "motiongen/mocap/error.h"

namespace motiongen::generator {
namespace {

// Sources over the fixture's clips that count how often each is read.
std::vector<ClipSource> counted_sources(const std::vector<TrainingClip>& clips, std::map<std::string, int>* reads) {
  std::vector<ClipSource> out;
  for (const TrainingClip& c : clips)
    out.push_back({c.id, [&c, reads] {
                     ++(*reads)[c.id];
                     return c.clip;
                   }});
  return out;
}

void expect_same_parameters(const Model& a, const Model& b) {
  const auto pa = a.parameters(), pb = b.parameters();
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) EXPECT_EQ(pa[i].second, pb[i].second) << pa[i].first;
}

TEST_F(TinyWalk, StreamedUnderACapThatHoldsTheDataIsTrain) {
  MOTIONGEN_REQUIRE_DATA();
  Settings s = tiny();
  s.epochs = 3;
  std::map<std::string, int> reads;
  TrainReport held, streamed;
  const Model a = train(*clips_, "walk", s, &held);
  const Model b = train_streamed(counted_sources(*clips_, &reads), "walk", s, 4.0, &streamed);
  expect_same_parameters(a, b);
  EXPECT_EQ(streamed.chunks, 1);
  EXPECT_EQ(streamed.val_clips, held.val_clips);
  EXPECT_EQ(streamed.train_windows, held.train_windows);
  EXPECT_EQ(b.feature_min(), a.feature_min());
  for (const auto& [id, n] : reads) EXPECT_EQ(n, 2) << id;  // the first pass and the one chunk's read
}

TEST_F(TinyWalk, StreamedUnderASmallCapHoldsAtMostTheCapAndReadsTheClipsEveryEpoch) {
  MOTIONGEN_REQUIRE_DATA();
  Settings s = tiny();
  s.epochs = 4;
  s.rollout = 2;
  const double cap_gb = 0.0004;  // about 0.2 MiB per part: one clip's windows per chunk
  std::map<std::string, int> reads;
  TrainReport rep;
  train_streamed(counted_sources(*clips_, &reads), "walk", s, cap_gb, &rep);
  EXPECT_GT(rep.chunks, 1);
  EXPECT_LE(rep.feature_bytes, cap_gb * double(1 << 30));
  EXPECT_GT(rep.feature_bytes, 0);
  ASSERT_EQ(rep.val_clips.size(), 1u);
  // Every epoch reads each training chunk again, unless it is the one the
  // last epoch ended with (still held); the one validation chunk is kept.
  int chunk_reads = 0;
  for (const auto& [id, n] : reads) {
    EXPECT_LE(n, 1 + s.epochs) << id;
    if (id == rep.val_clips[0])
      EXPECT_EQ(n, 2);
    else
      chunk_reads += n - 1;
  }
  EXPECT_GE(chunk_reads, s.epochs * rep.chunks - (s.epochs - 1));
  EXPECT_LT(rep.epochs.back().train_loss, rep.epochs.front().train_loss);
}

TEST_F(TinyWalk, StreamedResumeGivesTheUninterruptedModel) {
  MOTIONGEN_REQUIRE_DATA();
  Settings s = tiny();
  s.epochs = 4;
  s.dropout = 0.3;
  std::map<std::string, int> reads;
  const std::vector<ClipSource> src = counted_sources(*clips_, &reads);
  const Model full = train_streamed(src, "walk", s, 0.0004);
  Settings first = s;
  first.epochs = 2;
  first.checkpoint = ::testing::TempDir() + "/streamed.ckpt";
  train_streamed(src, "walk", first, 0.0004);
  TrainReport rep;
  const Model resumed = train_streamed(src, "walk", s, 0.0004, &rep, {}, first.checkpoint);
  EXPECT_EQ(rep.resumed_epoch, 2);
  expect_same_parameters(full, resumed);
}

// A checkpoint of one chunk layout resumed under another (held <-> a small
// cap): the window order starts again per chunk, training continues.
TEST_F(TinyWalk, ACheckpointResumesUnderAnotherCap) {
  MOTIONGEN_REQUIRE_DATA();
  std::map<std::string, int> reads;
  const std::vector<ClipSource> src = counted_sources(*clips_, &reads);
  Settings first = tiny();
  first.epochs = 2;
  first.checkpoint = ::testing::TempDir() + "/held.ckpt";
  train(*clips_, "walk", first);
  Settings s = tiny();
  s.epochs = 3;
  TrainReport rep;
  train_streamed(src, "walk", s, 0.0004, &rep, {}, first.checkpoint);
  EXPECT_GT(rep.chunks, 1);
  EXPECT_EQ(rep.resumed_epoch, 2);
  EXPECT_EQ(rep.epochs.size(), 3u);
  first.checkpoint = ::testing::TempDir() + "/streamed2.ckpt";
  train_streamed(src, "walk", first, 0.0004);
  TrainReport back;
  train(*clips_, "walk", s, &back, {}, first.checkpoint);
  EXPECT_EQ(back.resumed_epoch, 2);
  EXPECT_EQ(back.epochs.size(), 3u);
}

TEST_F(TinyWalk, StreamedNeedsAPositiveCapAndSources) {
  MOTIONGEN_REQUIRE_DATA();
  EXPECT_THROW(train_streamed({}, "walk", tiny(), 1.0), Error);
  std::map<std::string, int> reads;
  EXPECT_THROW(train_streamed(counted_sources(*clips_, &reads), "walk", tiny(), 0.0), Error);
}

}  // namespace
}  // namespace motiongen::generator
