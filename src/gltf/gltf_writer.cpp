#include <tiny_gltf.h>
#include <array>
#include <cstring>
#include <sstream>

#include "motiongen/gltf/gltf.h"
#include "motiongen/mocap/convert.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/rotations.h"

namespace motiongen::gltf {
namespace {

// Appends float data to the single buffer as its own view and accessor.
int add_accessor(tinygltf::Model& m, const std::vector<float>& data, int type, std::size_t count,
                 std::vector<double> min = {}, std::vector<double> max = {}) {
  tinygltf::Buffer& buffer = m.buffers[0];
  const std::size_t offset = buffer.data.size();
  buffer.data.resize(offset + data.size() * sizeof(float));
  std::memcpy(buffer.data.data() + offset, data.data(), data.size() * sizeof(float));
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = offset;
  view.byteLength = data.size() * sizeof(float);
  m.bufferViews.push_back(view);
  tinygltf::Accessor a;
  a.bufferView = static_cast<int>(m.bufferViews.size()) - 1;
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.count = count;
  a.type = type;
  a.minValues = std::move(min);
  a.maxValues = std::move(max);
  m.accessors.push_back(a);
  return static_cast<int>(m.accessors.size()) - 1;
}

}  // namespace

std::string write_gltf(const Clip& input, const GltfSettings& settings) {
  if (!input.skeleton() || !input.has_full_layout())
    throw Error("glTF output needs every channel of the skeleton, in its order");
  const Clip clip = input.skeleton()->convention() == Convention::bvh ? input : acclaim_to_bvh(input);
  const Skeleton& sk = *clip.skeleton();
  const int joints = sk.bone_count(), frames = clip.frames();

  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "motiongen";
  m.buffers.resize(1);

  // Joint nodes at their rest offsets; world rest positions for the bind matrices.
  std::vector<Vec3> rest(static_cast<std::size_t>(joints));
  for (int j = 0; j < joints; ++j) {
    const Bone& b = sk.bone(j);
    tinygltf::Node n;
    n.name = b.name;
    n.translation = {b.offset.x, b.offset.y, b.offset.z};
    for (int c : b.children) n.children.push_back(c);
    m.nodes.push_back(n);
    rest[static_cast<std::size_t>(j)] = b.parent < 0 ? b.offset : rest[static_cast<std::size_t>(b.parent)] + b.offset;
  }
  std::vector<float> ibm;
  for (const Vec3& p : rest) {
    const float column_major[16] = {1,
                                    0,
                                    0,
                                    0,
                                    0,
                                    1,
                                    0,
                                    0,
                                    0,
                                    0,
                                    1,
                                    0,
                                    static_cast<float>(-p.x),
                                    static_cast<float>(-p.y),
                                    static_cast<float>(-p.z),
                                    1};
    ibm.insert(ibm.end(), column_major, column_major + 16);
  }
  tinygltf::Skin skin;
  skin.name = sk.name().empty() ? "skeleton" : sk.name();
  for (int j = 0; j < joints; ++j) skin.joints.push_back(j);
  skin.skeleton = 0;
  skin.inverseBindMatrices = add_accessor(m, ibm, TINYGLTF_TYPE_MAT4, static_cast<std::size_t>(joints));
  m.skins.push_back(skin);
  tinygltf::Scene scene;
  scene.nodes = {0};
  m.scenes.push_back(scene);
  m.defaultScene = 0;

  if (frames > 0) {
    tinygltf::Animation anim;
    anim.name = "motion";
    std::vector<float> times(static_cast<std::size_t>(frames));
    for (int f = 0; f < frames; ++f) times[static_cast<std::size_t>(f)] = static_cast<float>(f / clip.fps());
    const int input_accessor =
        add_accessor(m, times, TINYGLTF_TYPE_SCALAR, times.size(), {times.front()}, {times.back()});
    const std::vector<Mat3> local = joint_rotations(clip, RotationSpace::local);
    const auto add_channel = [&](int node, const char* path, const std::vector<float>& values, int type) {
      tinygltf::AnimationSampler s;
      s.input = input_accessor;
      s.output = add_accessor(m, values, type, static_cast<std::size_t>(frames));
      s.interpolation = "LINEAR";
      anim.samplers.push_back(s);
      tinygltf::AnimationChannel c;
      c.sampler = static_cast<int>(anim.samplers.size()) - 1;
      c.target_node = node;
      c.target_path = path;
      anim.channels.push_back(c);
    };
    for (int j = 0; j < joints; ++j) {
      const Bone& b = sk.bone(j);
      bool rotates = false, translates = false;
      for (Dof d : b.dofs) rotates = rotates || is_rotation(d), translates = translates || is_translation(d);
      if (rotates) {
        std::vector<float> q;
        q.reserve(static_cast<std::size_t>(frames) * 4);
        std::array<double, 4> previous{1, 0, 0, 0};
        for (int f = 0; f < frames; ++f) {
          std::array<double, 4> r = quat_from_matrix(local[static_cast<std::size_t>(f) * joints + j]);
          // Keep neighbouring keys in one hemisphere so interpolation takes the short way.
          if (f > 0 && r[0] * previous[0] + r[1] * previous[1] + r[2] * previous[2] + r[3] * previous[3] < 0)
            for (double& v : r) v = -v;
          previous = r;
          q.insert(q.end(), {static_cast<float>(r[1]), static_cast<float>(r[2]), static_cast<float>(r[3]),
                             static_cast<float>(r[0])});
        }
        add_channel(j, "rotation", q, TINYGLTF_TYPE_VEC4);
      }
      if (translates) {
        // A position channel replaces that axis of the OFFSET (as the BVH reader's FK does).
        std::vector<float> t;
        t.reserve(static_cast<std::size_t>(frames) * 3);
        for (int f = 0; f < frames; ++f) {
          Vec3 at = b.offset;
          for (std::size_t d = 0; d < b.dofs.size(); ++d)
            if (is_translation(b.dofs[d])) at[dof_axis(b.dofs[d])] = clip.row(f)[b.first_channel + static_cast<int>(d)];
          t.insert(t.end(), {static_cast<float>(at.x), static_cast<float>(at.y), static_cast<float>(at.z)});
        }
        add_channel(j, "translation", t, TINYGLTF_TYPE_VEC3);
      }
    }
    m.animations.push_back(anim);
  }
  m.buffers[0].data.resize((m.buffers[0].data.size() + 3) / 4 * 4);

  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&m, out, !settings.binary, settings.binary))
    throw Error("glTF: the writer failed");
  return out.str();
}

}  // namespace motiongen::gltf
