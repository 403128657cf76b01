// glTF output read back with tinygltf: the node tree, the skin, the keys, and
// the joint positions the node transforms give against forward kinematics.
#include "motiongen/gltf/gltf.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cstring>

#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/convert.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/fk.h"
#include "motiongen/mocap/rotations.h"
#include "support/test_data.h"

namespace motiongen::gltf {
namespace {

const float* floats(const tinygltf::Model& m, int accessor) {
  const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(accessor)];
  const tinygltf::BufferView& v = m.bufferViews[static_cast<std::size_t>(a.bufferView)];
  return reinterpret_cast<const float*>(m.buffers[0].data.data() + v.byteOffset + a.byteOffset);
}

TEST(Gltf, JointsKeysAndPositionsMatchForwardKinematics) {
  MOTIONGEN_REQUIRE_DATA();
  const auto sk = load_asf(test::data_path("cmu/35/35.asf"));
  const Clip clip = frame_range(load_amc(test::data_path("cmu/35/35_01.amc"), sk), 0, 30);
  for (bool binary : {true, false}) {
    const std::string bytes = write_gltf(clip, {binary});
    tinygltf::TinyGLTF reader;
    tinygltf::Model m;
    std::string err, warn;
    const bool ok =
        binary ? reader.LoadBinaryFromMemory(&m, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                             static_cast<unsigned int>(bytes.size()))
               : reader.LoadASCIIFromString(&m, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()), "");
    ASSERT_TRUE(ok) << err;
    ASSERT_EQ(m.nodes.size(), 31u);
    ASSERT_EQ(m.skins.size(), 1u);
    EXPECT_EQ(m.skins[0].joints.size(), 31u);
    ASSERT_EQ(m.animations.size(), 1u);
    const tinygltf::Animation& anim = m.animations[0];
    const int keys = static_cast<int>(m.accessors[static_cast<std::size_t>(anim.samplers[0].input)].count);
    EXPECT_EQ(keys, 30);
    EXPECT_FLOAT_EQ(floats(m, anim.samplers[0].input)[29], static_cast<float>(29 / 120.0));

    // Pose each frame from the channels, compose the node transforms, compare with BVH FK.
    const Clip bvh = acclaim_to_bvh(clip);
    const JointPositions want = forward_kinematics(bvh);
    for (int f = 0; f < keys; f += 7) {
      std::vector<Mat3> rot(m.nodes.size());
      std::vector<Vec3> trans(m.nodes.size());
      for (std::size_t n = 0; n < m.nodes.size(); ++n)
        trans[n] = {m.nodes[n].translation[0], m.nodes[n].translation[1], m.nodes[n].translation[2]};
      for (const tinygltf::AnimationChannel& c : anim.channels) {
        const float* v = floats(m, anim.samplers[static_cast<std::size_t>(c.sampler)].output);
        const std::size_t n = static_cast<std::size_t>(c.target_node);
        if (c.target_path == "rotation") {
          const float* q = v + 4 * f;
          rot[n] = matrix_from_quat({q[3], q[0], q[1], q[2]});
        } else {
          trans[n] = {v[3 * f], v[3 * f + 1], v[3 * f + 2]};
        }
      }
      std::vector<Mat3> world_rot(m.nodes.size());
      std::vector<Vec3> world_pos(m.nodes.size());
      std::vector<int> parent(m.nodes.size(), -1);
      for (std::size_t n = 0; n < m.nodes.size(); ++n)
        for (int c : m.nodes[n].children) parent[static_cast<std::size_t>(c)] = static_cast<int>(n);
      for (std::size_t n = 0; n < m.nodes.size(); ++n) {  // parents come first
        const int p = parent[n];
        world_rot[n] = p < 0 ? rot[n] : world_rot[static_cast<std::size_t>(p)] * rot[n];
        world_pos[n] = p < 0
                           ? trans[n]
                           : world_pos[static_cast<std::size_t>(p)] + world_rot[static_cast<std::size_t>(p)] * trans[n];
        const int j = bvh.skeleton()->find_bone(m.nodes[n].name);
        ASSERT_GE(j, 0) << m.nodes[n].name;
        EXPECT_LT(norm(world_pos[n] - want.at(f, j)), 1e-4) << m.nodes[n].name << " frame " << f;
      }
    }
  }
}

TEST(Gltf, NeedsTheFullLayout) {
  MOTIONGEN_REQUIRE_DATA();
  const auto sk = load_asf(test::data_path("cmu/35/35.asf"));
  const Clip clip = frame_range(load_amc(test::data_path("cmu/35/35_01.amc"), sk), 0, 2);
  EXPECT_THROW(write_gltf(feature_channels(clip)), Error);
}

}  // namespace
}  // namespace motiongen::gltf
