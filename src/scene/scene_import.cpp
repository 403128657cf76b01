#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <set>

#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/math.h"
#include "motiongen/mocap/motion_file.h"
#include "motiongen/mocap/skeleton.h"
#include "motiongen/scene/scene.h"

namespace motiongen::scene {

bool is_scene_extension(const std::string& ext) {
  return ext == "fbx" || ext == "glb" || ext == "gltf" || ext == "dae";
}

void register_scene_readers() {
  for (const char* ext : {"fbx", "glb", "gltf", "dae"})
    register_motion_reader(ext, [](const std::string& path, const LoadOptions& options) {
      SceneOptions s;
      if (options.fps) s.fps = *options.fps;
      return load_scene(path, s);
    });
}

namespace {

// A 4 x 4 transform as rotation-scale (3 x 3) and translation, in double.
struct Affine {
  Mat3 m;  // rotation times scale
  Vec3 t;
};

Affine operator*(const Affine& a, const Affine& b) { return {a.m * b.m, a.t + a.m * b.t}; }

Affine from_ai(const aiMatrix4x4& x) {
  Affine a;
  a.m.m = {{{x.a1, x.a2, x.a3}, {x.b1, x.b2, x.b3}, {x.c1, x.c2, x.c3}}};
  a.t = {x.a4, x.b4, x.c4};
  return a;
}

Affine from_trs(const aiVector3D& t, const aiQuaternion& q, const aiVector3D& s) {
  aiMatrix4x4 m(s, q, t);
  return from_ai(m);
}

// The last key at or before t (the first when t comes before them all).
template <class Key>
std::size_t key_before(const Key* keys, unsigned n, double t) {
  const Key* after = std::upper_bound(keys, keys + n, t, [](double time, const Key& k) { return time < k.mTime; });
  return after == keys ? 0 : static_cast<std::size_t>(after - keys - 1);
}

aiVector3D lerp_keys(const aiVectorKey* keys, unsigned n, double t, const aiVector3D& fallback) {
  if (n == 0) return fallback;
  const std::size_t i = key_before(keys, n, t);
  if (i + 1 >= n || t <= keys[i].mTime) return keys[i].mValue;
  const double u = (t - keys[i].mTime) / (keys[i + 1].mTime - keys[i].mTime);
  return keys[i].mValue + static_cast<float>(u) * (keys[i + 1].mValue - keys[i].mValue);
}

aiQuaternion slerp_keys(const aiQuatKey* keys, unsigned n, double t, const aiQuaternion& fallback) {
  if (n == 0) return fallback;
  const std::size_t i = key_before(keys, n, t);
  if (i + 1 >= n || t <= keys[i].mTime) return keys[i].mValue;
  const double u = (t - keys[i].mTime) / (keys[i + 1].mTime - keys[i].mTime);
  aiQuaternion out;
  aiQuaternion::Interpolate(out, keys[i].mValue, keys[i + 1].mValue, static_cast<float>(u));
  return out.Normalize();
}

// The rotation of a rotation-scale matrix (columns divided by their lengths);
// throws when the scale is not uniform.
Mat3 rotation_of(const Mat3& m, const std::string& node, const std::string& path) {
  double len[3];
  for (int c = 0; c < 3; ++c) len[c] = std::sqrt(m.m[0][c] * m.m[0][c] + m.m[1][c] * m.m[1][c] + m.m[2][c] * m.m[2][c]);
  const double mean = (len[0] + len[1] + len[2]) / 3;
  if (!(mean > 0) || std::abs(len[0] - mean) > 1e-3 * mean || std::abs(len[1] - mean) > 1e-3 * mean ||
      std::abs(len[2] - mean) > 1e-3 * mean)
    throw Error("node '" + node + "' is scaled unevenly (not supported)", path);
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 3; ++c) r.m[i][c] = m.m[i][c] / len[c];
  return r;
}

struct Scene {
  const aiScene* scene = nullptr;
  const aiAnimation* anim = nullptr;
  std::map<const aiNode*, const aiNodeAnim*> channel;

  Affine local(const aiNode* n, double t, bool animated) const {
    const auto it = channel.find(n);
    if (!animated || it == channel.end()) return from_ai(n->mTransformation);
    aiVector3D s0, p0;
    aiQuaternion q0;
    n->mTransformation.Decompose(s0, q0, p0);
    const aiNodeAnim* c = it->second;
    return from_trs(lerp_keys(c->mPositionKeys, c->mNumPositionKeys, t, p0),
                    slerp_keys(c->mRotationKeys, c->mNumRotationKeys, t, q0),
                    lerp_keys(c->mScalingKeys, c->mNumScalingKeys, t, s0));
  }
  Affine world(const aiNode* n, double t, bool animated) const {
    Affine w = local(n, t, animated);
    for (const aiNode* p = n->mParent; p; p = p->mParent) w = local(p, t, animated) * w;
    return w;
  }
};

bool holds_still(const aiNodeAnim* c) {
  if (!c) return true;
  const auto same_v = [](const aiVectorKey* k, unsigned n) {
    for (unsigned i = 1; i < n; ++i)
      if ((k[i].mValue - k[0].mValue).Length() > 1e-6f) return false;
    return true;
  };
  for (unsigned i = 1; i < c->mNumRotationKeys; ++i) {
    const aiQuaternion& a = c->mRotationKeys[0].mValue;
    const aiQuaternion& b = c->mRotationKeys[i].mValue;
    if (std::abs(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z) < 1 - 1e-9) return false;
  }
  return same_v(c->mPositionKeys, c->mNumPositionKeys) && same_v(c->mScalingKeys, c->mNumScalingKeys);
}

}  // namespace

Clip load_scene(const std::string& path, const SceneOptions& options) {
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);  // no $AssimpFbx$ helper nodes
  const aiScene* ai = importer.ReadFile(path, aiProcess_ValidateDataStructure);
  if (!ai || !ai->mRootNode) throw Error(std::string("cannot read the scene: ") + importer.GetErrorString(), path);
  if (ai->mNumAnimations == 0) throw Error("the file holds no animation", path);
  if (options.animation < 0 || options.animation >= static_cast<int>(ai->mNumAnimations))
    throw Error("animation " + std::to_string(options.animation) + " is not in the file (it has " +
                    std::to_string(ai->mNumAnimations) + ")",
                path);
  Scene sc;
  sc.scene = ai;
  sc.anim = ai->mAnimations[options.animation];
  std::vector<const aiNode*> animated;
  for (unsigned c = 0; c < sc.anim->mNumChannels; ++c) {
    const aiNodeAnim* ch = sc.anim->mChannels[c];
    const aiNode* n = ai->mRootNode->FindNode(ch->mNodeName);
    if (!n) continue;
    sc.channel[n] = ch;
    animated.push_back(n);
  }
  if (animated.empty()) throw Error("the animation moves no node of the scene", path);

  // The lowest node above every animated node, and the joints below it.
  const auto ancestors = [](const aiNode* n) {
    std::vector<const aiNode*> up;
    for (; n; n = n->mParent) up.push_back(n);
    std::reverse(up.begin(), up.end());
    return up;
  };
  std::vector<const aiNode*> common = ancestors(animated.front());
  for (const aiNode* n : animated) {
    const std::vector<const aiNode*> a = ancestors(n);
    std::size_t k = 0;
    while (k < common.size() && k < a.size() && common[k] == a[k]) ++k;
    common.resize(k);
  }
  std::set<const aiNode*> joints;
  for (const aiNode* n : animated)
    for (const aiNode* p = n; p && p != common.back(); p = p->mParent) joints.insert(p);
  const aiNode* root = common.back();
  joints.insert(root);
  const auto joint_children = [&](const aiNode* n) {
    std::vector<const aiNode*> out;
    for (unsigned i = 0; i < n->mNumChildren; ++i)
      if (joints.count(n->mChildren[i])) out.push_back(n->mChildren[i]);
    return out;
  };
  while (holds_still(sc.channel.count(root) ? sc.channel.at(root) : nullptr) && joint_children(root).size() == 1) {
    joints.erase(root);
    root = joint_children(root).front();
  }
  std::vector<const aiNode*> order;  // parents first
  std::vector<int> parent;
  std::vector<const aiNode*> stack = {root};
  std::map<const aiNode*, int> index;
  while (!stack.empty()) {
    const aiNode* n = stack.back();
    stack.pop_back();
    index[n] = static_cast<int>(order.size());
    order.push_back(n);
    parent.push_back(n == root ? -1 : index.at(n->mParent));
    const std::vector<const aiNode*> kids = joint_children(n);
    for (auto it = kids.rbegin(); it != kids.rend(); ++it) stack.push_back(*it);
  }

  // Frame times: from the first key to the last, at the keys' rate.
  const double tps = sc.anim->mTicksPerSecond > 0 ? sc.anim->mTicksPerSecond : 25.0;
  // Every kind of key counts; the spacing is the densest channel's mean spacing
  // (first to last key over the gaps: float rounding of single times averages out).
  double t0 = std::numeric_limits<double>::infinity(), t1 = -t0, spacing = 0;
  const auto span = [&](double first, double last, unsigned n) {
    t0 = std::min(t0, first);
    t1 = std::max(t1, last);
    if (n > 1 && last > first) {
      const double mean = (last - first) / (n - 1);
      spacing = spacing > 0 ? std::min(spacing, mean) : mean;
    }
  };
  for (const auto& [node, ch] : sc.channel) {
    if (ch->mNumRotationKeys)
      span(ch->mRotationKeys[0].mTime, ch->mRotationKeys[ch->mNumRotationKeys - 1].mTime, ch->mNumRotationKeys);
    if (ch->mNumPositionKeys)
      span(ch->mPositionKeys[0].mTime, ch->mPositionKeys[ch->mNumPositionKeys - 1].mTime, ch->mNumPositionKeys);
    if (ch->mNumScalingKeys)
      span(ch->mScalingKeys[0].mTime, ch->mScalingKeys[ch->mNumScalingKeys - 1].mTime, ch->mNumScalingKeys);
  }
  if (!std::isfinite(t0)) t0 = t1 = 0;
  // Without a rate given, the frames are the keys (sampled at their spacing);
  // the rate is that spacing's, a whole number when within float rounding of one.
  double fps = options.fps, step = 0;  // step: ticks between frames
  int frames = 1;
  if (fps <= 0 && spacing > 0) {
    step = spacing;
    fps = tps / spacing;
    if (std::abs(fps - std::round(fps)) < 1e-4 * fps) fps = std::round(fps), step = tps / fps;  // exact key times
    frames = 1 + static_cast<int>(std::lround((t1 - t0) / step));
  } else {
    if (fps <= 0) fps = 30;  // a single key: one frame
    step = tps / fps;
    frames = 1 + static_cast<int>(std::floor((t1 - t0) / step + 1e-3));  // key times are float
  }

  // Rest and per-frame world transforms; offsets and rotations relative to the rest.
  const int nj = static_cast<int>(order.size());
  std::vector<Affine> rest(static_cast<std::size_t>(nj));
  std::vector<Mat3> rest_rot(static_cast<std::size_t>(nj));
  for (int j = 0; j < nj; ++j) {
    rest[static_cast<std::size_t>(j)] = sc.world(order[static_cast<std::size_t>(j)], 0, false);
    rest_rot[static_cast<std::size_t>(j)] =
        rotation_of(rest[static_cast<std::size_t>(j)].m, order[static_cast<std::size_t>(j)]->mName.C_Str(), path);
  }
  RawSkeleton raw;
  raw.convention = Convention::bvh;
  raw.name = order.front()->mName.C_Str();
  raw.has_root = true;
  for (int j = 0; j < nj; ++j) {
    RawBone b;
    b.name = order[static_cast<std::size_t>(j)]->mName.C_Str();
    const int p = parent[static_cast<std::size_t>(j)];
    b.offset = p < 0 ? rest[0].t : rest[static_cast<std::size_t>(j)].t - rest[static_cast<std::size_t>(p)].t;
    b.dofs = p < 0 ? std::vector<std::string>{"tx", "ty", "tz", "rz", "rx", "ry"}
                   : std::vector<std::string>{"rz", "rx", "ry"};
    if (p >= 0) b.parent = order[static_cast<std::size_t>(p)]->mName.C_Str();
    if (p < 0)
      raw.root = b;
    else
      raw.bones.push_back(b);
  }
  std::shared_ptr<const Skeleton> skeleton;
  try {
    skeleton = SkeletonBuilder::build(raw);
  } catch (const Error& e) {
    throw Error(e.reason(), path);
  }
  // The builder keeps the parents-first order we gave; map its bones to our joints by name.
  std::vector<int> joint_of(static_cast<std::size_t>(skeleton->bone_count()));
  for (int b = 0; b < skeleton->bone_count(); ++b) {
    const std::string& name = skeleton->bone(b).name;
    for (int j = 0; j < nj; ++j)
      if (name == order[static_cast<std::size_t>(j)]->mName.C_Str()) joint_of[static_cast<std::size_t>(b)] = j;
  }

  std::vector<float> data;
  data.reserve(static_cast<std::size_t>(frames) * static_cast<std::size_t>(skeleton->channel_count()));
  std::vector<std::array<double, 3>> near(static_cast<std::size_t>(nj), std::array<double, 3>{0, 0, 0});
  std::vector<Mat3> relative(static_cast<std::size_t>(nj));
  std::vector<Vec3> position(static_cast<std::size_t>(nj));
  std::vector<Affine> world(static_cast<std::size_t>(nj));
  for (int f = 0; f < frames; ++f) {
    const double t = t0 + f * step;
    for (int j = 0; j < nj; ++j) {  // parents first: one local transform per joint
      const aiNode* node = order[static_cast<std::size_t>(j)];
      const int pj = parent[static_cast<std::size_t>(j)];
      world[static_cast<std::size_t>(j)] =
          pj < 0 ? sc.world(node, t, true) : world[static_cast<std::size_t>(pj)] * sc.local(node, t, true);
      const Affine& w = world[static_cast<std::size_t>(j)];
      const Mat3 r = rotation_of(w.m, order[static_cast<std::size_t>(j)]->mName.C_Str(), path);
      relative[static_cast<std::size_t>(j)] = r * rest_rot[static_cast<std::size_t>(j)].transposed();
      position[static_cast<std::size_t>(j)] = w.t;
    }
    for (int b = 0; b < skeleton->bone_count(); ++b) {
      const int j = joint_of[static_cast<std::size_t>(b)];
      const int p = parent[static_cast<std::size_t>(j)];
      const Mat3 local =
          p < 0 ? relative[static_cast<std::size_t>(j)]
                : relative[static_cast<std::size_t>(p)].transposed() * relative[static_cast<std::size_t>(j)];
      // Zrotation Xrotation Yrotation: R = Rz * Rx * Ry.
      const std::array<double, 3> e = euler_from_matrix(local, {2, 0, 1}, near[static_cast<std::size_t>(j)]);
      near[static_cast<std::size_t>(j)] = e;
      if (p < 0) {
        const Vec3& q = position[static_cast<std::size_t>(j)];
        data.insert(data.end(), {static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z)});
      }
      data.insert(data.end(), {static_cast<float>(e[0]), static_cast<float>(e[1]), static_cast<float>(e[2])});
    }
  }
  return Clip(skeleton, skeleton->channel_names(), fps, std::move(data));
}

}  // namespace motiongen::scene
