// A user's clip as a model sees it: manifests with BVH rows, rigs with
// position channels below the root, leading rest frames.
#include "motiongen/retarget/rig_clip.h"

#include <gtest/gtest.h>

#include "mocap/temp_dir.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/bvh.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/manifest.h"
#include "motiongen/mocap/motion_file.h"
#include "support/test_data.h"

namespace motiongen::retarget {
namespace {

TEST(RigClip, AManifestsBvhRowsAreCarriedOntoTheAmcRowsSkeleton) {
  MOTIONGEN_REQUIRE_DATA();
  test::TempDir dir;
  const std::string root = dir.path().string();
  // A CMU walk as the Xia rig's BVH, beside an AMC of the same style.
  const Clip walk = load_motion(test::data_path("cmu/35/35_02.amc"));
  const Clip xia_rest = load_bvh(test::data_path("third-party/xia-rest.bvh"));
  const Retargeter onto_xia(walk.skeleton(), xia_rest.skeleton(), *detect_map(*xia_rest.skeleton()));
  write_file_atomic(root + "/35_02_xia.bvh", write_bvh(onto_xia.to_rig(walk)));
  write_file_atomic(root + "/35.asf", read_file(test::data_path("cmu/35/35.asf")));
  write_file_atomic(root + "/35_01.amc", read_file(test::data_path("cmu/35/35_01.amc")));
  write_file_atomic(root + "/MANIFEST.tsv",
                    "path\tdataset\tsubject\ttrial\tstyle\tskeleton\tframes\tfps\n"
                    "35.asf\tCMU\t35\t\tskeleton (ASF)\t\t\t\n"
                    "35_01.amc\tCMU\t35\t01\twalk\t35.asf\t358\t120\n"
                    "35_02_xia.bvh\tCMU\t35\t02\twalk\t\t\t\n");
  const Manifest m = load_manifest(root + "/MANIFEST.tsv");
  DatasetFilter f;
  f.styles = {"walk"};
  EXPECT_EQ(load_dataset(m, root, f).size(), 1u);  // AMC rows only, unless asked
  f.with_bvh = true;
  std::vector<DatasetClip> clips = load_dataset(m, root, f);
  ASSERT_EQ(clips.size(), 2u);
  EXPECT_EQ(clips[1].clip.skeleton()->convention(), Convention::bvh);
  onto_model(clips);
  EXPECT_EQ(clips[1].clip.skeleton(), clips[0].clip.skeleton());
  ASSERT_EQ(clips[1].clip.frames(), walk.frames());
  double worst = 0;
  for (int f2 = 0; f2 < walk.frames(); ++f2)
    for (int c = 0; c < walk.channels(); ++c)
      if (walk.channel_names()[static_cast<std::size_t>(c)].rfind("root.t", 0) != 0)
        worst = std::max(worst, static_cast<double>(std::abs(clips[1].clip.at(f2, c) - walk.at(f2, c))));
  EXPECT_LT(worst, 0.01);  // degrees: the same skeleton (35.asf) there and back
}

TEST(RigClip, PositionChannelsBelowTheRootAreIgnoredWithANote) {
  MOTIONGEN_REQUIRE_DATA();
  std::string text = read_file(test::data_path("third-party/xia-rest.bvh"));
  // LHipJoint gets position channels too (every value of the file is zero).
  const std::size_t at = text.find("JOINT LHipJoint");
  ASSERT_NE(at, std::string::npos);
  const std::size_t ch = text.find("CHANNELS 3", at);
  text.replace(ch, 10, "CHANNELS 6 Xposition Yposition Zposition");
  const std::size_t eol = text.find('\n', text.find("Frame Time:"));
  text.insert(text.find('\n', eol + 1), " 0 0 0");  // three more values on the one frame
  const Clip rig = parse_bvh(text);
  const auto model = load_asf(test::data_path("cmu/35/35.asf"));
  const RigClip in = for_model(rig, "odd.bvh", model);
  ASSERT_TRUE(in.retargeter);
  bool noted = false;
  for (const std::string& n : in.notes) noted = noted || n.find("'LHipJoint' are ignored") != std::string::npos;
  EXPECT_TRUE(noted);
  EXPECT_EQ(in.model.skeleton(), model);
}

TEST(RigClip, ALeadingTPoseFrameIsDroppedWithANote) {
  MOTIONGEN_REQUIRE_DATA();
  const Clip walk = load_bvh(test::data_path("third-party/xia-neutral_01_000.bvh"));
  std::vector<float> tpose(static_cast<std::size_t>(walk.channels()), 0.0f);
  tpose[1] = 17;
  const Clip with = concat_frames(Clip(walk.skeleton(), walk.channel_names(), walk.fps(), tpose), walk);
  const RigClip in = for_model(with, "t.bvh", load_asf(test::data_path("cmu/35/35.asf")));
  EXPECT_EQ(in.frames_read, walk.frames() + 1);
  EXPECT_EQ(in.frames_dropped, 1);
  EXPECT_EQ(in.rig.frames(), walk.frames());
  EXPECT_EQ(in.model.frames(), walk.frames());
  ASSERT_FALSE(in.notes.empty());
  RigOptions keep;
  keep.drop_rest_frame = false;
  EXPECT_EQ(for_model(with, "t.bvh", load_asf(test::data_path("cmu/35/35.asf")), keep).frames_dropped, 0);
}

TEST(RigClip, ARigWithoutAModelSkeletonNamesAsf) {
  MOTIONGEN_REQUIRE_DATA();
  const Clip walk = load_bvh(test::data_path("third-party/xia-neutral_01_000.bvh"));
  try {
    for_model(walk, "w.bvh", nullptr);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "w.bvh");
    EXPECT_NE(std::string(e.what()).find("--asf"), std::string::npos);
  }
}

}  // namespace
}  // namespace motiongen::retarget
