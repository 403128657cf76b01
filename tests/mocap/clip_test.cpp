#include "motiongen/mocap/clip.h"

#include <gtest/gtest.h>

#include <set>

#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/error.h"
#include "support/test_data.h"

namespace motiongen {
namespace {

Clip ramp(std::vector<std::string> names, int frames, double fps, float step) {
  std::vector<float> d;
  for (int f = 0; f < frames; ++f)
    for (std::size_t c = 0; c < names.size(); ++c) d.push_back(step * static_cast<float>(f) + static_cast<float>(c));
  return Clip(nullptr, std::move(names), fps, std::move(d));
}

TEST(Clip, SelectChannelsByName) {
  const Clip c = ramp({"a.rx", "a.tx", "b.ry"}, 4, 120, 1);
  const Clip s = select_channels(c, {"b.ry", "a.rx"});
  ASSERT_EQ(s.channels(), 2);
  EXPECT_FLOAT_EQ(s.at(3, 0), 5.0f);
  EXPECT_FLOAT_EQ(s.at(3, 1), 3.0f);
  EXPECT_THROW(select_channels(c, {"nope"}), Error);
}

TEST(Clip, FrameSpansMustLieInTheClip) {
  const Clip c = ramp({"a.rx"}, 10, 120, 1);
  EXPECT_NO_THROW(check_frame_span(c, 0, 9));
  EXPECT_NO_THROW(check_frame_span(c, 4, 4));
  EXPECT_THROW(check_frame_span(c, -1, 3), Error);
  EXPECT_THROW(check_frame_span(c, 5, 4), Error);
  try {
    check_frame_span(c, 8, 10);
    FAIL() << "no error for a span past the end";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "gap frames 9-11 are outside the clip's 10 frames");
  }
}

TEST(Clip, PaperFeatureSetIs59RotationalDof) {
  MOTIONGEN_REQUIRE_DATA();
  const auto sk = load_asf(test::data_path("cmu/35/35.asf"));
  const auto names = rotational_channel_names(*sk);
  EXPECT_EQ(sk->channel_count(), 62);
  EXPECT_EQ(names.size(), 59u);
  for (const std::string& n : names) EXPECT_NE(n.rfind("root.t", 0), 0u) << n;
  std::set<std::string> joints;
  for (const std::string& n : names) joints.insert(n.substr(0, n.find('.')));
  EXPECT_EQ(joints.size(), 29u);  // the paper's 29 joints (root included)
}

TEST(Clip, UnwrapRemovesHalfTurnJumpsOnRotationsOnly) {
  Clip c(nullptr, {"a.rx", "a.tx"}, 120, {170, 170, 179, 179, -178, -178, -170, -170});
  unwrap_angles(c);
  EXPECT_FLOAT_EQ(c.at(2, 0), 182.0f);
  EXPECT_FLOAT_EQ(c.at(3, 0), 190.0f);
  EXPECT_FLOAT_EQ(c.at(2, 1), -178.0f);  // translation untouched
}

TEST(Clip, WrapMedianShiftsWholeTurns) {
  Clip c(nullptr, {"a.rx"}, 120, {700, 710, 720, 730});
  wrap_median(c);
  EXPECT_FLOAT_EQ(c.at(0, 0), -20.0f);
  EXPECT_FLOAT_EQ(c.at(3, 0), 10.0f);
}

TEST(Clip, ResampleKeepsTimeSpanAndInterpolates) {
  const Clip c = ramp({"a.tx"}, 121, 120, 1);  // 1 s
  const Clip d = resample(c, 30);
  EXPECT_EQ(d.frames(), 31);
  EXPECT_DOUBLE_EQ(d.fps(), 30);
  EXPECT_FLOAT_EQ(d.at(1, 0), 4.0f);
  EXPECT_FLOAT_EQ(d.at(30, 0), 120.0f);
  const Clip u = resample(c, 240);
  EXPECT_EQ(u.frames(), 241);
  EXPECT_FLOAT_EQ(u.at(1, 0), 0.5f);
}

TEST(Clip, ResampleToAnAbsurdRateIsAnErrorNotAnOverflow) {
  const Clip c = ramp({"a.tx"}, 121, 120, 1);
  EXPECT_THROW(resample(c, 1e300), Error);
  EXPECT_THROW(resample(c, 1e10), Error);  // 1e10 frames: past an int
}

TEST(Clip, ResampleInterpolatesAnglesAcrossTheWrap) {
  Clip c(nullptr, {"a.ry"}, 2, {179, -179});
  const Clip d = resample(c, 4);
  ASSERT_EQ(d.frames(), 3);
  EXPECT_FLOAT_EQ(d.at(1, 0), 180.0f);
}

TEST(Clip, WindowsAreViewsWithoutCopies) {
  const Clip c = ramp({"a.tx", "b.tx"}, 10, 120, 1);
  const auto w = windows(c, 4, 3);
  ASSERT_EQ(w.size(), 3u);  // starts 0, 3, 6
  EXPECT_EQ(w[2].start, 6);
  EXPECT_EQ(w[2].row(0), c.row(6));
  EXPECT_FLOAT_EQ(w[1].at(1, 1), 5.0f);
  const auto whole = windows(c, 20, 5);
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_EQ(whole[0].frames, 10);
  EXPECT_THROW(c.window(8, 4), Error);
}

}  // namespace
}  // namespace motiongen
