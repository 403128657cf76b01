// Rotation forms (round trips, edge angles) and joint rotations against the
// positions of forward kinematics on a real CMU clip and a BVH conversion.
#include "motiongen/mocap/rotations.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/convert.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/fk.h"
#include "support/test_data.h"

namespace motiongen {
namespace {

Mat3 random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  return matrix_from_quat({n(rng), n(rng), n(rng), n(rng)});
}

double max_diff(const Mat3& a, const Mat3& b) {
  double d = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) d = std::max(d, std::abs(a.m[i][j] - b.m[i][j]));
  return d;
}

TEST(Rotations, QuatAndExpmapRoundTrip) {
  std::mt19937 rng(7);
  for (int i = 0; i < 2000; ++i) {
    const Mat3 r = random_rotation(rng);
    const auto q = quat_from_matrix(r);
    EXPECT_GE(q[0], 0.0);
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-12);
    EXPECT_LT(max_diff(matrix_from_quat(q), r), 1e-12);
    const auto v = expmap_from_matrix(r);
    EXPECT_LE(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), kPi + 1e-12);
    EXPECT_LT(max_diff(matrix_from_expmap(v), r), 1e-12);
  }
}

TEST(Rotations, EdgeAngles) {
  // Identity, a tiny angle, exactly and nearly a half turn about each axis.
  for (int axis = 0; axis < 3; ++axis) {
    for (double angle : {0.0, 1e-9, 0.3, kPi - 1e-7, kPi}) {
      const Mat3 r = axis_rotation(axis, angle);
      const auto v = expmap_from_matrix(r);
      EXPECT_NEAR(std::abs(v[axis]), angle, 1e-9) << axis << " " << angle;
      EXPECT_LT(max_diff(matrix_from_expmap(v), r), 1e-9);
      EXPECT_LT(max_diff(matrix_from_quat(quat_from_matrix(r)), r), 1e-12);
    }
  }
  EXPECT_NEAR(expmap_from_matrix(axis_rotation(2, 0.5))[2], 0.5, 1e-15);
}

TEST(Rotations, NamesAndSizes) {
  EXPECT_EQ(rotation_form_from_name("6d"), RotationForm::sixd);
  EXPECT_EQ(rotation_form_name(RotationForm::quat), "quat");
  EXPECT_EQ(rotation_form_size(RotationForm::matrix), 9);
  EXPECT_EQ(rotation_space_from_name("world"), RotationSpace::world);
  EXPECT_THROW(rotation_form_from_name("euler"), Error);
  EXPECT_THROW(rotation_space_from_name("global"), Error);
}

// World rotations carry each Acclaim bone's rest vector to its segment in FK;
// local rotations compose to the world ones; the forms agree with the matrices.
TEST(Rotations, JointRotationsMatchForwardKinematics) {
  MOTIONGEN_REQUIRE_DATA();
  const auto sk = load_asf(test::data_path("cmu/35/35.asf"));
  const Clip clip = frame_range(load_amc(test::data_path("cmu/35/35_01.amc"), sk), 0, 40);
  const JointPositions p = forward_kinematics(clip);
  const std::vector<Mat3> world = joint_rotations(clip, RotationSpace::world);
  const std::vector<Mat3> local = joint_rotations(clip, RotationSpace::local);
  const int nb = sk->bone_count();
  ASSERT_EQ(world.size(), static_cast<std::size_t>(clip.frames() * nb));
  for (int f = 0; f < clip.frames(); ++f) {
    for (int b = 1; b < nb; ++b) {
      const Bone& bone = sk->bone(b);
      const Mat3& g = world[static_cast<std::size_t>(f * nb + b)];
      const Vec3 seg = p.at(f, b) - p.at(f, bone.parent);
      const Vec3 want = g * (bone.length * bone.direction);
      EXPECT_NEAR(norm(seg - want), 0.0, 1e-9) << bone.name << " frame " << f;
      const Mat3 composed =
          world[static_cast<std::size_t>(f * nb + bone.parent)] * local[static_cast<std::size_t>(f * nb + b)];
      EXPECT_LT(max_diff(composed, g), 1e-12) << bone.name;
    }
    EXPECT_LT(max_diff(local[static_cast<std::size_t>(f * nb)], world[static_cast<std::size_t>(f * nb)]), 1e-15);
  }
  const std::vector<float> quat = joint_rotations(clip, RotationSpace::local, RotationForm::quat);
  const std::vector<float> sixd = joint_rotations(clip, RotationSpace::local, RotationForm::sixd);
  ASSERT_EQ(quat.size(), world.size() * 4);
  for (std::size_t i = 0; i < local.size(); i += 37) {
    const Mat3 back = matrix_from_quat({quat[4 * i], quat[4 * i + 1], quat[4 * i + 2], quat[4 * i + 3]});
    EXPECT_LT(max_diff(back, local[i]), 1e-6);
    EXPECT_NEAR(sixd[6 * i + 3], local[i].m[0][1], 1e-7);  // second column starts at 3
  }
}

// The local rotations of a clip converted to BVH are those of the ASF clip
// (C R C^-1 is what acclaim_to_bvh writes per joint).
TEST(Rotations, LocalRotationsSurviveBvhConversion) {
  MOTIONGEN_REQUIRE_DATA();
  const auto sk = load_asf(test::data_path("cmu/35/35.asf"));
  const Clip clip = frame_range(load_amc(test::data_path("cmu/35/35_01.amc"), sk), 0, 10);
  const Clip bvh = acclaim_to_bvh(clip);
  const std::vector<Mat3> a = joint_rotations(clip, RotationSpace::world);
  const std::vector<Mat3> b = joint_rotations(bvh, RotationSpace::world);
  for (int f = 0; f < clip.frames(); ++f) {
    for (int j = 0; j < bvh.skeleton()->bone_count(); ++j) {
      const int bone = sk->find_bone(bvh.skeleton()->bone(j).name);
      if (bone < 0) continue;
      EXPECT_LT(max_diff(a[static_cast<std::size_t>(f * sk->bone_count() + bone)],
                         b[static_cast<std::size_t>(f * bvh.skeleton()->bone_count() + j)]),
                1e-5)
          << bvh.skeleton()->bone(j).name;
    }
  }
}

TEST(Rotations, NeedsTheFullLayout) {
  MOTIONGEN_REQUIRE_DATA();
  const auto sk = load_asf(test::data_path("cmu/35/35.asf"));
  const Clip clip = frame_range(load_amc(test::data_path("cmu/35/35_01.amc"), sk), 0, 3);
  EXPECT_THROW(joint_rotations(feature_channels(clip), RotationSpace::local), Error);
}

}  // namespace
}  // namespace motiongen
