// SkeletonBuilder on RawSkeletons written out here (the ASF and BVH readers'
// own error cases are in asf_test.cpp and bvh_test.cpp).
#include "motiongen/mocap/skeleton.h"

#include <gtest/gtest.h>

#include <cmath>

#include "motiongen/mocap/error.h"

namespace motiongen {
namespace {

RawBone raw_bone(const std::string& name, int line, std::vector<std::string> dofs = {}) {
  RawBone b;
  b.name = name;
  b.line = line;
  b.dof_line = dofs.empty() ? 0 : line + 1;
  b.dofs = std::move(dofs);
  return b;
}

// Acclaim: root -> a -> {b, c}; c listed before its parent a in the file.
RawSkeleton acclaim() {
  RawSkeleton raw;
  raw.has_root = true;
  raw.root = raw_bone("root", 10, {"tx", "ty", "tz", "rx", "ry", "rz"});
  raw.root.offset = Vec3{1, 2, 3};
  RawBone c = raw_bone("c", 20, {"rz"});
  c.direction = Vec3{0, 0, 2};  // normalised by the builder
  c.length = 4;
  RawBone a = raw_bone("a", 30, {"RX", "ry"});  // DOF names in any case
  a.direction = Vec3{1, 0, 0};
  a.length = 2;
  a.axis_degrees = Vec3{0, 0, 90};
  a.limits = {{-10, 10}, {-20, 20}};
  RawBone b = raw_bone("b", 40);
  b.direction = Vec3{0, 1, 0};
  b.length = 1;
  raw.bones = {c, a, b};
  raw.hierarchy = {{"root", {"a"}, 50}, {"a", {"b", "c"}, 51}};
  raw.hierarchy_line = 49;
  return raw;
}

TEST(Skeleton, DofNames) {
  for (Dof d : {Dof::rx, Dof::ry, Dof::rz, Dof::tx, Dof::ty, Dof::tz, Dof::l}) EXPECT_EQ(dof_from_name(dof_name(d)), d);
  EXPECT_EQ(dof_name(Dof::ty), "ty");
  EXPECT_EQ(dof_from_name("RZ"), Dof::rz);
  EXPECT_EQ(dof_from_name("L"), Dof::l);
  EXPECT_FALSE(dof_from_name("rq").has_value());
  EXPECT_FALSE(dof_from_name("").has_value());
  EXPECT_TRUE(is_rotation(Dof::ry));
  EXPECT_FALSE(is_rotation(Dof::ty));
  EXPECT_TRUE(is_translation(Dof::tz));
  EXPECT_FALSE(is_translation(Dof::l));
  EXPECT_EQ(dof_axis(Dof::rx), 0);
  EXPECT_EQ(dof_axis(Dof::ty), 1);
  EXPECT_EQ(dof_axis(Dof::rz), 2);
  EXPECT_EQ(dof_axis(Dof::l), -1);
}

TEST(Skeleton, AcclaimBonesAreSortedParentsFirstWithTheirChannels) {
  const auto sk = SkeletonBuilder::build(acclaim());
  ASSERT_EQ(sk->bone_count(), 4);
  // Depth first from the root, children in :hierarchy order.
  EXPECT_EQ(sk->bone(0).name, "root");
  EXPECT_EQ(sk->bone(1).name, "a");
  EXPECT_EQ(sk->bone(2).name, "b");
  EXPECT_EQ(sk->bone(3).name, "c");
  EXPECT_EQ(sk->bone(0).parent, -1);
  EXPECT_EQ(sk->bone(2).parent, 1);
  EXPECT_EQ(sk->bone(3).parent, 1);
  EXPECT_EQ(sk->bone(1).children, (std::vector<int>{2, 3}));
  EXPECT_EQ(sk->channel_count(), 9);
  EXPECT_EQ(sk->channel_names(), (std::vector<std::string>{"root.tx", "root.ty", "root.tz", "root.rx", "root.ry",
                                                           "root.rz", "a.rx", "a.ry", "c.rz"}));
  EXPECT_EQ(sk->bone(1).first_channel, 6);
  EXPECT_EQ(sk->bone(2).first_channel, 8);  // no DOF: where the next bone's would start
  EXPECT_EQ(sk->bone(3).first_channel, 8);
  EXPECT_EQ(sk->find_bone("c"), 3);
  EXPECT_EQ(sk->find_bone("d"), -1);
  EXPECT_EQ(sk->find_channel("a.ry"), 7);
  EXPECT_EQ(sk->find_channel("a.rz"), -1);
  // Directions are unit vectors, offsets direction * length; the root sits at its position.
  EXPECT_DOUBLE_EQ(sk->bone(3).direction.z, 1.0);
  EXPECT_DOUBLE_EQ(sk->bone(3).offset.z, 4.0);
  EXPECT_DOUBLE_EQ(sk->bone(0).length, 0.0);
  EXPECT_DOUBLE_EQ(sk->root_position().y, 2.0);
  EXPECT_EQ(sk->bone(1).limits.size(), 2u);
  EXPECT_DOUBLE_EQ(sk->bone(1).limits[1].max, 20.0);
}

TEST(Skeleton, AxisMatrixAndItsInverse) {
  const auto sk = SkeletonBuilder::build(acclaim());
  const Bone& a = sk->bone(1);
  // axis 0 0 90: C = Rz(90) takes x to y.
  const Vec3 x_turned = a.axis_matrix * Vec3{1, 0, 0};
  EXPECT_NEAR(x_turned.x, 0, 1e-12);
  EXPECT_NEAR(x_turned.y, 1, 1e-12);
  const Vec3 back = a.axis_matrix_inv * x_turned;
  EXPECT_NEAR(back.x, 1, 1e-12);
  EXPECT_NEAR(back.y, 0, 1e-12);
}

TEST(Skeleton, RadianAxisAnglesAreKeptInDegrees) {
  RawSkeleton raw = acclaim();
  raw.units.angle = AngleUnit::radians;
  raw.bones[1].axis_degrees = Vec3{0, 0, std::acos(-1.0) / 2};
  const auto sk = SkeletonBuilder::build(raw);
  EXPECT_NEAR(sk->bone(1).axis_degrees.z, 90.0, 1e-12);
}

TEST(Skeleton, BvhJointsFromParentNames) {
  RawSkeleton raw;
  raw.convention = Convention::bvh;
  raw.has_root = true;
  raw.root = raw_bone("Hips", 2, {"tx", "ty", "tz", "rz", "rx", "ry"});
  raw.root.offset = Vec3{0, 9, 0};
  RawBone leg = raw_bone("Leg", 6, {"rz", "rx", "ry"});
  leg.parent = "Hips";
  leg.offset = Vec3{3, -4, 0};
  leg.end_site = Vec3{0, -1, 0};
  RawBone chest = raw_bone("Chest", 12, {"rz"});
  chest.parent = "Hips";
  chest.offset = Vec3{0, 5, 0};
  raw.bones = {leg, chest};
  const auto sk = SkeletonBuilder::build(raw);
  EXPECT_EQ(sk->convention(), Convention::bvh);
  ASSERT_EQ(sk->bone_count(), 3);
  EXPECT_EQ(sk->bone(1).name, "Leg");
  EXPECT_EQ(sk->bone(2).name, "Chest");
  EXPECT_EQ(sk->bone(0).children, (std::vector<int>{1, 2}));
  EXPECT_DOUBLE_EQ(sk->bone(1).length, 5.0);  // |(3, -4, 0)|
  EXPECT_DOUBLE_EQ(sk->bone(1).direction.x, 0.6);
  EXPECT_DOUBLE_EQ(sk->bone(1).direction.y, -0.8);
  ASSERT_TRUE(sk->bone(1).end_site.has_value());
  EXPECT_DOUBLE_EQ(sk->bone(1).end_site->y, -1.0);
  EXPECT_DOUBLE_EQ(sk->root_position().y, 9.0);
  EXPECT_EQ(sk->channel_names()[3], "Hips.rz");
  EXPECT_EQ(sk->channel_names()[6], "Leg.rz");
  EXPECT_EQ(sk->find_channel("Chest.rz"), 9);
  // A joint whose parent is unknown.
  raw.bones[1].parent = "Neck";
  try {
    SkeletonBuilder::build(raw);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.line(), 12);
    EXPECT_EQ(e.reason(), "joint 'Chest' has no parent");
  }
}

TEST(Skeleton, InvalidRawSkeletonsNameTheLine) {
  struct Case {
    const char* name;
    RawSkeleton raw;
    int line;
    const char* reason;
  };
  std::vector<Case> cases;
  auto add = [&](const char* name, int line, const char* reason, auto change) {
    RawSkeleton raw = acclaim();
    change(raw);
    cases.push_back({name, raw, line, reason});
  };
  add("no root", 0, "missing :root section", [](RawSkeleton& r) { r.has_root = false; });
  add("no hierarchy", 0, "missing :hierarchy section", [](RawSkeleton& r) {
    r.hierarchy.clear();
    r.hierarchy_line = 0;
  });
  add("duplicate name", 40, "duplicate bone name 'a'", [](RawSkeleton& r) { r.bones[2].name = "a"; });
  add("unnamed bone", 40, "bone without a name", [](RawSkeleton& r) { r.bones[2].name.clear(); });
  add("own parent", 51, "bone 'a' is its own parent", [](RawSkeleton& r) { r.hierarchy[1].children = {"a"}; });
  add("root as child", 51, "the root cannot be a child ('a root')",
      [](RawSkeleton& r) { r.hierarchy[1].children = {"root"}; });
  add("unknown parent", 51, "unknown bone 'z' in :hierarchy", [](RawSkeleton& r) { r.hierarchy[1].parent = "z"; });
  add("two parents", 52, "bone 'b' has two parents in :hierarchy", [](RawSkeleton& r) {
    r.hierarchy.push_back({"c", {"b"}, 52});
  });
  add("cycle", 52, "parent cycle involving bone 'a'", [](RawSkeleton& r) {
    r.hierarchy[0].children = {};
    r.hierarchy.push_back({"b", {"a"}, 52});
  });
  add("detached", 40, "bone 'b' is not connected to the root in :hierarchy",
      [](RawSkeleton& r) { r.hierarchy[1].children = {"c"}; });
  add("axis order", 30, "bone 'a': axis order 'XYX' is not a permutation of XYZ",
      [](RawSkeleton& r) { r.bones[1].axis_order = "XYX"; });
  add("negative length", 20, "bone 'c': negative length", [](RawSkeleton& r) { r.bones[0].length = -1; });
  add("zero direction", 20, "bone 'c': zero direction with non-zero length",
      [](RawSkeleton& r) { r.bones[0].direction = Vec3{}; });
  add("unknown DOF", 31, "bone 'a': unknown DOF 'rw'", [](RawSkeleton& r) { r.bones[1].dofs[1] = "rw"; });
  add("DOF twice", 31, "bone 'a': DOF 'rx' listed twice", [](RawSkeleton& r) { r.bones[1].dofs[1] = "rx"; });
  add("limit count", 30, "bone 'a': 1 limits for 2 DOF", [](RawSkeleton& r) { r.bones[1].limits.pop_back(); });
  add("limit order", 33, "bone 'a': limit minimum above maximum", [](RawSkeleton& r) {
    r.bones[1].limits[0] = {5, -5};
    r.bones[1].limits_line = 33;
  });
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    try {
      SkeletonBuilder::build(c.raw);
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_EQ(e.reason(), c.reason);
    }
  }
}

TEST(Skeleton, AcclaimAxisMatrixAppliesTheFirstLetterFirst) {
  // ZYX: Rz first, then Ry: x -Rz(90)-> y -Ry(90)-> y.
  const Vec3 v = acclaim_axis_matrix(Vec3{0, 90, 90}, "ZYX") * Vec3{1, 0, 0};
  EXPECT_NEAR(v.x, 0, 1e-12);
  EXPECT_NEAR(v.y, 1, 1e-12);
  EXPECT_NEAR(v.z, 0, 1e-12);
  // XYZ: Ry first: x -Ry(90)-> -z -Rz(90)-> -z.
  const Vec3 w = acclaim_axis_matrix(Vec3{0, 90, 90}, "XYZ") * Vec3{1, 0, 0};
  EXPECT_NEAR(w.z, -1, 1e-12);
}

}  // namespace
}  // namespace motiongen
