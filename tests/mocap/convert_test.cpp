// Forward kinematics and Acclaim <-> BVH conversion on small skeletons whose
// answers can be worked out by hand; the same checks on real clips are in
// shared_data_test.cpp.
#include "motiongen/mocap/convert.h"

#include <gtest/gtest.h>

#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/bvh.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/fk.h"

namespace motiongen {
namespace {

// The header and root of both test skeletons.
const std::string kAsfHead = R"(:version 1.10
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
)";

const std::string kAsf = kAsfHead + R"(  begin
     id 1
     name arm
     direction 1 0 0
     length 2
     axis 0 0 90 XYZ
     dof rx
  end
  begin
     id 2
     name hand
     direction 0 1 0
     length 1
     axis 0 0 0 XYZ
     dof rx ry rz
  end
  begin
     id 3
     name leg
     direction 0 -1 0
     length 3
     axis 0 0 0 XYZ
  end
:hierarchy
  begin
    root arm leg
    arm hand
  end
)";

Clip one_frame(const std::string& values) {
  return parse_amc(":FULLY-SPECIFIED\n:DEGREES\n1\n" + values, parse_asf(kAsf));
}

TEST(Fk, AcclaimAxisFrameAndDofOrder) {
  // arm: C = Rz(90) maps the local x axis to world y; dof rx = 90 therefore
  // turns about world y: G = Ry(90), so the arm (1,0,0)*2 ends at (0,0,-2).
  const Clip c = one_frame("root 1 2 3 0 0 0\narm 90\nhand 0 0 0\n");
  const JointPositions p = forward_kinematics(c);
  ASSERT_EQ(p.points, 4);
  EXPECT_NEAR(p.at(0, 0).x, 1, 1e-12);
  const Vec3 arm = p.at(0, 1);
  EXPECT_NEAR(arm.x, 1, 1e-12);
  EXPECT_NEAR(arm.y, 2, 1e-12);
  EXPECT_NEAR(arm.z, 1, 1e-12);
  // hand inherits G = Ry(90); (0,1,0) is on that axis: ends 1 above the arm.
  EXPECT_NEAR(p.at(0, 2).y, 3, 1e-12);
  EXPECT_NEAR(p.at(0, 2).z, 1, 1e-12);
  // leg: no DOF, straight down from the root.
  EXPECT_NEAR(p.at(0, 3).y, -1, 1e-12);
}

TEST(Fk, AcclaimRotationAppliesDofsInFileOrder) {
  // hand dof rx ry rz = (90, 90, 0): R = Rz(0) Ry(90) Rx(90).
  // (0,1,0) -> Rx(90): (0,0,1) -> Ry(90): (1,0,0).
  const JointPositions p = forward_kinematics(one_frame("root 0 0 0 0 0 0\narm 0\nhand 90 90 0\n"));
  const Vec3 d = p.at(0, 2) - p.at(0, 1);
  EXPECT_NEAR(d.x, 1, 1e-12);
  EXPECT_NEAR(d.y, 0, 1e-12);
  EXPECT_NEAR(d.z, 0, 1e-12);
}

// ASF point b (end of bone b) against the BVH point at the same place: the
// joint of any child of b, or the End Site of a leaf.
void expect_same_positions(const JointPositions& asf, const Skeleton& sk, const JointPositions& bvh, double tol) {
  ASSERT_EQ(asf.frames, bvh.frames);
  for (int f = 0; f < asf.frames; ++f) {
    for (int b = 0; b < sk.bone_count(); ++b) {
      const Bone& bone = sk.bone(b);
      int q = -1;
      if (b == 0)
        q = 0;
      else if (!bone.children.empty())
        q = bone.children[0];
      else
        for (int k = 0; k < bvh.points; ++k)
          if (bvh.names[static_cast<std::size_t>(k)] == bone.name + ".end") q = k;
      ASSERT_GE(q, 0) << bone.name;
      const Vec3 d = asf.at(f, b) - bvh.at(f, q);
      ASSERT_LT(norm(d), tol) << "frame " << f << " bone " << bone.name;
    }
  }
}

TEST(Convert, AcclaimToBvhKeepsPositions) {
  const Clip amc = one_frame("root 1 2 3 10 -20 30\narm 45\nhand 10 70 -30\n");
  const Clip bvh = acclaim_to_bvh(amc);
  EXPECT_EQ(bvh.skeleton()->bone_count(), 4);
  EXPECT_EQ(bvh.channel_names()[3], "root.rz");
  expect_same_positions(forward_kinematics(amc), *amc.skeleton(), forward_kinematics(bvh), 1e-4);
}

TEST(Convert, BvhOntoAcclaimScalesTheRootTranslationOnlyWhenLegLengthsDiffer) {
  {
    SCOPED_TRACE("a BVH written from the ASF: nothing scaled");
    const Clip amc = one_frame("root 1 2 3 10 -20 30\narm 45\nhand 10 70 -30\n");
    BvhMapping m;
    const Clip back = bvh_onto_acclaim(parse_bvh(write_bvh(acclaim_to_bvh(amc))), amc.skeleton(), &m);
    EXPECT_EQ(m.length_scale, 1.0);
    EXPECT_EQ(m.note, "");
    for (const char* c : {"root.tx", "root.ty", "root.tz"})
      EXPECT_NEAR(back.at(0, back.find_channel(c)), amc.at(0, amc.find_channel(c)), 1e-5) << c;
  }
  {
    SCOPED_TRACE("nothing below the root in the rest pose (a leg pointing up): kept, and said");
    std::string up = kAsf;
    const std::size_t at = up.find("direction 0 -1 0");
    ASSERT_NE(at, std::string::npos);
    up.replace(at, 16, "direction 0 1 0");
    const Clip amc =
        parse_amc(":FULLY-SPECIFIED\n:DEGREES\n1\nroot 1 2 3 10 -20 30\narm 45\nhand 10 70 -30\n", parse_asf(up));
    BvhMapping m;
    const Clip back = bvh_onto_acclaim(acclaim_to_bvh(amc), amc.skeleton(), &m);
    EXPECT_EQ(m.length_scale, 1.0);
    EXPECT_NE(m.note.find("left in the BVH's units"), std::string::npos) << m.note;
    EXPECT_NEAR(back.at(0, back.find_channel("root.ty")), 2.0, 1e-5);
  }
}

TEST(Convert, BvhToAcclaimKeepsPositionsAndLoadsAgain) {
  const Clip amc = one_frame("root 1 2 3 10 -20 30\narm 45\nhand 10 70 -30\n");
  const Clip bvh = parse_bvh(write_bvh(acclaim_to_bvh(amc)));
  const Clip back = bvh_to_acclaim(bvh);
  // The segments keep the CMU-style names of the joints that rotate them.
  EXPECT_GE(back.skeleton()->find_bone("arm"), 0);
  EXPECT_GE(back.skeleton()->find_bone("hand"), 0);
  // Written and read again as an ASF/AMC pair, FK still agrees with the original.
  const auto asf = parse_asf(write_asf(*back.skeleton()));
  const Clip reread = parse_amc(write_amc(back), asf);
  const JointPositions a = forward_kinematics(amc);
  const JointPositions r = forward_kinematics(reread);
  for (const char* name : {"root", "arm", "hand", "leg"}) {
    const Vec3 d = a.at(0, amc.skeleton()->find_bone(name)) - r.at(0, asf->find_bone(name));
    EXPECT_LT(norm(d), 1e-4) << name;
  }
}

// A left/right symmetric skeleton (axes and directions mirror images across
// x = 0) with bones of one, two and three DOF, and a middle bone.
const std::string kSymmetricAsf = kAsfHead + R"(  begin
     id 1
     name lfemur
     direction 0.3 -0.9 0.1
     length 2
     axis 10 -25 20 XYZ
     dof rx ry rz
  end
  begin
     id 2
     name ltibia
     direction 0 -1 0
     length 2
     axis 0 5 20 XYZ
     dof rx
  end
  begin
     id 3
     name rfemur
     direction -0.3 -0.9 0.1
     length 2
     axis 10 25 -20 XYZ
     dof rx ry rz
  end
  begin
     id 4
     name rtibia
     direction 0 -1 0
     length 2
     axis 0 -5 -20 XYZ
     dof rx
  end
  begin
     id 5
     name spine
     direction 0 1 0.2
     length 1
     axis 5 0 0 XYZ
     dof rx rz
  end
:hierarchy
  begin
    root lfemur rfemur spine
    lfemur ltibia
    rfemur rtibia
  end
)";

TEST(Convert, MirrorLeftRightMirrorsEveryPointAcrossTheMiddlePlane) {
  const auto sk = parse_asf(kSymmetricAsf);
  const Clip clip = parse_amc(
      ":FULLY-SPECIFIED\n:DEGREES\n1\nroot 1 2 3 10 -20 30\nlfemur 15 -40 25\nltibia 35\n"
      "rfemur -5 12 8\nrtibia 60\nspine 7 -9\n2\nroot -4 1 2 -3 170 5\nlfemur 80 20 -10\nltibia 5\n"
      "rfemur 30 -60 45\nrtibia 10\nspine -20 30\n",
      sk);
  const Clip mirrored = mirror_left_right(clip);
  const JointPositions a = forward_kinematics(clip), b = forward_kinematics(mirrored);
  const auto partner = [](const std::string& n) {
    return n[0] == 'l' ? "r" + n.substr(1) : n[0] == 'r' && n != "root" ? "l" + n.substr(1) : n;
  };
  for (int f = 0; f < clip.frames(); ++f)
    for (int p = 0; p < a.points; ++p) {
      const Vec3 want = a.at(f, p);
      const Vec3 got = b.at(f, sk->find_bone(partner(a.names[static_cast<std::size_t>(p)])));
      EXPECT_NEAR(got.x, -want.x, 1e-4) << a.names[static_cast<std::size_t>(p)] << " frame " << f;
      EXPECT_NEAR(got.y, want.y, 1e-4);
      EXPECT_NEAR(got.z, want.z, 1e-4);
    }
  // Twice is the original.
  EXPECT_EQ(mirror_left_right(mirrored).data(), clip.data());
}

TEST(Convert, MirrorNeedsASymmetricAcclaimSkeleton) {
  std::string text = kSymmetricAsf;
  text.replace(text.find("axis 10 25 -20"), 14, "axis 10 25 -21");  // rfemur's axes no longer mirror lfemur's
  const Clip clip = parse_amc(
      ":FULLY-SPECIFIED\n:DEGREES\n1\nroot 0 0 0 0 0 0\nlfemur 0 0 0\nltibia 0\nrfemur 0 0 0\nrtibia 0\nspine 0 0\n",
      parse_asf(text));
  EXPECT_THROW(mirror_left_right(clip), Error);
  std::string shifted = kSymmetricAsf;
  shifted.replace(shifted.find("position 0 0 0"), 14, "position 1 0 0");  // the root off the mirror plane
  EXPECT_THROW(mirror_left_right(parse_amc(":FULLY-SPECIFIED\n:DEGREES\n1\nroot 0 0 0 0 0 0\nlfemur 0 0 0\nltibia 0\n"
                                           "rfemur 0 0 0\nrtibia 0\nspine 0 0\n",
                                           parse_asf(shifted))),
               Error);
  EXPECT_THROW(mirror_left_right(acclaim_to_bvh(one_frame("root 1 2 3 10 -20 30\narm 45\nhand 10 70 -30\n"))), Error);
}

}  // namespace
}  // namespace motiongen
