#include "motiongen/mocap/dataset.h"

#include <gtest/gtest.h>

#include "mocap/small_files.h"
#include "mocap/temp_dir.h"
#include "motiongen/mocap/error.h"
#include "support/test_data.h"

namespace motiongen {
namespace {

// Two subjects of two datasets; s1_02 is listed at 60 fps.
struct SmallDataset {
  test::TempDir dir;
  Manifest manifest;
  SmallDataset() {
    dir.write("s1/s1.asf", test::small_asf());
    dir.write("s2/s2.asf", test::small_asf());
    dir.write("s1/s1_01.amc", test::small_amc(3));
    dir.write("s1/s1_02.amc", test::small_amc(4));
    dir.write("s2/s2_01.amc", test::small_amc(5));
    manifest = load_manifest(dir.write("MANIFEST.tsv",
                                       "path\tdataset\tsubject\ttrial\tstyle\tskeleton\tframes\tfps\n"
                                       "s1/s1.asf\tCMU\ts1\t\tskeleton (ASF)\t\t\t\n"
                                       "s1/s1_01.amc\tCMU\ts1\t01\twalk\ts1/s1.asf\t3\t120\n"
                                       "s1/s1_02.amc\tCMU\ts1\t02\trun\ts1/s1.asf\t4\t60\n"
                                       "s2/s2_01.amc\tHDM05\ts2\t01\twalk\ts2/s2.asf\t5\t120\n"));
  }
  std::vector<std::string> paths(const DatasetFilter& filter) const {
    std::vector<std::string> out;
    for (const DatasetClip& c : load_dataset(manifest, manifest.root, filter)) out.push_back(c.row->path);
    return out;
  }
};

using Paths = std::vector<std::string>;

TEST(Dataset, SplitListDropsEmptyParts) {
  EXPECT_EQ(split_list("walk,run"), (Paths{"walk", "run"}));
  EXPECT_EQ(split_list(",a,,b,"), (Paths{"a", "b"}));
  EXPECT_EQ(split_list("one"), (Paths{"one"}));
  EXPECT_TRUE(split_list("").empty());
  EXPECT_TRUE(split_list(",,").empty());
}

TEST(Dataset, TrialIdIsSubjectUnderscoreTrial) {
  ManifestRow row;
  row.subject = "35";
  row.trial = "01";
  EXPECT_EQ(trial_id(row), "35_01");
}

TEST(Dataset, LoadsEveryAmcRowInManifestOrder) {
  const SmallDataset d;
  const std::vector<DatasetClip> clips = load_dataset(d.manifest, d.manifest.root, {});
  ASSERT_EQ(clips.size(), 3u);  // the ASF row is no clip
  EXPECT_EQ(clips[0].row, &d.manifest.rows[1]);
  EXPECT_EQ(clips[1].row, &d.manifest.rows[2]);
  EXPECT_EQ(clips[2].row, &d.manifest.rows[3]);
  EXPECT_EQ(clips[0].clip.frames(), 3);
  EXPECT_EQ(clips[1].clip.frames(), 4);
  EXPECT_EQ(clips[2].clip.frames(), 5);
  EXPECT_EQ(clips[0].clip.channels(), 10);
  EXPECT_FLOAT_EQ(clips[2].clip.at(4, 0), 5.0f);  // root tx of frame 5
  // The manifest's frame rate is the clip's.
  EXPECT_DOUBLE_EQ(clips[0].clip.fps(), 120.0);
  EXPECT_DOUBLE_EQ(clips[1].clip.fps(), 60.0);
  // One skeleton per ASF, shared by its clips.
  EXPECT_EQ(clips[0].clip.skeleton(), clips[1].clip.skeleton());
  EXPECT_NE(clips[0].clip.skeleton(), clips[2].clip.skeleton());
}

TEST(Dataset, Filters) {
  const SmallDataset d;
  DatasetFilter f;
  f.styles = {"walk"};
  EXPECT_EQ(d.paths(f), (Paths{"s1/s1_01.amc", "s2/s2_01.amc"}));
  f = {};
  f.styles = {"run", "walk"};
  EXPECT_EQ(d.paths(f).size(), 3u);
  f = {};
  f.subjects = {"s2"};
  EXPECT_EQ(d.paths(f), (Paths{"s2/s2_01.amc"}));
  f = {};
  f.exclude_subjects = {"s2"};
  EXPECT_EQ(d.paths(f), (Paths{"s1/s1_01.amc", "s1/s1_02.amc"}));
  f = {};
  f.trials = {"s1_02", "s2_01"};
  EXPECT_EQ(d.paths(f), (Paths{"s1/s1_02.amc", "s2/s2_01.amc"}));
  f = {};
  f.dataset = "hdm05";  // case-insensitive
  EXPECT_EQ(d.paths(f), (Paths{"s2/s2_01.amc"}));
  f = {};
  f.styles = {"walk"};
  f.subjects = {"s1"};
  f.dataset = "CMU";
  EXPECT_EQ(d.paths(f), (Paths{"s1/s1_01.amc"}));
  f = {};
  f.styles = {"dance"};
  EXPECT_TRUE(d.paths(f).empty());
}

TEST(Dataset, ErrorsNameTheFile) {
  SmallDataset d;
  d.manifest.rows[2].skeleton.clear();
  try {
    load_dataset(d.manifest, d.manifest.root, {});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "s1/s1_02.amc");
    EXPECT_EQ(e.reason(), "manifest row has no skeleton column");
  }
  DatasetFilter walk;
  walk.styles = {"walk"};
  EXPECT_EQ(load_dataset(d.manifest, d.manifest.root, walk).size(), 2u);  // the row filtered out is not read

  d.manifest.rows[2].skeleton = "s1/s1.asf";
  d.dir.write("s2/s2_01.amc", test::small_amc(2) + "3\nroot 1 2\n");
  try {
    load_dataset(d.manifest, d.manifest.root, {});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), d.manifest.root + "/s2/s2_01.amc");
    EXPECT_EQ(e.line(), 12) << e.what();
  }
}

TEST(Dataset, SharedDataTrialLoadsWithItsManifestFrames) {
  MOTIONGEN_REQUIRE_DATA();
  DatasetFilter f;
  f.trials = {"35_01"};
  f.dataset = "CMU";
  const auto clips = load_dataset(test::manifest(), test::data_dir(), f);
  ASSERT_EQ(clips.size(), 1u);
  EXPECT_EQ(clips[0].row->path, "cmu/35/35_01.amc");
  EXPECT_EQ(clips[0].clip.frames(), clips[0].row->frames.value_or(-1));
  EXPECT_EQ(clips[0].clip.channels(), 62);
  EXPECT_DOUBLE_EQ(clips[0].clip.fps(), 120.0);
}

}  // namespace
}  // namespace motiongen
