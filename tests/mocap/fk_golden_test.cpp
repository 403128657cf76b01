// FK of a real CMU clip against values from an independent Python/numpy
// implementation of the CMU convention (tests/golden/make_fk_golden.py).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/fk.h"
#include "support/test_data.h"

namespace motiongen {
namespace {

TEST(FkGolden, MatchesIndependentNumpyReferenceOnCmu35_01) {
  MOTIONGEN_REQUIRE_DATA();
  const auto sk = load_asf(test::data_path("cmu/35/35.asf"));
  const JointPositions p = forward_kinematics(load_amc(test::data_path("cmu/35/35_01.amc"), sk));
  std::ifstream in(std::string(MOTIONGEN_SOURCE_DIR) + "/tests/golden/fk_35_01.tsv");
  ASSERT_TRUE(in) << "golden file missing";
  std::string line;
  int rows = 0;
  double worst = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("frame", 0) == 0) continue;
    std::istringstream ls(line);
    int frame;
    std::string bone;
    double x, y, z;
    ASSERT_TRUE(ls >> frame >> bone >> x >> y >> z) << line;
    const int b = sk->find_bone(bone);
    ASSERT_GE(b, 0) << bone;
    worst = std::max(worst, norm(p.at(frame, b) - Vec3{x, y, z}));
    ++rows;
  }
  EXPECT_EQ(rows, 4 * 31);
  // Float storage of the angles (~1e-7 relative) is the only difference.
  EXPECT_LT(worst, 1e-4) << "worst joint distance in skeleton units";
}

}  // namespace
}  // namespace motiongen
