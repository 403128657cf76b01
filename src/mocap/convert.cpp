#include "motiongen/mocap/convert.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_set>

#include "motiongen/mocap/error.h"
#include "motiongen/mocap/fk.h"

namespace motiongen {

Clip acclaim_to_bvh(const Clip& clip) {
  if (!clip.skeleton() || !clip.has_full_layout()) throw Error("conversion needs a clip with its full skeleton layout");
  const Skeleton& sk = *clip.skeleton();
  if (sk.convention() != Convention::acclaim) throw Error("acclaim_to_bvh needs an ASF skeleton");

  RawSkeleton raw;
  raw.convention = Convention::bvh;
  raw.name = sk.name();
  raw.has_root = true;
  bool root_translates = false, root_rotates = false;
  std::vector<char> rotates(static_cast<std::size_t>(sk.bone_count()), 0);
  for (int b = 0; b < sk.bone_count(); ++b) {
    const Bone& bone = sk.bone(b);
    for (Dof d : bone.dofs) {
      if (is_rotation(d))
        rotates[static_cast<std::size_t>(b)] = 1;
      else if (b == 0 && is_translation(d))
        root_translates = true;
      else
        throw Error("bone '" + bone.name + "' has a '" + std::string(dof_name(d)) +
                    "' DOF; BVH conversion supports translation on the root only");
    }
    if (b == 0) root_rotates = rotates[0] != 0;
    RawBone j;
    j.name = bone.name;
    if (b == 0) {
      j.offset = bone.offset;
      if (root_translates) j.dofs = {"tx", "ty", "tz"};
    } else {
      const Bone& parent = sk.bone(bone.parent);
      j.offset = bone.parent == 0 ? Vec3{} : parent.offset;
      j.parent = parent.name;
    }
    if (rotates[static_cast<std::size_t>(b)]) {
      j.dofs.push_back("rz");
      j.dofs.push_back("ry");
      j.dofs.push_back("rx");
    }
    if (bone.children.empty() && b != 0) j.end_site = bone.offset;
    if (b == 0)
      raw.root = std::move(j);
    else
      raw.bones.push_back(std::move(j));
  }
  (void)root_rotates;
  auto bvh = SkeletonBuilder::build(raw);

  const double to_rad = clip.angle_unit() == AngleUnit::degrees ? deg2rad(1.0) : 1.0;
  std::vector<float> values(static_cast<std::size_t>(clip.frames()) * static_cast<std::size_t>(bvh->channel_count()));
  std::vector<std::array<double, 3>> previous(static_cast<std::size_t>(sk.bone_count()), {0, 0, 0});
  for (int f = 0; f < clip.frames(); ++f) {
    const float* in = clip.row(f);
    float* out = values.data() + static_cast<std::size_t>(f) * static_cast<std::size_t>(bvh->channel_count());
    for (int b = 0; b < sk.bone_count(); ++b) {
      const Bone& bone = sk.bone(b);
      const Bone& joint = bvh->bone(b);  // same order: both parent-sorted in file order
      Mat3 local = Mat3::identity();
      Vec3 t{};
      for (std::size_t d = 0; d < bone.dofs.size(); ++d) {
        const double v = in[static_cast<std::size_t>(bone.first_channel) + d];
        if (is_rotation(bone.dofs[d]))
          local = axis_rotation(dof_axis(bone.dofs[d]), v * to_rad) * local;
        else
          t[dof_axis(bone.dofs[d])] += v;
      }
      int c = joint.first_channel;
      if (b == 0 && root_translates) {  // BVH root channels: the absolute position
        for (int i = 0; i < 3; ++i) out[c++] = static_cast<float>(bone.offset[i] + t[i]);
      }
      if (!rotates[static_cast<std::size_t>(b)]) continue;
      const Mat3 m = bone.axis_matrix * local * bone.axis_matrix_inv;
      auto& prev = previous[static_cast<std::size_t>(b)];
      prev = euler_from_matrix(m, {2, 1, 0}, prev);
      for (int i = 0; i < 3; ++i) out[c++] = static_cast<float>(prev[static_cast<std::size_t>(i)]);
    }
  }
  return Clip(bvh, bvh->channel_names(), clip.fps(), std::move(values), AngleUnit::degrees);
}

namespace {

struct Segment {
  Vec3 offset;
  std::vector<int> joints;  // member joints ending this segment
  bool end_site = false;
};

bool same(Vec3 a, Vec3 b) { return norm(a - b) <= 1e-9 * (1.0 + norm(a)); }

}  // namespace

Clip bvh_to_acclaim(const Clip& clip) {
  if (!clip.skeleton() || !clip.has_full_layout()) throw Error("conversion needs a clip with its full skeleton layout");
  const Skeleton& sk = *clip.skeleton();
  if (sk.convention() != Convention::bvh) throw Error("bvh_to_acclaim needs a BVH skeleton");
  for (int b = 1; b < sk.bone_count(); ++b)
    for (Dof d : sk.bone(b).dofs)
      if (!is_rotation(d))
        throw Error("joint '" + sk.bone(b).name +
                    "' has position channels; AMC conversion supports them on the root only");

  RawSkeleton raw;
  raw.convention = Convention::acclaim;
  raw.name = sk.name().empty() ? "motiongen" : sk.name();
  raw.version = "1.10";
  raw.units.length = 1.0;
  raw.units.angle = AngleUnit::degrees;
  raw.has_root = true;
  raw.hierarchy_line = 1;
  raw.root.name = "root";
  // BVH root position channels replace those axes of the OFFSET; the ASF root
  // position keeps only the axes without a channel.
  raw.root.offset = sk.bone(0).offset;
  for (Dof d : sk.bone(0).dofs)
    if (is_translation(d)) (*raw.root.offset)[dof_axis(d)] = 0.0;

  // Source BVH channel of each AMC channel, in the order the ASF bones list them.
  std::vector<int> root_source;
  for (std::size_t d = 0; d < sk.bone(0).dofs.size(); ++d)
    if (is_translation(sk.bone(0).dofs[d])) {
      raw.root.dofs.push_back(std::string(1, static_cast<char>('t')) +
                              static_cast<char>('x' + dof_axis(sk.bone(0).dofs[d])));
      root_source.push_back(static_cast<int>(d));
    }
  for (std::size_t d = sk.bone(0).dofs.size(); d-- > 0;)
    if (is_rotation(sk.bone(0).dofs[d])) {
      raw.root.dofs.emplace_back(dof_name(sk.bone(0).dofs[d]));
      root_source.push_back(static_cast<int>(d));
    }

  std::unordered_set<std::string> used{"root"};
  auto unique = [&](std::string name) {
    std::string n = name;
    for (int k = 2; used.count(n); ++k) n = name + "_" + std::to_string(k);
    used.insert(n);
    return n;
  };
  std::vector<std::string> incoming(static_cast<std::size_t>(sk.bone_count()), "root");
  std::vector<std::vector<int>> bone_sources;  // per raw bone: BVH channel indices
  std::unordered_map<std::string, std::vector<std::string>> children_of;
  std::vector<std::string> parent_order;
  for (int p = 0; p < sk.bone_count(); ++p) {
    const Bone& joint = sk.bone(p);
    std::vector<Segment> segments;
    auto add = [&](Vec3 off, int member) {
      for (Segment& s : segments)
        if (same(s.offset, off)) {
          if (member >= 0)
            s.joints.push_back(member);
          else
            s.end_site = true;
          return;
        }
      Segment s;
      s.offset = off;
      if (member >= 0)
        s.joints.push_back(member);
      else
        s.end_site = true;
      segments.push_back(std::move(s));
    };
    for (int c : joint.children) add(sk.bone(c).offset, c);
    if (joint.end_site) add(*joint.end_site, -1);
    for (const Segment& s : segments) {
      if (p == 0 && norm(s.offset) == 0) continue;  // children at the root itself
      std::string name;
      if (segments.size() == 1 && p != 0)
        name = joint.name;
      else
        name = joint.name + "_" + (s.joints.empty() ? std::string("end") : sk.bone(s.joints[0]).name);
      name = unique(name);
      RawBone b;
      b.name = name;
      b.id = static_cast<int>(raw.bones.size()) + 1;
      const double len = norm(s.offset);
      b.length = len;
      b.direction = len > 0 ? (1.0 / len) * s.offset : Vec3{};
      std::vector<int> src;
      if (p != 0)
        for (std::size_t d = joint.dofs.size(); d-- > 0;) {
          b.dofs.emplace_back(dof_name(joint.dofs[d]));
          src.push_back(joint.first_channel + static_cast<int>(d));
        }
      const std::string& parent = incoming[static_cast<std::size_t>(p)];
      if (!children_of.count(parent)) parent_order.push_back(parent);
      children_of[parent].push_back(name);
      for (int m : s.joints) incoming[static_cast<std::size_t>(m)] = name;
      raw.bones.push_back(std::move(b));
      bone_sources.push_back(std::move(src));
    }
  }
  for (const std::string& parent : parent_order) {
    RawHierarchyEntry e;
    e.parent = parent;
    e.children = children_of[parent];
    raw.hierarchy.push_back(std::move(e));
  }
  auto asf = SkeletonBuilder::build(raw);

  // Map each ASF channel to its BVH source channel.
  std::vector<int> source(static_cast<std::size_t>(asf->channel_count()), -1);
  for (std::size_t k = 0; k < root_source.size(); ++k) source[k] = sk.bone(0).first_channel + root_source[k];
  for (std::size_t r = 0; r < raw.bones.size(); ++r) {
    const int b = asf->find_bone(raw.bones[r].name);
    for (std::size_t d = 0; d < bone_sources[r].size(); ++d)
      source[static_cast<std::size_t>(asf->bone(b).first_channel) + d] = bone_sources[r][d];
  }
  std::vector<float> values(static_cast<std::size_t>(clip.frames()) * source.size());
  for (int f = 0; f < clip.frames(); ++f) {
    const float* in = clip.row(f);
    float* out = values.data() + static_cast<std::size_t>(f) * source.size();
    for (std::size_t c = 0; c < source.size(); ++c) out[c] = in[source[c]];
  }
  return Clip(asf, asf->channel_names(), clip.fps(), std::move(values), clip.angle_unit());
}

Clip bvh_onto_acclaim(const Clip& bvh, std::shared_ptr<const Skeleton> asf_ptr, BvhMapping* mapping) {
  if (!bvh.skeleton() || !bvh.has_full_layout() || bvh.skeleton()->convention() != Convention::bvh)
    throw Error("bvh_onto_acclaim needs a BVH clip with its full layout");
  const Skeleton& src = *bvh.skeleton();
  const Skeleton& asf = *asf_ptr;
  if (asf.convention() != Convention::acclaim) throw Error("bvh_onto_acclaim needs an ASF skeleton");
  struct Map {
    int joint = -1;             // BVH joint of the same name
    std::array<int, 3> axes{};  // decomposition order (leftmost first)
    std::vector<int> slot;      // for each DOF: index into the 3 angles, or -1 (translation)
  };
  std::vector<Map> maps(static_cast<std::size_t>(asf.bone_count()));
  for (int b = 0; b < asf.bone_count(); ++b) {
    const Bone& bone = asf.bone(b);
    if (bone.dofs.empty()) continue;
    Map& mp = maps[static_cast<std::size_t>(b)];
    mp.joint = b == 0 ? 0 : src.find_bone(bone.name);
    if (mp.joint < 0) throw Error("the BVH has no joint '" + bone.name + "' of the ASF skeleton");
    // R = R_dk ... R_d1: the rotation DOF reversed, then the missing axes.
    std::vector<int> order;
    for (auto it = bone.dofs.rbegin(); it != bone.dofs.rend(); ++it)
      if (is_rotation(*it)) order.push_back(dof_axis(*it));
    for (int a = 0; a < 3; ++a)
      if (std::find(order.begin(), order.end(), a) == order.end()) order.push_back(a);
    for (int k = 0; k < 3; ++k) mp.axes[static_cast<std::size_t>(k)] = order[static_cast<std::size_t>(k)];
    for (Dof d : bone.dofs) {
      int slot = -1;
      if (is_rotation(d))
        for (int k = 0; k < 3; ++k)
          if (order[static_cast<std::size_t>(k)] == dof_axis(d)) slot = k;
      mp.slot.push_back(slot);
    }
  }
  const double to_rad = deg2rad(1.0);
  const double unit = asf.units().angle == AngleUnit::degrees ? 1.0 : deg2rad(1.0);
  // Translations in the ASF's body size: scaled by the ratio of rest leg
  // lengths unless that is 1 to within float rounding (a BVH written from
  // this ASF).
  double length_scale = 1;
  std::string note;
  try {
    const double ratio = rest_leg_length(asf) / rest_leg_length(src);
    if (!(ratio > 1.0 / 20 && ratio < 20)) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "the ASF's rest leg length is %g times the BVH's", ratio);
      note = "root translation left in the BVH's units: " + std::string(buf);
    } else if (std::abs(ratio - 1) >= 1e-4) {
      length_scale = ratio;
    }
  } catch (const Error& e) {
    note = "root translation left in the BVH's units: " + e.reason();
  }
  if (mapping) *mapping = {length_scale, note};
  std::vector<float> values(static_cast<std::size_t>(bvh.frames()) * static_cast<std::size_t>(asf.channel_count()));
  std::vector<std::array<double, 3>> previous(static_cast<std::size_t>(asf.bone_count()), {0, 0, 0});
  for (int f = 0; f < bvh.frames(); ++f) {
    const float* in = bvh.row(f);
    float* out = values.data() + static_cast<std::size_t>(f) * static_cast<std::size_t>(asf.channel_count());
    for (int b = 0; b < asf.bone_count(); ++b) {
      const Bone& bone = asf.bone(b);
      const Map& mp = maps[static_cast<std::size_t>(b)];
      if (mp.joint < 0) continue;
      const Bone& joint = src.bone(mp.joint);
      Mat3 m = Mat3::identity();
      Vec3 position = length_scale * joint.offset;
      for (std::size_t d = 0; d < joint.dofs.size(); ++d) {
        const double v = in[static_cast<std::size_t>(joint.first_channel) + d];
        if (is_rotation(joint.dofs[d]))
          m = m * axis_rotation(dof_axis(joint.dofs[d]), v * to_rad);
        else if (is_translation(joint.dofs[d]))
          position[dof_axis(joint.dofs[d])] = v * length_scale;
      }
      const Mat3 r = bone.axis_matrix_inv * m * bone.axis_matrix;
      auto& prev = previous[static_cast<std::size_t>(b)];
      prev = euler_from_matrix(r, mp.axes, prev);
      for (std::size_t d = 0; d < bone.dofs.size(); ++d) {
        const int slot = mp.slot[d];
        float v = 0;
        if (slot >= 0)
          v = static_cast<float>(prev[static_cast<std::size_t>(slot)] * unit);
        else if (is_translation(bone.dofs[d]))
          v = static_cast<float>(position[dof_axis(bone.dofs[d])] - bone.offset[dof_axis(bone.dofs[d])]);
        out[static_cast<std::size_t>(bone.first_channel) + d] = v;
      }
    }
  }
  return Clip(asf_ptr, asf.channel_names(), bvh.fps(), std::move(values), asf.units().angle);
}

Clip mirror_left_right(const Clip& clip) {
  if (!clip.skeleton() || !clip.has_full_layout())
    throw Error("mirroring needs a clip with its skeleton's full channel layout");
  const Skeleton& sk = *clip.skeleton();
  if (sk.convention() != Convention::acclaim) throw Error("mirroring supports ASF/AMC skeletons only");
  if (std::abs(sk.root_position().x) > 1e-9) throw Error("mirroring needs the root's position on the plane x = 0");
  Mat3 m;
  m.m[0][0] = -1;
  // Source channel and sign of every output channel.
  std::vector<int> source(static_cast<std::size_t>(clip.channels()));
  std::vector<float> sign(static_cast<std::size_t>(clip.channels()));
  for (int b = 0; b < sk.bone_count(); ++b) {
    const Bone& bone = sk.bone(b);
    std::string partner_name = bone.name;
    if (partner_name.size() > 1 && (partner_name[0] == 'l' || partner_name[0] == 'r')) {
      const std::string other = (partner_name[0] == 'l' ? "r" : "l") + partner_name.substr(1);
      if (sk.find_bone(other) >= 0) partner_name = other;
    }
    const Bone& partner = sk.bone(sk.find_bone(partner_name));
    const Mat3 want = m * bone.axis_matrix * m;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        if (std::abs(want.m[r][c] - partner.axis_matrix.m[r][c]) > 1e-6)
          throw Error("mirroring needs a left/right symmetric skeleton: the axes of '" + bone.name + "' and '" +
                      partner.name + "' are not mirror images");
    if (partner.dofs != bone.dofs)
      throw Error("mirroring needs a left/right symmetric skeleton: '" + bone.name + "' and '" + partner.name +
                  "' have different DOF");
    for (std::size_t d = 0; d < bone.dofs.size(); ++d) {
      const int out = bone.first_channel + static_cast<int>(d);
      source[static_cast<std::size_t>(out)] = partner.first_channel + static_cast<int>(d);
      const Dof dof = bone.dofs[d];
      sign[static_cast<std::size_t>(out)] = (dof == Dof::ry || dof == Dof::rz || dof == Dof::tx) ? -1.0f : 1.0f;
    }
  }
  Clip out = clip;
  for (int f = 0; f < clip.frames(); ++f) {
    const float* in = clip.row(f);
    float* o = out.row(f);
    for (int c = 0; c < clip.channels(); ++c)
      o[c] = sign[static_cast<std::size_t>(c)] * in[source[static_cast<std::size_t>(c)]];
  }
  return out;
}

}  // namespace motiongen
