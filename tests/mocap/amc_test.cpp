#include "motiongen/mocap/amc.h"

#include <gtest/gtest.h>

#include "mocap/test_text.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/error.h"

namespace motiongen {
namespace {

using test::BadInput;
using test::erased;
using test::inserted;
using test::join;
using test::Lines;
using test::with;

const char* kAsf = R"(:version 1.10
:name test
:units
  mass 1.0
  length 1
  angle deg
:root
   order TX TY TZ RX RY RZ
   axis XYZ
   position 0 0 0
   orientation 0 0 0
:bonedata
  begin
     id 1
     name hip
     direction 1 0 0
     length 1
     axis 0 0 0 XYZ
  end
  begin
     id 2
     name femur
     direction 0 -1 0
     length 2
     axis 0 0 20 XYZ
     dof rx ry rz
  end
  begin
     id 3
     name tibia
     direction 0 -1 0
     length 3
     axis 0 0 0 XYZ
     dof rx
  end
:hierarchy
  begin
    root hip
    hip femur
    femur tibia
  end
)";

const Lines kAmc = {
    "#!OML:ASF test.asf",  // 1
    ":FULLY-SPECIFIED",    // 2
    ":DEGREES",            // 3
    "1",                   // 4
    "root 0 1 2 3 4 5",    // 5
    "femur 10 20 30",      // 6
    "tibia 40",            // 7
    "2",                   // 8
    "root 0.5 1 2 3 4 5",  // 9
    "tibia 41",            // 10
    "femur 11 21 31",      // 11
};

std::shared_ptr<const Skeleton> skeleton() {
  static const auto sk = parse_asf(kAsf);
  return sk;
}

TEST(Amc, ParsesFramesWithBonesInAnyOrder) {
  const Clip c = parse_amc(join(kAmc), skeleton());
  ASSERT_EQ(c.frames(), 2);
  ASSERT_EQ(c.channels(), 10);
  EXPECT_DOUBLE_EQ(c.fps(), 120.0);
  EXPECT_FLOAT_EQ(c.at(0, c.find_channel("femur.ry")), 20.0f);
  EXPECT_FLOAT_EQ(c.at(1, c.find_channel("femur.rz")), 31.0f);
  EXPECT_FLOAT_EQ(c.at(1, c.find_channel("tibia.rx")), 41.0f);
  EXPECT_FLOAT_EQ(c.at(1, c.find_channel("root.tx")), 0.5f);
}

TEST(Amc, DofOrderComesFromTheAsf) {
  std::string asf = kAsf;
  asf.replace(asf.find("dof rx ry rz"), 12, "dof rz rx ry");
  const Clip c = parse_amc(join(kAmc), parse_asf(asf));
  EXPECT_FLOAT_EQ(c.at(0, c.find_channel("femur.rz")), 10.0f);
  EXPECT_FLOAT_EQ(c.at(0, c.find_channel("femur.rx")), 20.0f);
  EXPECT_FLOAT_EQ(c.at(0, c.find_channel("femur.ry")), 30.0f);
}

TEST(Amc, MixedLineEndingsLatin1HeaderAndComments) {
  std::string text = "#!OML:ASF X:\\f\xfcr Bonn\\a.ASF\r\n";
  int n = 0;
  for (const std::string& l : kAmc) text += l + ((++n % 3) ? "\r\n" : "\n");
  text += "# trailing comment\n";
  const Clip c = parse_amc(text, skeleton());
  EXPECT_EQ(c.frames(), 2);
}

TEST(Amc, RadiansHeaderAndFpsComment) {
  const Clip c = parse_amc(join(inserted(with(kAmc, 3, ":RADIANS"), 2, "# fps 30")), skeleton());
  EXPECT_EQ(c.angle_unit(), AngleUnit::radians);
  EXPECT_DOUBLE_EQ(c.fps(), 30.0);
  EXPECT_DOUBLE_EQ(parse_amc(join(kAmc), skeleton(), 60.0).fps(), 60.0);
}

TEST(Amc, WriteReadRoundTripKeepsValuesAndRate) {
  const Clip a = parse_amc(join(kAmc), skeleton(), 24.0);
  const Clip b = parse_amc(write_amc(a), skeleton());
  EXPECT_EQ(a.data(), b.data());
  EXPECT_DOUBLE_EQ(b.fps(), 24.0);
}

std::vector<BadInput> bad_amc() {
  const Lines& b = kAmc;
  return {
      {"empty file", "", 0, "empty file"},
      {"only blank lines", "\n \r\n\t\n", 0, "empty file"},
      {"binary NUL", join(with(b, 6, std::string("femur 1\0 2 3", 12))), 6, "NUL"},
      {"binary garbage", "\x89PNG\r\n\x1a\n", 1, "before the first frame number"},
      {"truncated frame", join(erased(b, 10, 11)), 8, "frame 2 is incomplete: no line for bone 'femur'"},
      {"truncated line", join(with(b, 11, "femur 11 21")), 11, "needs 3 values, found 2"},
      {"unknown bone", join(with(b, 6, "fmur 10 20 30")), 6, "unknown bone 'fmur'"},
      {"too few values", join(with(b, 7, "tibia")), 7, "needs 1 value, found 0"},
      {"too many values", join(with(b, 5, "root 0 1 2 3 4 5 6")), 5, "needs 6 values, found 7"},
      {"non-numeric", join(with(b, 6, "femur 10 abc 30")), 6, "value 2: 'abc' is not a number"},
      {"NaN", join(with(b, 6, "femur nan 20 30")), 6, "not a finite number"},
      {"inf", join(with(b, 6, "femur 10 -inf 30")), 6, "not a finite number"},
      {"out of range", join(with(b, 6, "femur 1e999 20 30")), 6, "out of range"},
      {"frame skipped", join(with(b, 8, "3")), 8, "frame number 3 out of order: expected 2"},
      {"frame repeated", join(with(b, 8, "1")), 8, "out of order"},
      {"non-integer frame number", join(with(b, 8, "2.5")), 8, "not an integer"},
      {"negative first frame", join(with(b, 4, "-1")), 4, "negative frame number"},
      {"bone twice in a frame", join(inserted(b, 8, "femur 1 2 3")), 8, "appears twice in frame 1"},
      {"data before first frame", join(erased(b, 4, 4)), 4, "before the first frame number"},
      {"unknown keyword", join(with(b, 2, ":FULLY-SPECIFIED-ISH")), 2, "unknown AMC keyword"},
      {"no frames", join(erased(b, 4, 11)), 3, "no frames"},
      {"overlong line", join(with(b, 6, "femur " + std::string(70000, '1'))), 6, "longer than"},
      {"values for a bone without DOF", join(inserted(b, 8, "hip 1")), 8, "'hip' needs 0 values, found 1"},
      {"bad fps comment", join(inserted(b, 2, "# fps fast")), 2, "positive number"},
      {"missing bone at end of file", join(erased(b, 11, 11)), 8, "the file ends at line 10"},
  };
}

TEST(Amc, MalformedInputGivesTheDocumentedErrorAndLine) {
  const auto cases = bad_amc();
  EXPECT_GE(cases.size(), 20u);
  for (const BadInput& c : cases) {
    SCOPED_TRACE(c.name);
    try {
      parse_amc(c.text, skeleton());
      ADD_FAILURE() << "no error for: " << c.name;
    } catch (const Error& e) {
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_NE(e.reason().find(c.message), std::string::npos) << e.what();
    }
  }
}

TEST(Amc, LoadAttachesTheFileName) {
  try {
    load_amc("/nonexistent/x.amc", skeleton());
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "/nonexistent/x.amc");
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace motiongen
