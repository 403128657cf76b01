// Every shared real ASF and AMC: parse counts against MANIFEST.tsv, write/read
// round trips, and conversion checked by forward kinematics on real clips
// (the manifest's own checks are in manifest_test.cpp, finding an AMC's ASF
// in motion_file_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/bvh.h"
#include "motiongen/mocap/convert.h"
#include "motiongen/mocap/fk.h"
#include "motiongen/mocap/io.h"
#include "support/test_data.h"

namespace motiongen {
namespace {

using test::data_path;

std::shared_ptr<const Skeleton> skeleton_for(const ManifestRow& row) {
  static std::map<std::string, std::shared_ptr<const Skeleton>> cache;
  auto& sk = cache[row.skeleton];
  if (!sk) sk = load_asf(data_path(row.skeleton));
  return sk;
}

TEST(SharedData, EveryAsfHas30BonesAnd62Dof) {
  MOTIONGEN_REQUIRE_DATA();
  const auto rows = test::rows_with_extension("asf");
  ASSERT_FALSE(rows.empty());
  for (const ManifestRow* row : rows) {
    SCOPED_TRACE(row->path);
    const auto sk = load_asf(data_path(row->path));
    EXPECT_EQ(sk->bone_count(), 31);  // 30 bonedata entries + root
    EXPECT_EQ(sk->channel_count(), 62);
    int with_dof = 0;
    for (int b = 1; b < sk->bone_count(); ++b) with_dof += sk->bone(b).dofs.empty() ? 0 : 1;
    EXPECT_EQ(with_dof, 28);
    EXPECT_DOUBLE_EQ(sk->units().length, 0.45);
    // Write -> read gives the same skeleton.
    const auto again = parse_asf(write_asf(*sk));
    ASSERT_EQ(again->bone_count(), sk->bone_count());
    for (int b = 0; b < sk->bone_count(); ++b) {
      EXPECT_EQ(again->bone(b).name, sk->bone(b).name);
      EXPECT_EQ(again->bone(b).dofs, sk->bone(b).dofs);
      EXPECT_EQ(again->bone(b).length, sk->bone(b).length);
      for (int k = 0; k < 3; ++k) EXPECT_EQ(again->bone(b).axis_degrees[k], sk->bone(b).axis_degrees[k]);
    }
  }
}

TEST(SharedData, EveryAmcParsesWithManifestFramesAndRoundTrips) {
  MOTIONGEN_REQUIRE_DATA();
  const auto rows = test::rows_with_extension("amc");
  ASSERT_GE(rows.size(), 270u);
  for (const ManifestRow* row : rows) {
    SCOPED_TRACE(row->path);
    const auto sk = skeleton_for(*row);
    const Clip clip = load_amc(data_path(row->path), sk);
    ASSERT_TRUE(row->frames.has_value());
    EXPECT_EQ(clip.frames(), *row->frames);
    EXPECT_EQ(clip.channels(), 62);
    EXPECT_EQ(row->values_per_frame.value_or(0), 62);
    // 29 bone lines per frame: every bone with DOF, the root included.
    int lines = 0;
    for (const Bone& b : sk->bones()) lines += b.dofs.empty() ? 0 : 1;
    EXPECT_EQ(lines, 29);
    const Clip back = parse_amc(write_amc(clip), sk);
    EXPECT_EQ(back.frames(), clip.frames());
    EXPECT_TRUE(back.data() == clip.data());
  }
}

// Ten clips from six subjects of both datasets.
std::vector<const ManifestRow*> fk_clips() {
  const std::set<std::string> wanted = {"cmu/02/02_01.amc", "cmu/09/09_01.amc", "cmu/35/35_01.amc", "cmu/35/35_17.amc",
                                        "cmu/91/91_10.amc", "cmu/13/13_39.amc", "cmu/01/01_01.amc"};
  std::vector<const ManifestRow*> out;
  std::set<std::string> hdm_actors;
  for (const ManifestRow* r : test::rows_with_extension("amc")) {
    if (wanted.count(r->path)) out.push_back(r);
    if (r->dataset == "HDM05" && hdm_actors.insert(r->subject).second && hdm_actors.size() <= 3) out.push_back(r);
  }
  return out;
}

TEST(SharedData, AmcToBvhToFkMatchesAmcFk) {
  MOTIONGEN_REQUIRE_DATA();
  const auto clips = fk_clips();
  ASSERT_GE(clips.size(), 10u);
  std::set<std::string> subjects;
  for (const ManifestRow* row : clips) {
    SCOPED_TRACE(row->path);
    subjects.insert(row->dataset + row->subject);
    const Clip amc = load_amc(data_path(row->path), skeleton_for(*row));
    const JointPositions want = forward_kinematics(amc);
    // Through BVH text, as `motiongen convert` writes it.
    const std::string text = write_bvh(acclaim_to_bvh(amc));
    const Clip bvh = parse_bvh(text);
    EXPECT_EQ(write_bvh(bvh), text);  // BVH round trip
    const JointPositions got = forward_kinematics(bvh);
    const Skeleton& sk = *amc.skeleton();
    double worst = 0;
    for (int f = 0; f < amc.frames(); ++f) {
      for (int b = 0; b < sk.bone_count(); ++b) {
        const Bone& bone = sk.bone(b);
        // The BVH point at the end of ASF bone b: a child's joint, or b's End Site.
        const int q = b == 0 ? 0 : (!bone.children.empty() ? bone.children[0] : -1);
        Vec3 p;
        if (q >= 0) {
          p = got.at(f, q);
        } else {
          int k = sk.bone_count();
          for (int j = 0; j < b; ++j) k += sk.bone(j).children.empty() && j != 0 ? 1 : 0;
          ASSERT_EQ(got.names[static_cast<std::size_t>(k)], bone.name + ".end");
          p = got.at(f, k);
        }
        worst = std::max(worst, norm(want.at(f, b) - p));
      }
    }
    EXPECT_LT(worst, 1e-3) << "worst joint error in skeleton length units";
    std::printf("%-40s AMC->BVH FK worst %.2e units", row->path.c_str(), worst);
    // And back: BVH -> AMC + ASF loads again with the same positions.
    const Clip amc2 = bvh_to_acclaim(bvh);
    const auto asf2 = parse_asf(write_asf(*amc2.skeleton()));
    const Clip reread = parse_amc(write_amc(amc2), asf2);
    const JointPositions back = forward_kinematics(reread);
    double worst_back = 0;
    for (int f = 0; f < amc.frames(); f += 7)
      for (int b = 0; b < sk.bone_count(); ++b) {
        const int b2 = asf2->find_bone(sk.bone(b).name);
        ASSERT_GE(b2, 0) << sk.bone(b).name;
        worst_back = std::max(worst_back, norm(want.at(f, b) - back.at(f, b2)));
      }
    EXPECT_LT(worst_back, 1e-3);
    std::printf(", BVH->AMC %.2e\n", worst_back);
  }
  EXPECT_GE(subjects.size(), 5u);
}

TEST(SharedData, BvhOntoTheAsfGivesTheAmcPositionsBack) {
  MOTIONGEN_REQUIRE_DATA();
  for (const char* path : {"cmu/35/35_01.amc", "cmu/09/09_01.amc"}) {
    SCOPED_TRACE(path);
    const ManifestRow* row = test::manifest().find(path);
    ASSERT_NE(row, nullptr);
    const auto sk = skeleton_for(*row);
    const Clip amc = load_amc(data_path(path), sk);
    const Clip back = bvh_onto_acclaim(parse_bvh(write_bvh(acclaim_to_bvh(amc))), sk);
    ASSERT_EQ(back.channel_names(), amc.channel_names());
    const JointPositions a = forward_kinematics(amc), b = forward_kinematics(back);
    double worst = 0;
    for (std::size_t k = 0; k < a.xyz.size(); ++k) worst = std::max(worst, norm(a.xyz[k] - b.xyz[k]));
    EXPECT_LT(worst, 1e-3);
    // Single-DOF bones come back as the same angle.
    const int c = sk->find_channel("ltibia.rx");
    double angle = 0;
    for (int f = 0; f < amc.frames(); ++f)
      angle = std::max(angle, std::abs(static_cast<double>(amc.at(f, c)) - back.at(f, c)));
    EXPECT_LT(angle, 1e-2);
  }
}

// A BVH in centimetres (every OFFSET and root position times 2.54) maps onto
// the ASF as the BVH in the ASF's own units does: its translation is scaled
// by the ratio of the rest leg lengths, its rotations are untouched.
TEST(SharedData, BvhInOtherUnitsMapsOntoTheAsfsBodySize) {
  MOTIONGEN_REQUIRE_DATA();
  const ManifestRow* row = test::manifest().find("cmu/35/35_01.amc");
  ASSERT_NE(row, nullptr);
  const auto sk = skeleton_for(*row);
  const std::string text = write_bvh(acclaim_to_bvh(load_amc(data_path(row->path), sk)));
  // The root's position channels come first on every frame line.
  ASSERT_NE(text.find("ROOT root\n{\n\tOFFSET 0 0 0\n\tCHANNELS 6 Xposition Yposition Zposition"), std::string::npos);
  // Scale the OFFSET lines and the first three values (root X Y Z position)
  // of every frame line.
  std::string scaled;
  bool motion = false;
  int frame_lines = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    std::string line = text.substr(start, end - start);
    start = end + 1;
    const std::size_t at = line.find("OFFSET");
    if (!motion && at != std::string::npos) {
      double x = 0, y = 0, z = 0;
      ASSERT_EQ(std::sscanf(line.c_str() + at + 6, "%lf %lf %lf", &x, &y, &z), 3) << line;
      char buf[160];
      std::snprintf(buf, sizeof buf, "OFFSET %.9g %.9g %.9g", 2.54 * x, 2.54 * y, 2.54 * z);
      line = line.substr(0, at) + buf;
    } else if (line.rfind("Frame Time", 0) == 0) {
      motion = true;
    } else if (motion && !line.empty()) {
      double v[3];
      int used = 0;
      ASSERT_EQ(std::sscanf(line.c_str(), "%lf %lf %lf%n", &v[0], &v[1], &v[2], &used), 3) << line;
      char buf[160];
      std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g", 2.54 * v[0], 2.54 * v[1], 2.54 * v[2]);
      line = buf + line.substr(static_cast<std::size_t>(used));
      ++frame_lines;
    }
    scaled += line + "\n";
  }
  ASSERT_GT(frame_lines, 100);
  const Clip same = bvh_onto_acclaim(parse_bvh(text), sk);
  BvhMapping mapping;
  const Clip cm = bvh_onto_acclaim(parse_bvh(scaled), sk, &mapping);
  EXPECT_NEAR(mapping.length_scale, 1 / 2.54, 1e-6);
  EXPECT_EQ(mapping.note, "");
  EXPECT_NEAR(rest_leg_length(*parse_bvh(scaled).skeleton()), 2.54 * rest_leg_length(*sk), 1e-4);
  ASSERT_EQ(cm.channel_names(), same.channel_names());
  ASSERT_EQ(cm.frames(), same.frames());
  double worst = 0;
  for (std::size_t k = 0; k < same.data().size(); ++k)
    worst = std::max(worst, std::abs(static_cast<double>(cm.data()[k]) - same.data()[k]));
  EXPECT_LT(worst, 1e-3);  // every channel, translations and angles, to within float rounding
  // Unscaled, the walk would have been 2.54 times as long.
  const int tx = sk->find_channel("root.tx"), tz = sk->find_channel("root.tz");
  auto walked = [&](const Clip& c) {
    const int last = c.frames() - 1;
    return std::hypot(c.at(last, tx) - c.at(0, tx), c.at(last, tz) - c.at(0, tz));
  };
  EXPECT_GT(walked(same), 30.0);
  EXPECT_NEAR(walked(cm), walked(same), 1e-3);
}

}  // namespace
}  // namespace motiongen
