#include "motiongen/mocap/asf.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mocap/test_text.h"
#include "motiongen/mocap/error.h"

namespace motiongen {
namespace {

using test::BadInput;
using test::erased;
using test::inserted;
using test::join;
using test::Lines;
using test::with;

const Lines kAsf = {
    "# test skeleton",                     // 1
    ":version 1.10",                       // 2
    ":name test",                          // 3
    ":units",                              // 4
    "  mass 1.0",                          // 5
    "  length 0.45",                       // 6
    "  angle deg",                         // 7
    ":documentation",                      // 8
    "  three bones",                       // 9
    ":root",                               // 10
    "   order TX TY TZ RX RY RZ",          // 11
    "   axis XYZ",                         // 12
    "   position 0 0 0",                   // 13
    "   orientation 0 0 0",                // 14
    ":bonedata",                           // 15
    "  begin",                             // 16
    "     id 1",                           // 17
    "     name hip",                       // 18
    "     direction 1 0 0",                // 19
    "     length 1.5",                     // 20
    "     axis 0 0 0  XYZ",                // 21
    "  end",                               // 22
    "  begin",                             // 23
    "     id 2",                           // 24
    "     name femur",                     // 25
    "     direction 0.34202 -0.939693 0",  // 26
    "     length 7.41",                    // 27
    "     axis 0 0 20  XYZ",               // 28
    "    dof rx ry rz",                    // 29
    "    limits (-160.0 20.0)",            // 30
    "           (-70.0 70.0)",             // 31
    "           (-60.0 70.0)",             // 32
    "  end",                               // 33
    "  begin",                             // 34
    "     id 3",                           // 35
    "     name tibia",                     // 36
    "     direction 0 -1 0",               // 37
    "     length 7.9",                     // 38
    "     axis 0 0 20 XYZ",                // 39
    "    dof rx",                          // 40
    "    limits (-10.0 170.0)",            // 41
    "  end",                               // 42
    ":hierarchy",                          // 43
    "  begin",                             // 44
    "    root hip",                        // 45
    "    hip femur",                       // 46
    "    femur tibia",                     // 47
    "  end",                               // 48
};

TEST(Asf, ParsesTheBaseSkeleton) {
  const auto sk = parse_asf(join(kAsf));
  ASSERT_EQ(sk->bone_count(), 4);
  EXPECT_EQ(sk->bone(0).name, "root");
  EXPECT_EQ(sk->bone(1).name, "hip");
  EXPECT_EQ(sk->bone(3).name, "tibia");
  EXPECT_EQ(sk->bone(3).parent, 2);
  EXPECT_EQ(sk->channel_count(), 10);
  EXPECT_EQ(sk->channel_names()[6], "femur.rx");
  EXPECT_DOUBLE_EQ(sk->units().length, 0.45);
  EXPECT_EQ(sk->bone(2).limits.size(), 3u);
  EXPECT_DOUBLE_EQ(sk->bone(2).limits[0].min, -160.0);
  EXPECT_DOUBLE_EQ(sk->bone(2).axis_degrees.z, 20.0);
  EXPECT_NEAR(norm(sk->bone(2).direction), 1.0, 1e-12);
  EXPECT_EQ(sk->documentation(), "three bones");
}

TEST(Asf, AcceptsCrlfAndMixedEndingsAndLatin1Comments) {
  std::string crlf;
  int n = 0;
  for (const std::string& l : kAsf) crlf += l + ((++n % 2) ? "\r\n" : "\n");
  crlf = "# caf\xfc\r\n" + crlf;
  const auto sk = parse_asf(crlf);
  EXPECT_EQ(sk->bone_count(), 4);
  EXPECT_EQ(sk->bone(1).name, "hip");
}

TEST(Asf, BonesInAnyFileOrderAreParentSorted) {
  // tibia defined before its parent femur in :bonedata.
  Lines l = kAsf;
  Lines tibia(l.begin() + 33, l.begin() + 42);  // lines 34..42
  l.erase(l.begin() + 33, l.begin() + 42);
  l.insert(l.begin() + 15, tibia.begin(), tibia.end());
  const auto sk = parse_asf(join(l));
  EXPECT_EQ(sk->bone(2).name, "femur");
  EXPECT_EQ(sk->bone(3).name, "tibia");
  EXPECT_EQ(sk->bone(3).parent, 2);
}

TEST(Asf, WriteReadRoundTrip) {
  const auto a = parse_asf(join(kAsf));
  const auto b = parse_asf(write_asf(*a));
  ASSERT_EQ(a->bone_count(), b->bone_count());
  for (int i = 0; i < a->bone_count(); ++i) {
    EXPECT_EQ(a->bone(i).name, b->bone(i).name);
    EXPECT_EQ(a->bone(i).parent, b->bone(i).parent);
    EXPECT_EQ(a->bone(i).dofs, b->bone(i).dofs);
    EXPECT_DOUBLE_EQ(a->bone(i).length, b->bone(i).length);
    for (int k = 0; k < 3; ++k) {
      EXPECT_DOUBLE_EQ(a->bone(i).direction[k], b->bone(i).direction[k]);
      EXPECT_DOUBLE_EQ(a->bone(i).axis_degrees[k], b->bone(i).axis_degrees[k]);
    }
    ASSERT_EQ(a->bone(i).limits.size(), b->bone(i).limits.size());
  }
  EXPECT_EQ(a->channel_names(), b->channel_names());
}

TEST(Asf, RadiansUnitConvertsAxisToDegrees) {
  const auto sk = parse_asf(join(with(with(kAsf, 7, "  angle rad"), 28, "     axis 0 0 0.5 XYZ")));
  EXPECT_EQ(sk->units().angle, AngleUnit::radians);
  EXPECT_NEAR(sk->bone(2).axis_degrees.z, 28.6478897565, 1e-9);
}

TEST(Asf, InfiniteLimitsAreAccepted) {
  const auto sk = parse_asf(join(with(kAsf, 41, "    limits (-inf inf)")));
  EXPECT_TRUE(std::isinf(sk->bone(3).limits[0].max));
}

std::vector<BadInput> bad_asf() {
  const Lines& b = kAsf;
  return {
      {"empty file", "", 0, "empty file"},
      {"only comments", "# nothing\n\n", 0, "empty file"},
      {"binary NUL", join(with(b, 5, std::string("  mass \0\x01", 9))), 5, "NUL"},
      {"binary garbage", "\x89PNG\r\n\x1a\n\xff\xfe", 1, "expected an ASF section"},
      {"text before sections", join(inserted(b, 1, "hello")), 1, "expected an ASF section"},
      {"missing :root", join(erased(b, 10, 14)), 0, "missing :root"},
      {"missing :bonedata", join(erased(b, 15, 42)), 0, "missing :bonedata"},
      {"missing :hierarchy", join(erased(b, 43, 48)), 0, "missing :hierarchy"},
      {"duplicate bone", join(with(b, 36, "     name femur")), 34, "duplicate bone name 'femur'"},
      {"parent cycle", join(with(with(b, 46, "    tibia femur"), 47, "    femur tibia")), 46, "parent cycle"},
      {"unknown bone in hierarchy", join(with(b, 47, "    femur fibula")), 47, "unknown bone 'fibula'"},
      {"two parents", join(inserted(b, 48, "    hip tibia")), 48, "two parents"},
      {"root as a child", join(with(b, 47, "    femur root")), 47, "root cannot be a child"},
      {"not connected", join(erased(b, 47, 47)), 34, "not connected to the root"},
      {"unknown DOF", join(with(b, 29, "    dof rx rq rz")), 29, "unknown DOF 'rq'"},
      {"duplicate DOF", join(with(b, 29, "    dof rx rx rz")), 29, "listed twice"},
      {"limits count", join(erased(b, 32, 32)), 30, "2 limits for 3 DOF"},
      {"limits unclosed", join(with(b, 41, "    limits (-10.0 170.0")), 41, "without ')'"},
      {"non-numeric direction", join(with(b, 26, "     direction 0.34 x 0")), 26, "'x' is not a number"},
      {"direction too short", join(with(b, 26, "     direction 0.34 1")), 26, "direction needs 3 numbers"},
      {"NaN length", join(with(b, 27, "     length nan")), 27, "not a finite number"},
      {"inf direction", join(with(b, 37, "     direction 0 -inf 0")), 37, "not a finite number"},
      {"negative length", join(with(b, 38, "     length -2")), 34, "negative length"},
      {"bad axis order", join(with(b, 39, "     axis 0 0 20 XXY")), 34, "not a permutation of XYZ"},
      {"missing end", join(erased(b, 33, 33)), 33, "'begin' inside a bone"},
      {"begin without end at EOF", join(erased(b, 42, 48)), 34, "'begin' without 'end'"},
      {"unknown section", join(inserted(b, 43, ":colours")), 43, "unknown ASF section"},
      {"unknown bone field", join(inserted(b, 38, "     colour red")), 38, "unknown bone field 'colour'"},
      {"bad angle unit", join(with(b, 7, "  angle grad")), 7, "angle unit"},
      {"bad length unit", join(with(b, 6, "  length 0")), 6, "length unit must be positive"},
      {"bone without name", join(erased(b, 36, 36)), 34, "bone without a name"},
      {"bone without direction", join(erased(b, 37, 37)), 34, "has no direction"},
      {"overlong line", join(with(b, 9, std::string(70000, 'a'))), 9, "longer than"},
      {"bad id", join(with(b, 35, "     id three")), 35, "id must be an integer"},
      {"second :root", join(inserted(b, 15, ":root")), 15, "second :root"},
  };
}

TEST(Asf, MalformedInputGivesTheDocumentedErrorAndLine) {
  const auto cases = bad_asf();
  EXPECT_GE(cases.size(), 20u);
  for (const BadInput& c : cases) {
    SCOPED_TRACE(c.name);
    try {
      parse_asf(c.text);
      ADD_FAILURE() << "no error for: " << c.name;
    } catch (const Error& e) {
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_NE(e.reason().find(c.message), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace motiongen
