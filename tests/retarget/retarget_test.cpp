// Retargeting through the rest poses: exact round trips through a rig with
// one joint per bone, limb directions kept on a rig with fewer joints,
// invariance to the rig's up axis and units, and the errors of bad maps.
#include "motiongen/retarget/retarget.h"

#include <gtest/gtest.h>

#include <cmath>

#include "motiongen/mocap/bvh.h"
#include "motiongen/mocap/convert.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/fk.h"
#include "motiongen/mocap/motion_file.h"
#include "retarget/test_rigs.h"
#include "support/test_data.h"

namespace motiongen::retarget {
namespace {

double max_position_error(const Clip& a, const Clip& b) {
  const JointPositions pa = forward_kinematics(a), pb = forward_kinematics(b);
  EXPECT_EQ(pa.points, pb.points);
  EXPECT_EQ(pa.frames, pb.frames);
  double worst = 0;
  for (std::size_t i = 0; i < pa.xyz.size() && i < pb.xyz.size(); ++i)
    worst = std::max(worst, norm(pa.xyz[i] - pb.xyz[i]));
  return worst;
}

std::shared_ptr<const Skeleton> xia_rig() {
  static const Clip rest = load_bvh(test::data_path("third-party/xia-rest.bvh"));
  return rest.skeleton();
}

TEST(Retarget, EveryShardAsfClipRoundTripsThroughTheXiaRig) {
  MOTIONGEN_REQUIRE_DATA();
  const RigMap map = *detect_map(*xia_rig());
  int clips = 0;
  double worst = 0;
  std::string worst_clip;
  for (const ManifestRow* row : test::rows_with_extension("amc")) {
    if (row->dataset != "CMU" && row->dataset != "HDM05") continue;
    const Clip clip = load_motion(test::data_path(row->path));
    const Retargeter rt(clip.skeleton(), xia_rig(), map);
    EXPECT_TRUE(rt.unmapped_bones().empty());
    const Clip rig = rt.to_rig(clip);
    EXPECT_EQ(rig.skeleton(), xia_rig());
    EXPECT_EQ(rig.frames(), clip.frames());
    const Clip back = rt.to_model(rig);
    const double e = max_position_error(clip, back);
    if (e > worst) {
      worst = e;
      worst_clip = row->path;
    }
    ++clips;
  }
  EXPECT_EQ(clips, 277);  // 69 CMU and 208 HDM05 trials
  EXPECT_LT(worst, 1e-3) << worst_clip;
  std::printf("round trip through the Xia rig: %d clips, largest joint position error %.2e units (%s)\n", clips, worst,
              worst_clip.c_str());
}

TEST(Retarget, TheXiaRestPoseHasTheCmuBodySizeAndAxes) {
  MOTIONGEN_REQUIRE_DATA();
  const Clip clip = load_motion(test::data_path("cmu/35/35_01.amc"));
  const Retargeter rt(clip.skeleton(), xia_rig(), *detect_map(*xia_rig()));
  EXPECT_EQ(rt.up_axis(), 1);
  EXPECT_NEAR(rt.scale(), 1.0, 0.1);  // the Xia rig is a CMU skeleton in the ASF's units
  EXPECT_EQ(rt.units_guess(), "CMU ASF units (1/0.45 inch)");
}

// The world direction of each of these bones, frame by frame, in the model
// clip `a` and `b` (both of the model's skeleton).
double max_limb_angle_degrees(const Clip& a, const Clip& b, const std::vector<std::string>& bones) {
  const JointPositions pa = forward_kinematics(a), pb = forward_kinematics(b);
  const Skeleton& sk = *a.skeleton();
  double worst = 0;
  for (const std::string& name : bones) {
    const int bone = sk.find_bone(name);
    const int parent = sk.bone(bone).parent;
    for (int f = 0; f < a.frames(); ++f) {
      const Vec3 da = pa.at(f, bone) - pa.at(f, parent), db = pb.at(f, bone) - pb.at(f, parent);
      const double c = dot(da, db) / (norm(da) * norm(db));
      worst = std::max(worst, rad2deg(std::acos(std::min(1.0, c))));
    }
  }
  return worst;
}

TEST(Retarget, AMixamoRigKeepsEveryLimbsDirection) {
  MOTIONGEN_REQUIRE_DATA();
  const Clip clip = load_motion(test::data_path("cmu/35/35_01.amc"));
  const Clip rest = parse_bvh(test_rigs::mixamo_bvh("mixamorig:", 1));
  const Retargeter rt(clip.skeleton(), rest.skeleton(), *detect_map(*rest.skeleton()));
  EXPECT_NEAR(rt.scale(), 17.26 / 98.0, 0.03);  // centimetres
  EXPECT_EQ(rt.units_guess(), "centimetres");
  const std::vector<std::string> unmapped = rt.unmapped_bones();
  EXPECT_NE(std::find(unmapped.begin(), unmapped.end(), "upperneck"), unmapped.end());
  const Clip rig = rt.to_rig(clip);
  // Through BVH text, as a user's file would come.
  const Clip read = parse_bvh(write_bvh(rig));
  const Clip back = rt.to_model(Clip(rest.skeleton(), read.channel_names(), read.fps(), read.data()));
  // Legs and arms have a joint per bone in both: their directions come back.
  EXPECT_LT(max_limb_angle_degrees(clip, back,
                                   {"ltibia", "lfoot", "rtibia", "rfoot", "lradius", "rradius", "lwrist", "rwrist"}),
            0.5);
  // The root moves as far, in the model's body size.
  const JointPositions pa = forward_kinematics(clip), pb = forward_kinematics(back);
  const int last = clip.frames() - 1;
  EXPECT_LT(norm((pa.at(last, 0) - pa.at(0, 0)) - (pb.at(last, 0) - pb.at(0, 0))), 1e-2);
}

TEST(Retarget, ARigWhoseHipsAreBelowAnotherRootMovesTheSame) {
  MOTIONGEN_REQUIRE_DATA();
  const Clip clip = load_motion(test::data_path("cmu/35/35_01.amc"));
  const Clip plain = parse_bvh(test_rigs::mixamo_bvh("", 1));
  const Clip nested = parse_bvh(test_rigs::with_extra_root(test_rigs::mixamo_bvh("", 1)));
  const Retargeter rp(clip.skeleton(), plain.skeleton(), *detect_map(*plain.skeleton()));
  const Retargeter rn(clip.skeleton(), nested.skeleton(), *detect_map(*nested.skeleton()));
  const Clip on_nested = rn.to_rig(clip);
  EXPECT_EQ(on_nested.at(0, 0), 0.0f);  // the extra root stays where it was
  EXPECT_LT(max_position_error(rp.to_model(rp.to_rig(clip)), rn.to_model(on_nested)), 1e-3);
}

TEST(Retarget, TheRigsUpAxisAndUnitsDoNotChangeTheResult) {
  MOTIONGEN_REQUIRE_DATA();
  const Clip clip = load_motion(test::data_path("cmu/35/35_01.amc"));
  const Clip y_up = parse_bvh(test_rigs::mixamo_bvh("", 1));
  const Retargeter ry(clip.skeleton(), y_up.skeleton(), *detect_map(*y_up.skeleton()));
  for (const auto& [axes, scale] :
       std::vector<std::pair<std::string, double>>{{"z-up", 1.0}, {"y-up", 0.01}, {"z-up", 10.0}}) {
    const Clip other = parse_bvh(test_rigs::mixamo_bvh("", 1, axes, scale));
    const Retargeter ro(clip.skeleton(), other.skeleton(), *detect_map(*other.skeleton()));
    EXPECT_EQ(ro.up_axis(), axes == "z-up" ? 2 : 1);
    EXPECT_NEAR(ro.scale(), ry.scale() / scale, 1e-9 * ry.scale() / scale);
    // Motion onto the other rig and back gives what the Y-up centimetre rig gives.
    const Clip a = ry.to_model(ry.to_rig(clip));
    const Clip b = ro.to_model(ro.to_rig(clip));
    EXPECT_LT(max_position_error(a, b), 1e-3) << axes << " x" << scale;
  }
  // --up overrides the detection (here: wrongly, so the result differs).
  const Clip z_up = parse_bvh(test_rigs::mixamo_bvh("", 1, "z-up"));
  Settings forced;
  forced.up_axis = 1;
  const Retargeter rf(clip.skeleton(), z_up.skeleton(), *detect_map(*z_up.skeleton()), forced);
  EXPECT_EQ(rf.up_axis(), 1);
}

TEST(Retarget, TheRestPoseSetsEachBonesTwistNotItsDirection) {
  MOTIONGEN_REQUIRE_DATA();
  const Clip walk = load_bvh(test::data_path("third-party/xia-neutral_01_000.bvh"));
  const Clip asf_clip = load_motion(test::data_path("cmu/35/35_01.amc"));
  const RigMap map = *detect_map(*walk.skeleton());
  Settings zeros;
  zeros.rest_frame.assign(static_cast<std::size_t>(walk.channels()), 0.0f);
  const Clip a = Retargeter(asf_clip.skeleton(), walk.skeleton(), map).to_model(walk);
  const Clip b = Retargeter(asf_clip.skeleton(), walk.skeleton(), map, zeros).to_model(walk);
  EXPECT_EQ(a.data(), b.data());
  // Bone directions are matched whatever the rest pose: a rest with the
  // knee bent leaves the joints where they were ...
  Settings bent = zeros;
  bent.rest_frame[static_cast<std::size_t>(walk.find_channel("LeftLeg.rx"))] = 40;
  const Clip c = Retargeter(asf_clip.skeleton(), walk.skeleton(), map, bent).to_model(walk);
  const JointPositions pa = forward_kinematics(a), pc = forward_kinematics(c);
  double moved = 0;
  for (std::size_t i = 0; i < pa.xyz.size(); ++i) moved = std::max(moved, norm(pa.xyz[i] - pc.xyz[i]));
  EXPECT_LT(moved, 0.5);  // units, of a 17-unit leg (the knee holds one DOF: what it cannot hold moves)
  // ... while the rest pose's twist of a bone about its own axis is the
  // twist the model's bone starts from (here the lower back: a thigh's twist
  // is set by its knee, a hinge, instead).
  Settings twisted = zeros;
  twisted.rest_frame[static_cast<std::size_t>(walk.find_channel("LowerBack.ry"))] = 30;
  const Clip d = Retargeter(asf_clip.skeleton(), walk.skeleton(), map, twisted).to_model(walk);
  const int twist = d.find_channel("lowerback.ry");
  EXPECT_NEAR(std::abs(d.at(0, twist) - a.at(0, twist)), 30.0, 8.0);
  Settings wrong;
  wrong.rest_frame.assign(5, 0.0f);
  EXPECT_THROW(Retargeter(asf_clip.skeleton(), walk.skeleton(), map, wrong), Error);
}

TEST(Retarget, ALeadingRestFrameIsFound) {
  MOTIONGEN_REQUIRE_DATA();
  const Clip walk = load_bvh(test::data_path("third-party/xia-neutral_01_000.bvh"));
  EXPECT_EQ(leading_rest_frames(walk), 0);
  // A T-pose frame before the walk: zeros but the shoulders.
  Clip with = frame_range(walk, 0, walk.frames());
  std::vector<float> data(static_cast<std::size_t>(walk.channels()), 0.0f);
  data[static_cast<std::size_t>(walk.find_channel("LeftShoulder.rz"))] = 10;
  data[static_cast<std::size_t>(walk.find_channel("RightShoulder.rz"))] = -10;
  data[1] = 17;  // the root's height
  const Clip tpose(walk.skeleton(), walk.channel_names(), walk.fps(), data);
  EXPECT_EQ(leading_rest_frames(concat_frames(tpose, walk)), 1);
  EXPECT_EQ(leading_rest_frames(concat_frames(tpose, tpose)), 0);  // a rest clip is left alone
}

TEST(Retarget, MapsThatDoNotFitTheModelAreErrors) {
  MOTIONGEN_REQUIRE_DATA();
  const Clip clip = load_motion(test::data_path("cmu/35/35_01.amc"));
  const Clip rig = parse_bvh(test_rigs::mixamo_bvh("", 1));
  const auto error_of = [&](const std::string& text) {
    try {
      Retargeter(clip.skeleton(), rig.skeleton(), parse_map(text, "m.map", *rig.skeleton()));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string base =
      "root Hips\nlfemur LeftUpLeg\nltibia LeftLeg\nlfoot LeftFoot\nrfemur RightUpLeg\nrtibia RightLeg\n"
      "rfoot RightFoot\nlhumerus LeftArm\nlradius LeftForeArm\nrhumerus RightArm\nrradius RightForeArm\nhead Head\n";
  EXPECT_EQ(error_of(base), "no error");
  EXPECT_EQ(error_of(base + "lthigh LeftUpLeg\n"), "m.map:13: the model's skeleton has no bone 'lthigh'");
  EXPECT_EQ(error_of(base + "lhand RightHand\n"),
            "m.map:13: the joint 'RightHand' of bone 'lhand' is not below 'LeftForeArm', the joint of its ancestor "
            "'lradius'");
  EXPECT_NE(error_of("root Hips\nhead Head\n").find("places no rig joint for the model bones lfemur, ltibia"),
            std::string::npos);
  // A model skeleton without the bones retargeting needs (here: a rig's own ASF).
  try {
    // (its bones are named after the joints: "root", "LeftUpLeg", ...; the map names CMU bones)
    Retargeter(bvh_to_acclaim(rig).skeleton(), rig.skeleton(), parse_map(base, "m.map", *rig.skeleton()));
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "m.map:2: the model's skeleton has no bone 'lfemur'");
  }
}

}  // namespace
}  // namespace motiongen::retarget

namespace motiongen::retarget {
namespace {

// A real rig's clip, carried onto the CMU skeleton: each limb points where
// the rig's limb points, frame by frame (up to what the model bone's DOF
// can hold: the knee and elbow bend about one axis).
TEST(Retarget, RealRigsLimbsPointWhereTheRigsDo) {
  MOTIONGEN_REQUIRE_DATA();
  const Clip asf_clip = load_motion(test::data_path("cmu/35/35_01.amc"));
  struct Limb {
    const char* bone;
    const char* from;
    const char* to;
  };
  for (const char* file : {"third-party/xia-neutral_01_000.bvh", "third-party/pymo-AV_8Walk_Meredith_HVHA_Rep1.bvh"}) {
    const Clip rig = load_bvh(test::data_path(file));
    const Retargeter rt(asf_clip.skeleton(), rig.skeleton(), *detect_map(*rig.skeleton()));
    const Clip model = rt.to_model(rig);
    const JointPositions pr = forward_kinematics(rig), pm = forward_kinematics(model);
    const Skeleton& ms = *model.skeleton();
    const Skeleton& rs = *rig.skeleton();
    double worst = 0;
    std::string worst_bone;
    for (const Limb& l : std::vector<Limb>{{"lfemur", "LeftUpLeg", "LeftLeg"},
                                           {"ltibia", "LeftLeg", "LeftFoot"},
                                           {"rfemur", "RightUpLeg", "RightLeg"},
                                           {"rtibia", "RightLeg", "RightFoot"},
                                           {"lhumerus", "LeftArm", "LeftForeArm"},
                                           {"lradius", "LeftForeArm", "LeftHand"},
                                           {"rhumerus", "RightArm", "RightForeArm"},
                                           {"rradius", "RightForeArm", "RightHand"}}) {
      const int b = ms.find_bone(l.bone), p = ms.bone(b).parent;
      const int j0 = rs.find_bone(l.from), j1 = rs.find_bone(l.to);
      for (int f = 0; f < rig.frames(); ++f) {
        const Vec3 dm = pm.at(f, b) - pm.at(f, p);
        const Vec3 dr = rt.scale() * (pr.at(f, j1) - pr.at(f, j0));  // the rig is Y up, facing +Z, as the ASF
        const double angle = rad2deg(std::acos(std::min(1.0, dot(dm, dr) / (norm(dm) * norm(dr)))));
        if (angle > worst) {
          worst = angle;
          worst_bone = l.bone;
        }
      }
    }
    std::printf("%s: largest limb direction difference %.2f degrees (%s)\n", file, worst, worst_bone.c_str());
    EXPECT_LT(worst, 5.0) << file << " " << worst_bone;
  }
}

}  // namespace
}  // namespace motiongen::retarget
