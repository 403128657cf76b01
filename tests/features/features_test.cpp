#include "motiongen/features/features.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/motion_file.h"
#include "support/test_data.h"

namespace motiongen::features {
namespace {

// The root's world rotation from its AMC channels (CMU: order rx ry rz, so
// R = Rz Ry Rx, orientation 0 0 0).
Mat3 cmu_root_rotation(const Clip& clip, int f) {
  const double rx = deg2rad(clip.at(f, clip.find_channel("root.rx")));
  const double ry = deg2rad(clip.at(f, clip.find_channel("root.ry")));
  const double rz = deg2rad(clip.at(f, clip.find_channel("root.rz")));
  return axis_rotation(2, rz) * axis_rotation(1, ry) * axis_rotation(0, rx);
}

double max_abs_difference(const Mat3& a, const Mat3& b) {
  double d = 0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(a.m[r][c] - b.m[r][c]));
  return d;
}

// 91_10 is a long slow walk with turns: its AMC root rx and rz jump between
// about 0 and about +-180 as the walker turns round.
class RootHeadingData : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!test::have_data()) return;  // every test skips (MOTIONGEN_REQUIRE_DATA)
    LoadOptions o;
    o.asf = test::data_path("cmu/35/35.asf");
    clip_ = new Clip(load_motion(test::data_path("cmu/91/91_10.amc"), o));
  }
  static void TearDownTestSuite() {
    delete clip_;
    clip_ = nullptr;
  }
  static Clip* clip_;
};
Clip* RootHeadingData::clip_ = nullptr;

TEST_F(RootHeadingData, SplitIsTheRootRotationWithSmallTiltWhereEulerAnglesFlip) {
  MOTIONGEN_REQUIRE_DATA();
  const Clip& clip = *clip_;
  const RootHeading split(*clip.skeleton());
  const int rx = clip.find_channel("root.rx");
  int flipped = 0;
  double max_tilt = 0, max_step = 0, previous = 0;
  for (int f = 0; f < clip.frames(); ++f) {
    const auto h = split.split(clip.row(f), clip.angle_unit(), previous);
    const Mat3 g = axis_rotation(1, deg2rad(h[0])) * axis_rotation(0, deg2rad(h[1])) * axis_rotation(2, deg2rad(h[2]));
    ASSERT_LT(max_abs_difference(g, cmu_root_rotation(clip, f)), 1e-9) << "frame " << f;
    if (std::abs(std::remainder(clip.at(f, rx), 360.0)) > 150) ++flipped;
    max_tilt = std::max({max_tilt, std::abs(h[1]), std::abs(h[2])});
    if (f > 0) max_step = std::max(max_step, std::abs(h[0] - previous));
    previous = h[0];
  }
  EXPECT_GT(flipped, clip.frames() / 4);  // the data really has the coupling
  EXPECT_LT(max_tilt, 30.0);              // an upright walker: small pitch and roll
  EXPECT_LT(max_step, 10.0);              // the heading is continuous
}

TEST_F(RootHeadingData, ComposeRestoresTheAmcAnglesNearTheGivenOnes) {
  MOTIONGEN_REQUIRE_DATA();
  const Clip& clip = *clip_;
  const RootHeading split(*clip.skeleton());
  const int ch[3] = {clip.find_channel("root.rx"), clip.find_channel("root.ry"), clip.find_channel("root.rz")};
  for (int f = 1; f < clip.frames(); f += 7) {
    const auto h = split.split(clip.row(f), clip.angle_unit());
    // Start from the previous frame's values: compose must land on this frame's.
    std::vector<float> row(clip.row(f - 1), clip.row(f - 1) + clip.channels());
    split.compose(h, row.data(), clip.angle_unit());
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(row[static_cast<std::size_t>(ch[k])], clip.at(f, ch[k]), 1e-3) << "frame " << f;
  }
}

// Rodrigues: the rotation by `angle` about the unit `axis`.
Mat3 axis_angle(Vec3 axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  const double x = axis.x, y = axis.y, z = axis.z;
  Mat3 r;
  r.m = {{{t * x * x + c, t * x * y - s * z, t * x * z + s * y},
          {t * x * y + s * z, t * y * y + c, t * y * z - s * x},
          {t * x * z - s * y, t * y * z + s * x, t * z * z + c}}};
  return r;
}

// The log map inverts Rodrigues for every axis, small angles and angles
// within 1e-4 of a half turn included (where the axis comes from the
// symmetric part: axes in the y-z plane once came back with a wrong sign).
TEST(RotationLog, InvertsAxisAngleUpToAHalfTurn) {
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  std::vector<Vec3> axes = {{0, 0.6, -0.8}, {0.6, 0, -0.8}, {0.6, -0.8, 0}, {1, 0, 0}, {0, 0, -1}};
  for (int i = 0; i < 40; ++i) {
    const Vec3 v{g(rng), g(rng), g(rng)};
    axes.push_back((1.0 / norm(v)) * v);
  }
  for (const Vec3& axis : axes)
    for (double angle : {1e-8, 0.3, 2.0, kPi - 1e-3, kPi - 5e-5, kPi - 1e-7}) {
      const Vec3 w = rotation_log(axis_angle(axis, angle));
      const Vec3 want = angle * axis;
      EXPECT_LT(norm(w - want), 1e-6) << "axis " << axis.x << " " << axis.y << " " << axis.z << " angle " << angle
                                      << ": got " << w.x << " " << w.y << " " << w.z;
    }
}

TEST(RootHeading, ARootWithoutThreeRotationsIsRefused) {
  RawSkeleton raw;
  raw.has_root = true;
  raw.root.name = "root";
  raw.root.dofs = {"TX", "TY", "TZ", "RY"};
  const auto sk = SkeletonBuilder::build(raw);
  EXPECT_THROW(RootHeading{*sk}, Error);
}

// A root with a leg hanging 10 units below it, a foot pointing forward and a
// neck pointing up: the rest pose's lowest point is 10 below the root.
std::string leg_asf(const char* leg_direction) {
  return std::string(
             ":version 1.10\n:name leg\n:units\n  length 1\n  angle deg\n:root\n   order TX TY TZ RX RY RZ\n"
             "   axis XYZ\n   position 0 0 0\n   orientation 0 0 0\n:bonedata\n"
             "  begin\n   id 1\n   name leg\n   direction ") +
         leg_direction +
         "\n   length 10\n   axis 0 0 0 XYZ\n   dof rx\n  end\n"
         "  begin\n   id 2\n   name foot\n   direction 0 0 1\n   length 3\n   axis 0 0 0 XYZ\n  end\n"
         "  begin\n   id 3\n   name neck\n   direction 0 1 0\n   length 4\n   axis 0 0 0 XYZ\n  end\n"
         ":hierarchy\n  begin\n    root leg neck\n    leg foot\n  end\n";
}

TEST(RootMotion, SpeedAndVerticalVelocityAreInLegLengthsPerSecond) {
  const auto sk = parse_asf(leg_asf("0 -1 0"));
  EXPECT_DOUBLE_EQ(rest_leg_length(*sk), 10.0);
  // 100 fps, a central difference over +-5 frames (one-sided at the ends).
  // Over the ground the root moves 0.15 units a frame along z and
  // accelerates along x (x = 0.01 f^2: 2 f units a second in the middle,
  // 5 at frame 0, 73 at frame 39, whose differences span frames 34-39); it
  // rises 0.1 a frame (1 leg length a second); the leg's own rotation does
  // not count.
  Clip clip = Clip::zeros(sk, 100, 40);
  for (int f = 0; f < clip.frames(); ++f) {
    clip.at(f, clip.find_channel("root.tx")) = 0.01f * f * f;
    clip.at(f, clip.find_channel("root.tz")) = -0.15f * f;
    clip.at(f, clip.find_channel("root.ty")) = 5 + 0.1f * f;
    clip.at(f, clip.find_channel("leg.rx")) = 30.0f * std::sin(0.3f * f);
  }
  const Clip m = root_motion(clip);
  ASSERT_EQ(m.channels(), 2);
  EXPECT_EQ(m.channel_names()[0], "root_motion.speed");
  EXPECT_EQ(m.channel_names()[1], "root_motion.vy");
  ASSERT_EQ(m.frames(), 40);
  for (int f = 5; f < 35; ++f) EXPECT_NEAR(m.at(f, 0), std::hypot(2.0 * f, 15.0) / 10, 1e-3) << "frame " << f;
  EXPECT_NEAR(m.at(0, 0), std::hypot(5.0, 15.0) / 10, 1e-3);
  EXPECT_NEAR(m.at(39, 0), std::hypot(73.0, 15.0) / 10, 1e-3);
  for (int f = 0; f < m.frames(); ++f) EXPECT_NEAR(m.at(f, 1), 1.0, 1e-4) << "frame " << f;
  // Appended after the features, frame for frame.
  const Clip both = concat_channels(extract(clip, Kind::euler), m);
  ASSERT_EQ(both.channels(), extract(clip, Kind::euler).channels() + 2);
  EXPECT_EQ(both.channel_names().back(), "root_motion.vy");
  EXPECT_FLOAT_EQ(both.at(7, both.channels() - 2), m.at(7, 0));
}

TEST(RootMotion, CmuWalkAndRunGoAtTheirKnownSpeeds) {
  MOTIONGEN_REQUIRE_DATA();
  // 35_01 walks at about 1.3 leg lengths a second, 09_01 runs at about 3.7
  // (the manifest reads both with 35.asf, whose root is 17.26 units above
  // the right foot's end in the rest pose: the y parts of rhipjoint, rfemur,
  // rtibia and rfoot's direction * length, -1.89 - 7.15 - 7.51 - 0.70; femur
  // and tibia are 15.3 units long).
  LoadOptions o;
  o.asf = test::data_path("cmu/35/35.asf");
  const Clip walk = load_motion(test::data_path("cmu/35/35_01.amc"), o);
  const Clip run = load_motion(test::data_path("cmu/09/09_01.amc"), o);
  auto median_speed = [](const Clip& c) {
    const Clip m = root_motion(c);
    std::vector<float> v;
    for (int f = 0; f < m.frames(); ++f) v.push_back(m.at(f, 0));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  EXPECT_NEAR(rest_leg_length(*walk.skeleton()), 17.258, 0.002);
  EXPECT_NEAR(median_speed(walk), 1.3, 0.1);
  EXPECT_NEAR(median_speed(run), 3.7, 0.15);
}

TEST(RootMotion, InvalidInputIsRefused) {
  {
    SCOPED_TRACE("nothing below the root in the rest pose");
    const auto sk = parse_asf(leg_asf("0 1 0"));
    EXPECT_THROW(rest_leg_length(*sk), Error);
    EXPECT_THROW(root_motion(Clip::zeros(sk, 100, 5)), Error);
  }
  {
    SCOPED_TRACE("no root translation channels");
    const auto sk = parse_asf(leg_asf("0 -1 0"));
    const Clip rotations = extract(Clip::zeros(sk, 100, 5), Kind::euler);
    try {
      root_motion(rotations);
      FAIL() << "no error";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("root.tx"), std::string::npos) << e.what();
    }
  }
  {
    SCOPED_TRACE("appending channels of another length");
    const auto sk = parse_asf(leg_asf("0 -1 0"));
    EXPECT_THROW(concat_channels(Clip::zeros(sk, 100, 5), root_motion(Clip::zeros(sk, 100, 6))), Error);
  }
}

}  // namespace
}  // namespace motiongen::features
