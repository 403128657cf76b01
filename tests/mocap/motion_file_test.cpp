#include "motiongen/mocap/motion_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "mocap/small_files.h"
#include "mocap/temp_dir.h"
#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/error.h"
#include "support/test_data.h"

namespace motiongen {
namespace {

namespace fs = std::filesystem;

std::string normal(const std::string& p) { return fs::path(p).lexically_normal().string(); }

const char* kBvh = R"(HIERARCHY
ROOT Hips
{
	OFFSET 0 0 0
	CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
	End Site
	{
		OFFSET 0 -4 0
	}
}
MOTION
Frames: 2
Frame Time: 0.04
1 2 3 0 0 0
4 5 6 0 0 0
)";

TEST(MotionFile, AsfBesideTheAmcByNameThenBySubject) {
  const test::TempDir dir;
  dir.write("35_01.amc", "");
  dir.write("35.asf", "");
  EXPECT_EQ(find_asf_for(dir / "35_01.amc"), dir / "35.asf");
  dir.write("35_01.asf", "");  // the AMC's own name comes first
  EXPECT_EQ(find_asf_for(dir / "35_01.amc"), dir / "35_01.asf");
  // HDM05 names: the subject is the name up to its second '_'.
  dir.write("HDM_bd_walk_001.amc", "");
  dir.write("HDM_bd.asf", "");
  EXPECT_EQ(find_asf_for(dir / "HDM_bd_walk_001.amc"), dir / "HDM_bd.asf");
}

TEST(MotionFile, AsfFromAManifestInAParentFolder) {
  const test::TempDir dir;
  dir.write("MANIFEST.tsv", "path\tskeleton\nsub/deep/09_01.amc\tother/35.asf\nsub/deep/09_02.amc\t\n");
  dir.write("sub/deep/09_01.amc", "");
  dir.write("sub/deep/09_02.amc", "");
  EXPECT_EQ(normal(find_asf_for(dir / "sub/deep/09_01.amc")), normal(dir / "other/35.asf"));
  // A manifest that lists the AMC without a skeleton ends the search.
  try {
    find_asf_for(dir / "sub/deep/09_02.amc");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), dir / "sub/deep/09_02.amc");
    EXPECT_NE(e.reason().find(normal(dir / "MANIFEST.tsv") + " (no skeleton listed)"), std::string::npos) << e.what();
  }
}

TEST(MotionFile, NoAsfFoundListsWhatWasTried) {
  const test::TempDir dir;
  const std::string amc = dir.write("a_b_c.amc", "");
  try {
    find_asf_for(amc);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), amc);
    EXPECT_EQ(e.reason(), "no skeleton (ASF) found for this AMC; pass --asf PATH (looked for " + (dir / "a_b_c.asf") +
                              ", " + (dir / "a.asf") + ", " + (dir / "a_b.asf") + ")");
  }
}

TEST(MotionFile, LoadsAnAmcWithItsAsf) {
  const test::TempDir dir;
  dir.write("s1.asf", test::small_asf());
  dir.write("other.asf", test::small_asf());
  const std::string amc = dir.write("s1_01.amc", test::small_amc(4));
  std::string used;
  const Clip found = load_motion(amc, {}, &used);
  EXPECT_EQ(used, dir / "s1.asf");
  EXPECT_EQ(found.frames(), 4);
  EXPECT_EQ(found.channels(), 10);
  EXPECT_DOUBLE_EQ(found.fps(), kDefaultAmcFps);
  EXPECT_FLOAT_EQ(found.at(3, 0), 4.0f);
  LoadOptions options;
  options.asf = dir / "other.asf";
  options.fps = 30;
  const Clip given = load_motion(amc, options, &used);
  EXPECT_EQ(used, dir / "other.asf");
  EXPECT_DOUBLE_EQ(given.fps(), 30.0);
  EXPECT_TRUE(given.data() == found.data());
  // The extension is matched in any case.
  dir.write("s1_02.AMC", test::small_amc(2));
  EXPECT_EQ(load_motion(dir / "s1_02.AMC").frames(), 2);
}

TEST(MotionFile, LoadsBvhAndAsfAlone) {
  const test::TempDir dir;
  const Clip bvh = load_motion(dir.write("walk.bvh", kBvh));
  EXPECT_EQ(bvh.skeleton()->convention(), Convention::bvh);
  EXPECT_EQ(bvh.frames(), 2);
  EXPECT_DOUBLE_EQ(bvh.fps(), 25.0);
  EXPECT_FLOAT_EQ(bvh.at(1, 2), 6.0f);
  // An ASF is a clip of zero frames with every channel of the skeleton.
  const std::string asf = dir.write("s1.asf", test::small_asf());
  const Clip rest = load_motion(asf);
  EXPECT_EQ(rest.frames(), 0);
  EXPECT_EQ(rest.channel_names(), rest.skeleton()->channel_names());
  EXPECT_TRUE(rest.has_full_layout());
  EXPECT_DOUBLE_EQ(rest.fps(), kDefaultAmcFps);
  LoadOptions at60;
  at60.fps = 60;
  EXPECT_DOUBLE_EQ(load_motion(asf, at60).fps(), 60.0);
}

TEST(MotionFile, ErrorsNameTheFileAtFault) {
  const test::TempDir dir;
  auto error_of = [](const std::string& path) -> Error {
    try {
      load_motion(path);
    } catch (const Error& e) {
      return e;
    }
    ADD_FAILURE() << "no error for " << path;
    return Error("none");
  };
  // A missing AMC is reported before its missing ASF.
  const Error missing = error_of(dir / "x_01.amc");
  EXPECT_EQ(missing.file(), dir / "x_01.amc");
  EXPECT_EQ(missing.reason(), "cannot open: No such file or directory");
  // A bad AMC: the AMC and its line.
  dir.write("s1.asf", test::small_asf());
  const Error amc = error_of(dir.write("s1_01.amc", test::small_amc(1) + "2\nroot 0 0 0 0 0 0\nthigh 1 2\n"));
  EXPECT_EQ(amc.file(), dir / "s1_01.amc");
  EXPECT_EQ(amc.line(), 9) << amc.what();
  // A bad ASF: the ASF and its line.
  dir.write("s2.asf",
            std::string(test::small_asf()).replace(std::string(test::small_asf()).find("dof rx\n"), 7, "dof rq\n"));
  const Error asf = error_of(dir.write("s2_01.amc", test::small_amc(1)));
  EXPECT_EQ(asf.file(), dir / "s2.asf");
  EXPECT_EQ(asf.line(), 27) << asf.what();
  EXPECT_NE(asf.reason().find("unknown DOF 'rq'"), std::string::npos);
  const Error type = error_of(dir.write("notes.txt", "hello"));
  EXPECT_EQ(type.file(), dir / "notes.txt");
  EXPECT_EQ(type.reason(), "unknown file type '.txt' (expected .amc, .bvh or .asf)");
}

TEST(MotionFile, SharedAmcWithoutItsOwnAsfFindsTheManifestSkeleton) {
  MOTIONGEN_REQUIRE_DATA();
  // Subject 09 has no 09.asf; the manifest names the ASF to use.
  const ManifestRow* row = test::manifest().find("cmu/09/09_01.amc");
  ASSERT_NE(row, nullptr);
  ASSERT_FALSE(row->skeleton.empty());
  EXPECT_EQ(std::filesystem::path(find_asf_for(test::data_path(row->path))).lexically_normal(),
            std::filesystem::path(test::data_path(row->skeleton)).lexically_normal());
}

TEST(MotionFile, SharedAmcLoadsWithTheAsfBesideIt) {
  MOTIONGEN_REQUIRE_DATA();
  std::string used;
  const Clip clip = load_motion(test::data_path("cmu/35/35_01.amc"), {}, &used);
  EXPECT_EQ(used, test::data_path("cmu/35/35.asf"));
  EXPECT_EQ(clip.frames(), test::manifest().find("cmu/35/35_01.amc")->frames.value_or(-1));
  EXPECT_EQ(clip.channels(), 62);
}

}  // namespace
}  // namespace motiongen
