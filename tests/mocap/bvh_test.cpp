#include "motiongen/mocap/bvh.h"

#include <gtest/gtest.h>

#include "mocap/test_text.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/fk.h"

namespace motiongen {
namespace {

using test::BadInput;
using test::erased;
using test::inserted;
using test::join;
using test::Lines;
using test::with;

const Lines kBvh = {
    "HIERARCHY",                                                                 // 1
    "ROOT Hips",                                                                 // 2
    "{",                                                                         // 3
    "\tOFFSET 0 0 0",                                                            // 4
    "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation",  // 5
    "\tJOINT Chest",                                                             // 6
    "\t{",                                                                       // 7
    "\t\tOFFSET 0 5 0",                                                          // 8
    "\t\tCHANNELS 3 Zrotation Xrotation Yrotation",                              // 9
    "\t\tEnd Site",                                                              // 10
    "\t\t{",                                                                     // 11
    "\t\t\tOFFSET 0 3 0",                                                        // 12
    "\t\t}",                                                                     // 13
    "\t}",                                                                       // 14
    "}",                                                                         // 15
    "MOTION",                                                                    // 16
    "Frames: 2",                                                                 // 17
    "Frame Time: 0.0333333",                                                     // 18
    "0 1 2 3 4 5 6 7 8",                                                         // 19
    "0 1 2 3 4 5 6 7 9",                                                         // 20
};

TEST(Bvh, ParsesHierarchyChannelsAndMotion) {
  const Clip c = parse_bvh(join(kBvh));
  const Skeleton& sk = *c.skeleton();
  EXPECT_EQ(sk.convention(), Convention::bvh);
  ASSERT_EQ(sk.bone_count(), 2);
  EXPECT_EQ(sk.bone(1).name, "Chest");
  EXPECT_DOUBLE_EQ(sk.bone(1).offset.y, 5.0);
  ASSERT_TRUE(sk.bone(1).end_site.has_value());
  EXPECT_DOUBLE_EQ(sk.bone(1).end_site->y, 3.0);
  EXPECT_EQ(sk.channel_names()[3], "Hips.rz");
  EXPECT_EQ(sk.channel_names()[8], "Chest.ry");
  EXPECT_EQ(c.frames(), 2);
  EXPECT_DOUBLE_EQ(c.fps(), 30.0);  // 0.0333333 snaps to 30
  EXPECT_FLOAT_EQ(c.at(1, 8), 9.0f);
}

TEST(Bvh, OddFrameTimeKeepsItsExactRate) {
  const Clip c = parse_bvh(join(with(kBvh, 18, "Frame Time: 0.0125")));
  EXPECT_DOUBLE_EQ(c.fps(), 80.0);
  const Clip d = parse_bvh(join(with(kBvh, 18, "Frame Time: 0.03")));
  EXPECT_NEAR(d.fps(), 33.3333333, 1e-6);
}

TEST(Bvh, WriteReadRoundTrip) {
  const Clip a = parse_bvh(join(kBvh));
  const std::string text = write_bvh(a);
  const Clip b = parse_bvh(text);
  EXPECT_EQ(a.data(), b.data());
  EXPECT_EQ(a.channel_names(), b.channel_names());
  EXPECT_DOUBLE_EQ(a.fps(), b.fps());
  EXPECT_EQ(write_bvh(b), text);
}

TEST(Bvh, ChannelOrderDefinesRotationOrder) {
  // Chest rotates Z 90 then X 90 (Zrotation Xrotation: R = Rz * Rx).
  Lines l = with(kBvh, 19, "0 0 0 0 0 0 90 90 0");
  l = with(l, 17, "Frames: 1");
  l = erased(l, 20, 20);
  const JointPositions p = forward_kinematics(parse_bvh(join(l)));
  // End site (0,3,0) -> Rx(90): (0,0,3) -> Rz(90): (0,0,3); plus chest at (0,5,0).
  const Vec3 end = p.at(0, 2);
  EXPECT_NEAR(end.x, 0.0, 1e-9);
  EXPECT_NEAR(end.y, 5.0, 1e-9);
  EXPECT_NEAR(end.z, 3.0, 1e-9);
  // Swapping the order to Xrotation Zrotation gives R = Rx * Rz: (0,3,0) -> Rz: (-3,0,0) -> Rx: (-3,0,0).
  l = with(l, 9, "\t\tCHANNELS 3 Xrotation Zrotation Yrotation");
  const JointPositions q = forward_kinematics(parse_bvh(join(l)));
  EXPECT_NEAR(q.at(0, 2).x, -3.0, 1e-9);
  EXPECT_NEAR(q.at(0, 2).y, 5.0, 1e-9);
}

TEST(Bvh, PositionChannelsReplaceTheirOffsetAxes) {
  // As Blender writes non-root joints: 6 channels, the position channels give
  // the joint's location in its parent's frame (the OFFSET is the rest pose).
  Lines l = with(kBvh, 9, "\t\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation");
  l = with(with(l, 17, "Frames: 1"), 19, "1 2 3 0 0 0 0 7 0 0 0 0");
  l = erased(l, 20, 20);
  const JointPositions p = forward_kinematics(parse_bvh(join(l)));
  EXPECT_NEAR(p.at(0, 0).x, 1, 1e-12);  // root channels: absolute position
  EXPECT_NEAR(p.at(0, 0).z, 3, 1e-12);
  EXPECT_NEAR(p.at(0, 1).x, 1, 1e-12);  // chest at root + (0, 7, 0), not + (0, 12, 0)
  EXPECT_NEAR(p.at(0, 1).y, 9, 1e-12);
}

TEST(Bvh, JointNamesWithSpacesAndBracesOnTheSameLine) {
  const Clip c = parse_bvh(
      "HIERARCHY\nROOT Hips {\n OFFSET 0 0 0 CHANNELS 3 Zrotation Xrotation Yrotation\n JOINT Left Arm {\n"
      "  OFFSET 1 0 0\n  CHANNELS 1 Zrotation End Site { OFFSET 1 0 0 } } }\nMOTION\nFrames: 1\nFrame Time: 0.5\n1 2 3 "
      "90\n");
  EXPECT_EQ(c.skeleton()->bone(1).name, "Left Arm");
  EXPECT_EQ(c.channel_names()[3], "Left Arm.rz");
  EXPECT_DOUBLE_EQ(c.fps(), 2.0);
}

std::vector<BadInput> bad_bvh() {
  const Lines& b = kBvh;
  return {
      {"empty file", "", 0, "empty file"},
      {"binary NUL", join(with(b, 8, std::string("OFFSET 0\0 5 0", 13))), 8, "NUL"},
      {"binary garbage", "\x89PNG\r\n\x1a\n", 1, "expected 'HIERARCHY'"},
      {"missing HIERARCHY", join(with(b, 1, "HIERARCH")), 1, "expected 'HIERARCHY'"},
      {"missing ROOT", join(with(b, 2, "JOINT Hips")), 2, "expected 'ROOT'"},
      {"missing MOTION", join(erased(b, 16, 20)), 15, "no MOTION section"},
      {"too few values", join(with(b, 20, "0 1 2 3 4 5 6 7")), 20,
       "frame 2 has 8 values; the hierarchy has 9 channels"},
      {"too many values", join(with(b, 19, "0 1 2 3 4 5 6 7 8 9")), 19, "has 10 values"},
      {"fewer rows than Frames", join(with(b, 17, "Frames: 3")), 20, "'Frames: 3' but the file has 2"},
      {"more rows than Frames", join(with(b, 17, "Frames: 1")), 20, "more frame rows"},
      {"non-numeric value", join(with(b, 19, "0 1 2 3 x 5 6 7 8")), 19, "value 5: 'x' is not a number"},
      {"NaN value", join(with(b, 19, "0 1 2 3 nan 5 6 7 8")), 19, "not a finite number"},
      {"inf value", join(with(b, 19, "0 1 2 inf 4 5 6 7 8")), 19, "not a finite number"},
      {"zero Frame Time", join(with(b, 18, "Frame Time: 0")), 18, "Frame Time must be a positive"},
      {"bad Frame Time", join(with(b, 18, "Frame Time: fast")), 18, "Frame Time must be a positive"},
      {"bad Frames", join(with(b, 17, "Frames: -1")), 17, "non-negative integer"},
      {"missing Frame Time", join(erased(b, 18, 18)), 18, "expected 'Frame Time:'"},
      {"unknown channel", join(with(b, 9, "\t\tCHANNELS 3 Zrotation Wrotation Yrotation")), 9,
       "CHANNELS 3 lists 1 channel names"},
      {"CHANNELS count above names", join(with(b, 9, "\t\tCHANNELS 4 Zrotation Xrotation Yrotation")), 9,
       "CHANNELS 4 lists 3"},
      {"CHANNELS count below names", join(with(b, 9, "\t\tCHANNELS 2 Zrotation Xrotation Yrotation")), 9,
       "lists more channel names"},
      {"CHANNELS count too large", join(with(b, 5, "\tCHANNELS 7 Xposition")), 5, "CHANNELS count must be 0 to 6"},
      {"missing OFFSET", join(erased(b, 8, 8)), 6, "has no OFFSET"},
      {"unbalanced braces", join(erased(b, 14, 14)), 15, "unexpected end of the hierarchy"},
      {"duplicate joint", join(with(b, 6, "\tJOINT Hips")), 6, "duplicate bone name 'Hips'"},
      {"End Site with a joint", join(inserted(b, 13, "\t\t\tJOINT Hand")), 13, "End Site may only hold an OFFSET"},
      {"two End Sites", join(inserted(b, 14, "\t\tEnd Site { OFFSET 0 1 0 }")), 14, "two End Sites"},
      {"bad OFFSET", join(with(b, 8, "\t\tOFFSET 0 five 0")), 8, "OFFSET: 'five' is not a number"},
      {"second ROOT", join(inserted(b, 16, "ROOT Other")), 16, "second ROOT"},
      {"overlong line", join(with(b, 19, std::string(70000, '0'))), 19, "longer than"},
      {"unexpected keyword", join(inserted(b, 9, "\t\tSCALE 2")), 9, "unexpected 'SCALE'"},
  };
}

TEST(Bvh, MalformedInputGivesTheDocumentedErrorAndLine) {
  const auto cases = bad_bvh();
  EXPECT_GE(cases.size(), 20u);
  for (const BadInput& c : cases) {
    SCOPED_TRACE(c.name);
    try {
      parse_bvh(c.text);
      ADD_FAILURE() << "no error for: " << c.name;
    } catch (const Error& e) {
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_NE(e.reason().find(c.message), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace motiongen
