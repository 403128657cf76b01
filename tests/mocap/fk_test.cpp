// Forward kinematics on small skeletons worked out by hand (rest pose, DOF,
// units, BVH End Sites, the point layout); the CMU golden values are in
// fk_golden_test.cpp, rotation order checks in convert_test.cpp.
#include "motiongen/mocap/fk.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mocap/small_files.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/bvh.h"
#include "motiongen/mocap/error.h"

namespace motiongen {
namespace {

const double kPi = std::acos(-1.0);

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::shared_ptr<const Skeleton> small() {
  static const auto sk = parse_asf(test::small_asf());
  return sk;
}

// Channels: root tx ty tz rx ry rz, thigh rx ry rz, shin rx.
Clip frames_of(const std::vector<std::vector<float>>& rows, AngleUnit unit = AngleUnit::degrees) {
  std::vector<float> data;
  for (const auto& r : rows) data.insert(data.end(), r.begin(), r.end());
  return Clip(small(), small()->channel_names(), 120, data, unit);
}

void expect_point(const JointPositions& p, int frame, int point, Vec3 want) {
  const Vec3 got = p.at(frame, point);
  EXPECT_NEAR(got.x, want.x, 1e-9) << p.names[static_cast<std::size_t>(point)] << " frame " << frame;
  EXPECT_NEAR(got.y, want.y, 1e-9) << p.names[static_cast<std::size_t>(point)] << " frame " << frame;
  EXPECT_NEAR(got.z, want.z, 1e-9) << p.names[static_cast<std::size_t>(point)] << " frame " << frame;
}

const char* kBvh = R"(HIERARCHY
ROOT Hips
{
	OFFSET 0 9 0
	CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
	JOINT Leg
	{
		OFFSET 1 0 0
		CHANNELS 1 Xrotation
		End Site
		{
			OFFSET 0 -4 0
		}
	}
}
MOTION
Frames: 2
Frame Time: 0.05
0 0 0 0 0 0 0
1 2 3 90 0 0 0
)";

TEST(ForwardKinematics, AcclaimRestPoseChainsTheBoneVectors) {
  const JointPositions p = forward_kinematics(Clip::zeros(small(), 120, 1));
  EXPECT_EQ(p.names, (std::vector<std::string>{"root", "thigh", "shin"}));
  EXPECT_EQ(p.parents, (std::vector<int>{-1, 0, 1}));
  EXPECT_EQ(p.bone_of_point, (std::vector<int>{0, 1, 2}));
  ASSERT_EQ(p.points, 3);
  expect_point(p, 0, 0, {0, 0, 0});
  expect_point(p, 0, 1, {0, -2, 0});  // direction (0,-1,0) * 2
  expect_point(p, 0, 2, {0, -5, 0});
  EXPECT_DOUBLE_EQ(rest_leg_length(*small()), 5.0);
}

TEST(ForwardKinematics, PointsAreFrameMajor) {
  const Clip c =
      frames_of({{0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, {1, 0, 0, 0, 0, 0, 0, 0, 0, 0}, {2, 5, 0, 0, 0, 0, 0, 0, 0, 0}});
  const JointPositions p = forward_kinematics(c);
  EXPECT_EQ(p.frames, 3);
  ASSERT_EQ(p.xyz.size(), 9u);
  for (int f = 0; f < 3; ++f)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(&p.at(f, k), &p.xyz[static_cast<std::size_t>(f * 3 + k)]);
  expect_point(p, 1, 2, {1, -5, 0});  // root translation moves every point
  expect_point(p, 2, 0, {2, 5, 0});
  // No frames: the layout without positions.
  const JointPositions none = forward_kinematics(Clip::zeros(small(), 120, 0));
  EXPECT_EQ(none.points, 3);
  EXPECT_EQ(none.frames, 0);
  EXPECT_TRUE(none.xyz.empty());
}

TEST(ForwardKinematics, RotationsTurnTheChildrenWithTheirParent) {
  // thigh rx 90: Rx(90) takes (0,-1,0) to (0,0,-1), the shin follows; shin
  // rx -90 undoes it for the shin alone.
  const JointPositions p =
      forward_kinematics(frames_of({{0, 0, 0, 0, 0, 0, 90, 0, 0, 0}, {0, 0, 0, 0, 0, 0, 90, 0, 0, -90}}));
  expect_point(p, 0, 1, {0, 0, -2});
  expect_point(p, 0, 2, {0, 0, -5});
  expect_point(p, 1, 1, {0, 0, -2});
  expect_point(p, 1, 2, {0, -3, -2});
  // The same angles in radians give the same positions.
  const float quarter = static_cast<float>(kPi / 2);
  const JointPositions r = forward_kinematics(frames_of(
      {{0, 0, 0, 0, 0, 0, quarter, 0, 0, 0}, {0, 0, 0, 0, 0, 0, quarter, 0, 0, -quarter}}, AngleUnit::radians));
  for (int f = 0; f < 2; ++f)
    for (int k = 0; k < 3; ++k) EXPECT_LT(norm(r.at(f, k) - p.at(f, k)), 1e-6);
}

TEST(ForwardKinematics, BoneLengthDofAddsToTheLength) {
  const auto sk = parse_asf(replaced(test::small_asf(), "dof rx\n", "dof rx l\n"));
  ASSERT_EQ(sk->channel_count(), 11);
  Clip c = Clip::zeros(sk, 120, 1);
  c.at(0, sk->find_channel("shin.l")) = 1.5f;
  const JointPositions p = forward_kinematics(c);
  expect_point(p, 0, 2, {0, -6.5, 0});
  EXPECT_DOUBLE_EQ(rest_leg_length(*sk), 5.0);  // the rest pose has every channel at zero
}

TEST(ForwardKinematics, BvhJointsThenEndSites) {
  const Clip c = parse_bvh(kBvh);
  const JointPositions p = forward_kinematics(c);
  EXPECT_EQ(p.names, (std::vector<std::string>{"Hips", "Leg", "Leg.end"}));
  EXPECT_EQ(p.parents, (std::vector<int>{-1, 0, 1}));
  EXPECT_EQ(p.bone_of_point, (std::vector<int>{0, 1, 1}));
  // Frame 0: the position channels (all 0) replace the root OFFSET (0 9 0).
  expect_point(p, 0, 0, {0, 0, 0});
  expect_point(p, 0, 1, {1, 0, 0});
  expect_point(p, 0, 2, {1, -4, 0});
  // Frame 1: root at (1,2,3), turned Rz(90): x -> y, -y -> x.
  expect_point(p, 1, 0, {1, 2, 3});
  expect_point(p, 1, 1, {1, 3, 3});
  expect_point(p, 1, 2, {5, 3, 3});
  EXPECT_DOUBLE_EQ(rest_leg_length(*c.skeleton()), 4.0);
}

TEST(ForwardKinematics, ErrorsForWrongLayoutsAndNoLegs) {
  const Clip some = select_channels(Clip::zeros(small(), 120, 2), {"thigh.rx", "shin.rx"});
  try {
    forward_kinematics(some);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.reason(), "forward kinematics needs every channel of the skeleton, in its order");
  }
  EXPECT_THROW(forward_kinematics(Clip(nullptr, {"a.rx"}, 120, {0})), Error);
  // Bones pointing up: nothing below the root.
  const auto up = parse_asf(replaced(replaced(test::small_asf(), "direction 0 -1 0", "direction 0 1 0"),
                                     "direction 0 -1 0", "direction 1 0 0"));
  try {
    rest_leg_length(*up);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.reason(),
              "no point of the skeleton's rest pose lies below its root: no leg length to scale root motion by");
  }
}

}  // namespace
}  // namespace motiongen
