// The frame-rate check on every shared gait clip: each CMU walk and run as
// recorded gives no warning, and the same clip with every other frame
// dropped but still read at 120 fps (what a 60-fps trial read at the listed
// 120 fps looks like) is flagged, except slow walks (twice as fast, they
// are a plausible walk) and clips too short for a stride to be measured.
#include "motiongen/mocap/gait.h"

#include <gtest/gtest.h>

#include "motiongen/mocap/motion_file.h"
#include "support/test_data.h"

namespace motiongen {
namespace {

Clip every_other_frame_at_the_same_rate(const Clip& c) {
  std::vector<float> d;
  for (int f = 0; f < c.frames(); f += 2) d.insert(d.end(), c.row(f), c.row(f) + c.channels());
  return Clip(c.skeleton(), c.channel_names(), c.fps(), d, c.angle_unit());
}

TEST(Gait, WalksAndRunsAsRecordedPassAndTwiceTooFastAreFlagged) {
  MOTIONGEN_REQUIRE_DATA();
  int clips = 0, checked = 0, flagged = 0, false_alarms = 0;
  for (const ManifestRow* row : test::rows_with_extension("amc")) {
    if (row->dataset != "CMU") continue;
    const std::string& s = row->style;
    if (s != "walk" && s != "slow walk" && s != "run" && s != "run/jog") continue;
    const Clip clip = load_motion(test::data_path(row->path));
    const Gait g = estimate_gait(clip);
    ++clips;
    if (!frame_rate_warning(clip).empty()) {
      ++false_alarms;
      ADD_FAILURE() << row->path << ": " << frame_rate_warning(clip) << " (stride " << g.stride_hz << " Hz, flight "
                    << g.flight_share << ")";
    }
    // A slow walk twice too fast is a plausible walk: not expected to be flagged.
    if (s == "slow walk" || !g.found) continue;
    ++checked;
    const Gait gf = estimate_gait(every_other_frame_at_the_same_rate(clip));
    const std::string fast = frame_rate_warning(every_other_frame_at_the_same_rate(clip));
    if (!fast.empty())
      ++flagged;
    else
      ADD_FAILURE() << row->path << " twice too fast is not flagged (as recorded: stride " << g.stride_hz
                    << " Hz, flight " << g.flight_share << "; fast " << gf.stride_hz << " Hz, flight "
                    << gf.flight_share << ")";
  }
  std::printf(
      "%d CMU walks and runs: %d false warnings as recorded; twice too fast, %d of the %d walks and runs with a "
      "measurable stride flagged\n",
      clips, false_alarms, flagged, checked);
  EXPECT_EQ(clips, 33);
  EXPECT_GE(checked, 20);
}

TEST(Gait, ClipsWithoutLegsOrSwingGiveNoEstimate) {
  MOTIONGEN_REQUIRE_DATA();
  const Clip clip = load_motion(test::data_path("cmu/35/35_01.amc"));
  EXPECT_TRUE(estimate_gait(clip).found);
  const Clip still = Clip::zeros(clip.skeleton(), 120, 400);
  EXPECT_FALSE(estimate_gait(still).found);
  EXPECT_EQ(frame_rate_warning(still), "");
}

}  // namespace
}  // namespace motiongen

namespace motiongen {
namespace {

TEST(Gait, NoSharedClipAsRecordedIsFlagged) {
  MOTIONGEN_REQUIRE_DATA();
  int clips = 0;
  for (const ManifestRow* row : test::rows_with_extension("amc")) {
    if (row->dataset != "CMU" && row->dataset != "HDM05") continue;
    const Clip clip = load_motion(test::data_path(row->path));
    EXPECT_EQ(frame_rate_warning(clip), "") << row->path << " (" << row->style << ")";
    ++clips;
  }
  EXPECT_EQ(clips, 277);
}

}  // namespace
}  // namespace motiongen
