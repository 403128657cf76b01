// Clip arrays (shapes, columns, values against FK and the rotation forms) and
// the .npy and CSV writers (header layout NumPy requires, exact payload).
#include "motiongen/mocap/arrays.h"

#include <gtest/gtest.h>

#include <cstring>

#include "mocap/small_files.h"
#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/fk.h"

namespace motiongen {
namespace {

Clip small_clip() {
  const auto sk = parse_asf(test::small_asf());
  return parse_amc(test::small_amc(3, 0.5), sk);
}

TEST(Arrays, ChannelsPositionsRotations) {
  const Clip clip = small_clip();
  const ClipArray ch = clip_array(clip, {ArrayContent::channels});
  ASSERT_EQ(ch.shape, (std::vector<std::size_t>{3, static_cast<std::size_t>(clip.channels())}));
  EXPECT_EQ(ch.columns, clip.channel_names());
  EXPECT_EQ(ch.values[4], clip.at(0, 4));
  const ClipArray pos = clip_array(clip, {ArrayContent::positions});
  const JointPositions p = forward_kinematics(clip);
  ASSERT_EQ(pos.shape, (std::vector<std::size_t>{3, static_cast<std::size_t>(p.points), 3}));
  EXPECT_EQ(pos.values[(2 * p.points + 1) * 3 + 2], p.at(2, 1).z);
  EXPECT_EQ(pos.columns[4], p.names[1] + ".y");
  EXPECT_EQ(pos.parents, p.parents);
  ArraySettings rs{ArrayContent::rotations, RotationForm::matrix, RotationSpace::world};
  const ClipArray rot = clip_array(clip, rs);
  ASSERT_EQ(rot.shape.size(), 4u);
  EXPECT_EQ(rot.shape[3], 3u);
  EXPECT_EQ(rot.columns[1], clip.skeleton()->bone(0).name + ".m01");
  rs.rotation = RotationForm::sixd;
  EXPECT_EQ(clip_array(clip, rs).shape.back(), 6u);
  EXPECT_THROW(array_content_from_name("angles"), Error);
}

TEST(Arrays, NpyHeaderAndPayload) {
  ClipArray a;
  a.shape = {2, 3};
  a.values = {1, 2, 3, 4, 5, 6.5};
  a.columns = {"a", "b", "c"};
  const std::string npy = npy_bytes(a);
  ASSERT_EQ(npy.compare(0, 6, "\x93NUMPY"), 0);
  EXPECT_EQ(npy[6], 1);
  EXPECT_EQ(npy[7], 0);
  const std::size_t header = static_cast<unsigned char>(npy[8]) | static_cast<unsigned char>(npy[9]) << 8;
  EXPECT_EQ((10 + header) % 64, 0u);  // the data starts aligned, as NumPy writes it
  const std::string dict = npy.substr(10, header);
  EXPECT_EQ(dict.rfind("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3), }", 0), 0u) << dict;
  EXPECT_EQ(dict.back(), '\n');
  ASSERT_EQ(npy.size(), 10 + header + 6 * 4);
  float last = 0;
  std::memcpy(&last, npy.data() + npy.size() - 4, 4);
  EXPECT_EQ(last, 6.5f);
  const std::string wide = npy_bytes(a, true);
  EXPECT_NE(wide.find("'<f8'"), std::string::npos);
  EXPECT_EQ(wide.size() % 16, (10 + header + 48) % 16);
  a.shape = {6};
  EXPECT_NE(npy_bytes(a).find("'shape': (6,)"), std::string::npos);
}

TEST(Arrays, Csv) {
  ClipArray a;
  a.shape = {2, 2};
  a.values = {1, 0.1, -2.5, 3e-8};
  a.columns = {"x", "y"};
  EXPECT_EQ(csv_text(a), "x,y\n1,0.100000001\n-2.5,2.99999989e-08\n");
  EXPECT_EQ(csv_text(a, true), "x,y\n1,0.10000000000000001\n-2.5,2.9999999999999997e-08\n");
}

}  // namespace
}  // namespace motiongen
