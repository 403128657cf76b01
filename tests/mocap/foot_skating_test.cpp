// Foot skating: the feet of real walks and runs hardly slide while on the
// ground; the same clip with the body dragged along the floor is flagged by
// about the drag's speed.
#include "motiongen/mocap/foot_skating.h"

#include <gtest/gtest.h>

#include "motiongen/mocap/error.h"
#include "motiongen/mocap/fk.h"
#include "motiongen/mocap/motion_file.h"
#include "support/test_data.h"

namespace motiongen {
namespace {

// The clip with its root pulled along x at `speed` rest leg lengths per second.
Clip dragged(const Clip& c, double speed) {
  Clip out = c;
  const int tx = c.find_channel("root.tx");
  const double step = speed * rest_leg_length(*c.skeleton()) / c.fps();
  for (int f = 0; f < c.frames(); ++f) out.at(f, tx) = static_cast<float>(c.at(f, tx) + step * f);
  return out;
}

TEST(FootSkating, RealGaitsHardlySlideAndADraggedBodyDoes) {
  MOTIONGEN_REQUIRE_DATA();
  for (const char* path : {"cmu/35/35_01.amc", "cmu/02/02_01.amc", "cmu/09/09_01.amc"}) {
    SCOPED_TRACE(path);
    const Clip clip = load_motion(test::data_path(path));
    const FootSkating real = foot_skating(clip);
    ASSERT_TRUE(real.found);
    EXPECT_GT(real.contact_share, 0.05);
    // Near zero: a fifth of the speed the performer covers the ground at, or less.
    EXPECT_GT(real.travel, 1.0);
    EXPECT_LT(real.speed, 0.2 * real.travel) << real.speed << " vs " << real.travel;
    // Dragged sideways at one leg length per second: the planted feet slide by about that.
    const FootSkating slid = foot_skating(dragged(clip, 1.0));
    ASSERT_TRUE(slid.found);
    EXPECT_GT(slid.speed, real.speed + 0.6);
    EXPECT_LT(slid.speed, real.speed + 1.2);
  }
}

TEST(FootSkating, NeedsFeetAndFrames) {
  MOTIONGEN_REQUIRE_DATA();
  const Clip clip = load_motion(test::data_path("cmu/35/35_01.amc"));
  EXPECT_FALSE(foot_skating(frame_range(clip, 0, 1)).found);
  const Clip bare(nullptr, {"x"}, 120, std::vector<float>(10, 0.0f));
  EXPECT_FALSE(foot_skating(bare).found);
  FootSkatingSettings s;
  s.contact_height = 0;
  EXPECT_THROW(foot_skating(clip, s), Error);
}

}  // namespace
}  // namespace motiongen
