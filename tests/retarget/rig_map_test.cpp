// Built-in skeleton maps, their detection from joint names, and map files.
#include "motiongen/retarget/rig_map.h"

#include <gtest/gtest.h>

#include "motiongen/mocap/bvh.h"
#include "motiongen/mocap/error.h"
#include "retarget/test_rigs.h"
#include "support/test_data.h"

namespace motiongen::retarget {
namespace {

TEST(RigMap, DetectsTheCmuBvhNamingOfTheXiaRig) {
  MOTIONGEN_REQUIRE_DATA();
  const Clip rest = load_bvh(test::data_path("third-party/xia-rest.bvh"));
  const std::optional<RigMap> m = detect_map(*rest.skeleton());
  ASSERT_TRUE(m);
  EXPECT_EQ(m->name, "cmu-bvh");
  EXPECT_EQ(m->entries.size(), 31u);  // one joint per CMU ASF bone
  EXPECT_EQ(*m->joint_for("thorax"), "Spine1");
  EXPECT_EQ(*m->joint_for("rthumb"), "RThumb");
}

TEST(RigMap, DetectsThePymoRig) {
  MOTIONGEN_REQUIRE_DATA();
  const Clip clip = load_bvh(test::data_path("third-party/pymo-AV_8Walk_Meredith_HVHA_Rep1.bvh"));
  const std::optional<RigMap> m = detect_map(*clip.skeleton());
  ASSERT_TRUE(m);
  EXPECT_EQ(m->name, "pymo-23");
  EXPECT_EQ(m->joint_for("lowerneck"), nullptr);  // one joint for the whole neck and head
  EXPECT_EQ(*m->joint_for("head"), "Head");
}

TEST(RigMap, DetectsMixamoWithAndWithoutItsPrefix) {
  for (const std::string prefix : {"mixamorig:", "", "mixamorig1:"}) {
    const Clip clip = parse_bvh(test_rigs::mixamo_bvh(prefix, 2));
    const std::optional<RigMap> m = detect_map(*clip.skeleton());
    ASSERT_TRUE(m) << prefix;
    EXPECT_EQ(m->name, "mixamo");
    EXPECT_EQ(*m->joint_for("lfemur"), prefix + "LeftUpLeg");
    EXPECT_EQ(*m->joint_for("thorax"), prefix + "Spine2");
    EXPECT_EQ(*m->joint_for("lwrist"), prefix + "LeftHand");  // twist and bend share the hand joint
    EXPECT_EQ(*m->joint_for("lhand"), prefix + "LeftHand");
    EXPECT_EQ(m->joint_for("upperneck"), nullptr);
  }
}

TEST(RigMap, ARigNoMapFitsIsAnErrorNamingTheMissingJoints) {
  const std::string text = R"(HIERARCHY
ROOT Pelvis
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT LeftThigh
  {
    OFFSET 1 -1 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 -4 0
    }
  }
}
MOTION
Frames: 1
Frame Time: 0.01
0 0 0 0 0 0 0 0 0
)";
  const Clip clip = parse_bvh(text);
  EXPECT_FALSE(detect_map(*clip.skeleton()));
  try {
    detect_map_or_throw(*clip.skeleton(), "odd.bvh");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("odd.bvh: no built-in skeleton map fits", 0), 0u) << what;
    EXPECT_NE(what.find("'Hips'"), std::string::npos) << what;
    EXPECT_NE(what.find("--map FILE"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
}

TEST(RigMap, MapFilesParseWithCommentsAndReportFileAndLine) {
  const Clip clip = parse_bvh(test_rigs::mixamo_bvh("", 2));
  const RigMap m = parse_map("# my rig\nroot Hips  # the pelvis\n\nlfemur\tLeftUpLeg\n", "my.map", *clip.skeleton());
  ASSERT_EQ(m.entries.size(), 2u);
  EXPECT_EQ(m.entries[1].bone, "lfemur");
  EXPECT_EQ(m.entries[1].line, 4);
  const auto error_of = [&](const std::string& text) {
    try {
      parse_map(text, "my.map", *clip.skeleton());
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of("root Hips\nlfemur LeftThigh\n"),
            "my.map:2: the rig has no joint 'LeftThigh' (for the model bone 'lfemur')");
  EXPECT_EQ(error_of("root Hips extra\n"), "my.map:1: expected 'MODEL_BONE RIG_JOINT' (two names), found 3 fields");
  EXPECT_EQ(error_of("root Hips\nroot Spine\n"), "my.map:2: the model bone 'root' is mapped twice");
  EXPECT_EQ(error_of("# nothing\n"), "my.map: the map names no bones");
}

TEST(RigMap, MapTextParsesBackToTheSameMap) {
  const Clip clip = parse_bvh(test_rigs::mixamo_bvh("mixamorig:", 2));
  const RigMap m = *detect_map(*clip.skeleton());
  const RigMap back = parse_map(map_text(m), "m.map", *clip.skeleton());
  ASSERT_EQ(back.entries.size(), m.entries.size());
  for (std::size_t i = 0; i < m.entries.size(); ++i) {
    EXPECT_EQ(back.entries[i].bone, m.entries[i].bone);
    EXPECT_EQ(back.entries[i].joint, m.entries[i].joint);
  }
}

}  // namespace
}  // namespace motiongen::retarget

namespace motiongen::retarget {
namespace {

TEST(RigMap, AMixamoRigUnderAnotherRootJointAndInOtherCaseIsDetected) {
  // An exporter's extra root above the hips, and lower-case names.
  std::string text = test_rigs::with_extra_root(test_rigs::mixamo_bvh("mixamorig:", 1));
  for (const std::string joint : {"LeftUpLeg", "RightForeArm"}) {
    const std::size_t at = text.find("mixamorig:" + joint);
    for (std::size_t i = 0; i < joint.size(); ++i)
      text[at + 10 + i] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[at + 10 + i])));
  }
  const Clip clip = parse_bvh(text);
  ASSERT_EQ(clip.skeleton()->bone(0).name, "Armature");
  const std::optional<RigMap> m = detect_map(*clip.skeleton());
  ASSERT_TRUE(m);
  EXPECT_EQ(m->name, "mixamo");
  EXPECT_EQ(*m->joint_for("root"), "mixamorig:Hips");
  EXPECT_EQ(*m->joint_for("lfemur"), "mixamorig:leftupleg");
}

}  // namespace
}  // namespace motiongen::retarget

namespace motiongen::retarget {
namespace {

TEST(RigMap, AMapFileFindsJointsWithoutCaseOrPrefix) {
  const Clip clip = parse_bvh(test_rigs::mixamo_bvh("mixamorig:", 1));
  const RigMap m = parse_map("root hips\nlfemur LeftUpLeg\n", "m.map", *clip.skeleton());
  EXPECT_EQ(m.entries[0].joint, "mixamorig:Hips");
  EXPECT_EQ(m.entries[1].joint, "mixamorig:LeftUpLeg");
  // The printed built-in map works on a prefixed rig as it is.
  const RigMap printed = parse_map(map_text(builtin_maps()[1]), "mixamo.map", *clip.skeleton());
  EXPECT_EQ(builtin_maps()[1].name, "mixamo");
  EXPECT_EQ(printed.entries.size(), builtin_maps()[1].entries.size());
}

}  // namespace
}  // namespace motiongen::retarget
