// The scene reader (assimp) on glTF files motiongen writes: the joints, the
// frames and the joint positions come back; files it cannot use are errors
// naming the file. (FBX and glTF written by Blender: interop.blender_fbx_gltf_in.)
#include "motiongen/scene/scene.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "mocap/temp_dir.h"
#include "motiongen/gltf/gltf.h"
#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/convert.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/fk.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/motion_file.h"
#include "support/test_data.h"

namespace motiongen::scene {
namespace {

TEST(SceneImport, GltfRoundTripKeepsJointPositions) {
  MOTIONGEN_REQUIRE_DATA();
  const auto sk = load_asf(test::data_path("cmu/35/35.asf"));
  const Clip clip = frame_range(load_amc(test::data_path("cmu/35/35_01.amc"), sk), 0, 60);
  test::TempDir dir;
  const std::string path = dir / "walk.glb";
  write_file_atomic(path, gltf::write_gltf(clip));
  const Clip back = load_scene(path);
  EXPECT_EQ(back.frames(), 60);
  EXPECT_DOUBLE_EQ(back.fps(), 120);
  EXPECT_EQ(back.skeleton()->convention(), Convention::bvh);
  ASSERT_EQ(back.skeleton()->bone_count(), 31);
  const Clip bvh = acclaim_to_bvh(clip);
  const JointPositions want = forward_kinematics(bvh), got = forward_kinematics(back);
  double worst = 0;
  for (int j = 0; j < bvh.skeleton()->bone_count(); ++j) {
    const int k = back.skeleton()->find_bone(bvh.skeleton()->bone(j).name);
    ASSERT_GE(k, 0) << bvh.skeleton()->bone(j).name;
    for (int f = 0; f < clip.frames(); ++f) worst = std::max(worst, norm(got.at(f, k) - want.at(f, j)));
  }
  EXPECT_LT(worst, 1e-4);
  // load_motion reads it once the readers are registered; a rate given resamples.
  register_scene_readers();
  EXPECT_EQ(load_motion(path).frames(), 60);
  LoadOptions at30;
  at30.fps = 30;
  EXPECT_EQ(load_motion(path, at30).frames(), 15);
}

TEST(SceneImport, ErrorsNameTheFile) {
  test::TempDir dir;
  const std::string bad = dir / "bad.glb";
  write_file_atomic(bad, "not a scene");
  try {
    load_scene(bad);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), bad);
    EXPECT_NE(e.reason().find("cannot read the scene"), std::string::npos) << e.reason();
  }
  MOTIONGEN_REQUIRE_DATA();
  const auto sk = load_asf(test::data_path("cmu/35/35.asf"));
  const Clip still = frame_range(load_amc(test::data_path("cmu/35/35_01.amc"), sk), 0, 0);
  const std::string empty = dir / "still.glb";
  write_file_atomic(empty, gltf::write_gltf(still));
  EXPECT_THROW(load_scene(empty), Error);
  EXPECT_TRUE(is_scene_extension("fbx"));
  EXPECT_FALSE(is_scene_extension("bvh"));
}

}  // namespace
}  // namespace motiongen::scene
