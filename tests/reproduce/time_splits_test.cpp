// Table 4's long takes split in time, on the shared data.
#include "reproduce/time_splits.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "motiongen/mocap/dataset.h"
#include "motiongen/mocap/manifest.h"

namespace motiongen::reproduce {
namespace {

TEST(TimeSplits, FirstPartTrainsLastPartTestsAfterAGap) {
  const std::string data = MOTIONGEN_DATA_DIR;
  if (!std::filesystem::exists(data + "/MANIFEST.tsv")) GTEST_SKIP() << "no shared data at " << data;
  const Manifest manifest = load_manifest(data + "/MANIFEST.tsv");
  const auto dir = std::filesystem::temp_directory_path() / "motiongen-time-splits";
  std::filesystem::remove_all(dir);
  const auto split = write_time_splits(manifest, {{"slow walk", "91_10"}, {"slow walk", "99_99"}}, dir.string());
  ASSERT_EQ(split, std::vector<std::string>{"91_10"});
  DatasetFilter whole;
  whole.trials = {"91_10"};
  const auto take = load_dataset(manifest, manifest.root, whole);
  ASSERT_EQ(take.size(), 1u);
  const int frames = take[0].clip.frames();
  const int train = static_cast<int>(eval::kTimeSplitTrainFraction * frames);
  const Manifest parts = load_manifest((dir / "MANIFEST.tsv").string());
  ASSERT_EQ(parts.rows.size(), 2u);
  const auto clips = load_dataset(parts, parts.root, DatasetFilter{});
  ASSERT_EQ(clips.size(), 2u);
  EXPECT_EQ(clips[0].row->trial, "10-train");
  EXPECT_EQ(clips[0].clip.frames(), train);
  EXPECT_EQ(clips[1].clip.frames(), frames - train - eval::kTimeSplitGapFrames);
  EXPECT_EQ(clips[1].row->style, "slow walk");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace motiongen::reproduce
