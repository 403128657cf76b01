// Retargeting through the rest poses (the formulas are in retarget.h).
#include "motiongen/retarget/retarget.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "motiongen/mocap/error.h"
#include "motiongen/mocap/text.h"
#include "retarget/kinematics.h"
#include "retarget/retarget_impl.h"

namespace motiongen::retarget {

using detail::BoneKin;
using detail::SkeletonKin;

namespace {

// The coordinate axis nearest to v (among those not `skip`), as a signed unit vector.
Vec3 snap(Vec3 v, int skip, int* axis_out) {
  int best = -1;
  for (int a = 0; a < 3; ++a)
    if (a != skip && (best < 0 || std::abs(v[a]) > std::abs(v[best]))) best = a;
  if (axis_out) *axis_out = best;
  return unit_axis(best, v[best] < 0 ? -1.0 : 1.0);
}

// Rest pose of one skeleton: world rotations and the start point of each bone.
struct Rest {
  std::vector<Mat3> world;
  std::vector<Vec3> start;  // Acclaim: the bone's start (its parent's end); BVH: the joint
  std::vector<Vec3> end;    // Acclaim: the bone's end; BVH: its End Site (== start when none)
};

Rest rest_pose(const Skeleton& sk, const SkeletonKin& kin, const std::vector<float>& frame) {
  Rest r;
  const std::size_t n = static_cast<std::size_t>(sk.bone_count());
  r.world.resize(n);
  r.start.resize(n);
  r.end.resize(n);
  const double to_rad = kin.acclaim && sk.units().angle == AngleUnit::radians ? 1.0 : deg2rad(1.0);
  for (std::size_t b = 0; b < n; ++b) {
    const Bone& bone = sk.bone(static_cast<int>(b));
    const BoneKin& k = kin.bones[b];
    const Mat3 local = frame.empty() ? Mat3::identity() : detail::compose_local(k, frame.data(), to_rad);
    const Mat3 parent_world = k.parent < 0 ? Mat3::identity() : r.world[static_cast<std::size_t>(k.parent)];
    r.world[b] = detail::world_of(k, parent_world, local);
    if (kin.acclaim) {
      r.start[b] = k.parent < 0 ? bone.offset : r.end[static_cast<std::size_t>(k.parent)];
      r.end[b] = k.parent < 0 ? bone.offset : r.start[b] + r.world[b] * (bone.length * bone.direction);
    } else {
      Vec3 at = bone.offset;
      if (k.parent < 0 && !frame.empty())  // the root's position channels: its rest position
        for (int a = 0; a < 3; ++a)
          if (k.tchan[static_cast<std::size_t>(a)] >= 0) at[a] = frame[static_cast<std::size_t>(k.tchan[a])];
      r.start[b] = k.parent < 0 ? at : r.start[static_cast<std::size_t>(k.parent)] + parent_world * at;
      r.end[b] = bone.end_site ? r.start[b] + r.world[b] * *bone.end_site : r.start[b];
    }
  }
  // A BVH joint whose End Site is at the joint (or that has none) ends at its
  // first child joint (Mixamo's `HeadTop_End`, `LeftToe_End`).
  if (!kin.acclaim)
    for (std::size_t b = 0; b < n; ++b) {
      const Bone& bone = sk.bone(static_cast<int>(b));
      if (norm(r.end[b] - r.start[b]) == 0 && !bone.children.empty())
        r.end[b] = r.start[static_cast<std::size_t>(bone.children.front())];
    }
  return r;
}

bool is_ancestor_or_self(const Skeleton& sk, int a, int b) {
  for (int x = b; x >= 0; x = sk.bone(x).parent)
    if (x == a) return true;
  return false;
}

}  // namespace

void Settings::validate() const {
  if (up_axis && *up_axis != 1 && *up_axis != 2) throw Error("the up axis must be y or z");
  if (scale && !(std::isfinite(*scale) && *scale > 0)) throw Error("the scale must be a positive number");
}

Retargeter::~Retargeter() = default;
Retargeter::Retargeter(Retargeter&&) noexcept = default;
Retargeter& Retargeter::operator=(Retargeter&&) noexcept = default;

Retargeter::Retargeter(std::shared_ptr<const Skeleton> model, std::shared_ptr<const Skeleton> rig, RigMap map,
                       Settings settings)
    : impl_(std::make_unique<Impl>()) {
  settings.validate();
  Impl& s = *impl_;
  if (!model || model->convention() != Convention::acclaim) throw Error("the model skeleton must be an ASF");
  if (!rig) throw Error("no rig skeleton");
  s.model = std::move(model);
  s.rig = std::move(rig);
  s.map = std::move(map);
  const Skeleton& ms = *s.model;
  const Skeleton& rs = *s.rig;
  s.mk = detail::describe(ms);
  s.rk = detail::describe(rs);
  if (!settings.rest_frame.empty() && settings.rest_frame.size() != static_cast<std::size_t>(rs.channel_count()))
    throw Error("the rest pose has " + std::to_string(settings.rest_frame.size()) + " values per frame, the rig " +
                std::to_string(rs.channel_count()));
  s.rest_frame = settings.rest_frame;
  const auto map_error = [&](const MapEntry& e, const std::string& why) {
    if (e.line > 0) throw Error(why, s.map.name, e.line);
    throw Error(why + " (map " + s.map.name + ")");
  };
  s.joint_of.assign(static_cast<std::size_t>(ms.bone_count()), -1);
  for (const MapEntry& e : s.map.entries) {
    const int b = ms.find_bone(e.bone);
    if (b < 0) map_error(e, "the model's skeleton has no bone " + text::quote(e.bone));
    const int j = rs.find_bone(e.joint);
    if (j < 0) map_error(e, "the rig has no joint " + text::quote(e.joint));
    s.joint_of[static_cast<std::size_t>(b)] = j;
  }
  {
    std::vector<std::string> missing;
    for (const std::string& bone : required_bones()) {
      const int b = ms.find_bone(bone);
      if (b < 0)
        throw Error("the model's skeleton has no bone " + text::quote(bone) +
                    " (retargeting needs the root, legs, arms and head of an ASF named as CMU's)");
      if (s.joint_of[static_cast<std::size_t>(b)] < 0) missing.push_back(bone);
    }
    if (!missing.empty()) {
      std::string list;
      for (std::size_t i = 0; i < missing.size(); ++i) list += (i ? ", " : "") + missing[i];
      throw Error("the map " + s.map.name + " places no rig joint for the model bones " + list +
                  " (every map needs the root, legs, arms and head)");
    }
  }
  // Joints must nest as the bones do: a mapped bone's joint lies at or below
  // the joint of its nearest mapped ancestor.
  for (int b = 1; b < ms.bone_count(); ++b) {
    const int j = s.joint_of[static_cast<std::size_t>(b)];
    if (j < 0) continue;
    int a = ms.bone(b).parent;
    while (a >= 0 && s.joint_of[static_cast<std::size_t>(a)] < 0) a = ms.bone(a).parent;
    if (a < 0) continue;
    const int ja = s.joint_of[static_cast<std::size_t>(a)];
    if (!is_ancestor_or_self(rs, ja, j)) {
      const MapEntry* e = nullptr;
      for (const MapEntry& m : s.map.entries)
        if (m.bone == ms.bone(b).name) e = &m;
      map_error(*e, "the joint " + text::quote(rs.bone(j).name) + " of bone " + text::quote(ms.bone(b).name) +
                        " is not below " + text::quote(rs.bone(ja).name) + ", the joint of its ancestor " +
                        text::quote(ms.bone(a).name));
    }
  }
  const int root_joint = s.joint_of[0];
  {
    bool moves = false;
    for (int t : s.rk.bones[static_cast<std::size_t>(root_joint)].tchan) moves = moves || t >= 0;
    if (!moves)
      s.notes.push_back("the rig's root joint " + text::quote(rs.bone(root_joint).name) +
                        " has no position channels: the root's translation is not carried");
  }
  for (int x = root_joint; x >= 0; x = rs.bone(x).parent) s.root_chain.insert(s.root_chain.begin(), x);
  s.carrier_of.assign(static_cast<std::size_t>(rs.bone_count()), -1);
  for (int b = 0; b < ms.bone_count(); ++b) {
    const int j = s.joint_of[static_cast<std::size_t>(b)];
    if (j < 0) continue;
    int& c = s.carrier_of[static_cast<std::size_t>(j)];
    // The deepest bone on the joint that rotates (a bone without DOF only when none does).
    const BoneKin& kb = s.mk.bones[static_cast<std::size_t>(b)];
    if (c < 0) {
      c = b;
      continue;
    }
    const BoneKin& kc = s.mk.bones[static_cast<std::size_t>(c)];
    if ((kb.rotations > 0 && kc.rotations == 0) || ((kb.rotations > 0) == (kc.rotations > 0) && kb.depth > kc.depth))
      c = b;
  }
  for (int b = 1; b < ms.bone_count(); ++b)
    if (s.joint_of[static_cast<std::size_t>(b)] < 0 && s.mk.bones[static_cast<std::size_t>(b)].rotations > 0)
      s.unmapped.push_back(ms.bone(b).name);
  for (int j = 0; j < rs.bone_count(); ++j) {
    if (s.carrier_of[static_cast<std::size_t>(j)] < 0 && s.rk.bones[static_cast<std::size_t>(j)].rotations > 0)
      s.ignored.push_back(rs.bone(j).name);
    bool moves = false;
    for (int t : s.rk.bones[static_cast<std::size_t>(j)].tchan) moves = moves || t >= 0;
    if (moves && j != root_joint && j != 0)
      s.notes.push_back("position channels of the rig joint " + text::quote(rs.bone(j).name) + " are ignored");
  }

  // Rest poses and the axis change A (rig world -> model world).
  const Rest mr = rest_pose(ms, s.mk, {});
  const Rest rr = rest_pose(rs, s.rk, s.rest_frame);
  const auto m_at = [&](const char* bone) { return mr.start[static_cast<std::size_t>(ms.find_bone(bone))]; };
  const auto r_at = [&](const char* bone) {
    return rr.start[static_cast<std::size_t>(s.joint_of[static_cast<std::size_t>(ms.find_bone(bone))])];
  };
  int model_up = 1, rig_up = 1, model_left = 0, rig_left = 0;
  const Vec3 mu = snap(m_at("root") - 0.5 * (m_at("lfoot") + m_at("rfoot")), -1, &model_up);
  Vec3 ru = snap(r_at("root") - 0.5 * (r_at("lfoot") + r_at("rfoot")), -1, &rig_up);
  if (settings.up_axis) {
    rig_up = *settings.up_axis;
    ru = unit_axis(rig_up, 1.0);
  }
  const Vec3 ml = snap(m_at("lfemur") - m_at("rfemur"), model_up, &model_left);
  const Vec3 rl = snap(r_at("lfemur") - r_at("rfemur"), rig_up, &rig_left);
  s.up = rig_up;
  const Vec3 mf = cross(ml, mu), rf = cross(rl, ru);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s.a.m[i][j] = ml[i] * rl[j] + mu[i] * ru[j] + mf[i] * rf[j];
  s.a_inv = s.a.transposed();

  // Leg lengths: the root's height above the lowest mapped joint, along up.
  double m_low = dot(mu, m_at("root")), r_low = dot(ru, r_at("root"));
  for (int b = 0; b < ms.bone_count(); ++b) {
    const int j = s.joint_of[static_cast<std::size_t>(b)];
    if (j < 0) continue;
    m_low = std::min(m_low, dot(mu, mr.start[static_cast<std::size_t>(b)]));
    r_low = std::min(r_low, dot(ru, rr.start[static_cast<std::size_t>(j)]));
  }
  const double m_leg = dot(mu, m_at("root")) - m_low;
  s.rig_leg = dot(ru, r_at("root")) - r_low;
  if (settings.scale) {
    s.scale = *settings.scale;
  } else if (m_leg > 0 && s.rig_leg > 0) {
    const double ratio = m_leg / s.rig_leg;
    s.scale = std::abs(ratio - 1) < 1e-4 ? 1.0 : ratio;
  } else {
    s.notes.push_back("no leg length in a rest pose: the root's translation is left in the rig's units");
  }

  // Q per mapped bone, from the rest directions.
  const std::size_t nb = static_cast<std::size_t>(ms.bone_count());
  std::vector<Mat3> q(nb, Mat3::identity());
  std::vector<char> q_known(nb, 0);
  std::vector<int> end_of(nb, -1);
  s.dir.assign(nb, Vec3{});
  s.hinge.assign(nb, Impl::Hinge{});
  q_known[0] = 1;
  const double eps_m = 1e-6 * std::max(1.0, m_leg), eps_r = 1e-6 * std::max(1.0, s.rig_leg);
  for (std::size_t b = 1; b < nb; ++b) {
    const int j = s.joint_of[b];
    if (j < 0) continue;
    // The first mapped bone below b (preorder) on another joint, elsewhere in both skeletons.
    int end = -1;
    std::vector<int> stack(ms.bone(static_cast<int>(b)).children.rbegin(),
                           ms.bone(static_cast<int>(b)).children.rend());
    while (!stack.empty() && end < 0) {
      const int c = stack.back();
      stack.pop_back();
      const int jc = s.joint_of[static_cast<std::size_t>(c)];
      if (jc >= 0 && jc != j && norm(mr.start[static_cast<std::size_t>(c)] - mr.start[b]) > eps_m &&
          norm(rr.start[static_cast<std::size_t>(jc)] - rr.start[static_cast<std::size_t>(j)]) > eps_r) {
        end = c;
        break;
      }
      const auto& ch = ms.bone(c).children;
      stack.insert(stack.end(), ch.rbegin(), ch.rend());
    }
    Vec3 dm, dr;
    bool have = false;
    if (end >= 0) {
      dm = mr.start[static_cast<std::size_t>(end)] - mr.start[b];
      dr = rr.start[static_cast<std::size_t>(s.joint_of[static_cast<std::size_t>(end)])] -
           rr.start[static_cast<std::size_t>(j)];
      have = true;
    } else if (ms.bone(static_cast<int>(b)).children.empty()) {  // a leaf: its own end in both
      dm = mr.end[b] - mr.start[b];
      dr = rr.end[static_cast<std::size_t>(j)] - rr.start[static_cast<std::size_t>(j)];
      have = norm(dm) > eps_m && norm(dr) > eps_r;
    }
    if (have) {
      q[b] = detail::rotation_between(normalized(dm), normalized(s.a * dr));
      q_known[b] = 1;
      s.dir[b] = normalized(dm);
      end_of[b] = end;
    }
  }
  for (std::size_t b = 1; b < nb; ++b) {
    const int c = end_of[b];
    if (c < 0 || s.mk.bones[b].rotations != 3 || s.mk.bones[static_cast<std::size_t>(c)].rotations != 1 ||
        ms.bone(c).parent != static_cast<int>(b) || norm(s.dir[static_cast<std::size_t>(c)]) == 0)
      continue;
    const BoneKin& ck = s.mk.bones[static_cast<std::size_t>(c)];
    int axis = -1;
    for (std::size_t i = 0; i < 3; ++i)
      if (ck.chan[i] >= 0) axis = ck.axes[i];
    Impl::Hinge& h = s.hinge[b];
    h.child = c;
    h.axis = ck.c * unit_axis(axis, 1.0);
    h.k = dot(h.axis, s.dir[static_cast<std::size_t>(c)]);
  }
  for (std::size_t b = 1; b < nb; ++b)  // no direction: the nearest ancestor's
    if (!q_known[b]) q[b] = q[static_cast<std::size_t>(ms.bone(static_cast<int>(b)).parent)];
  s.m_to_model.assign(nb, Mat3::identity());
  for (std::size_t b = 0; b < nb; ++b) {
    const int j = s.joint_of[b];
    if (j >= 0) s.m_to_model[b] = rr.world[static_cast<std::size_t>(j)].transposed() * s.a_inv * q[b];
  }
  s.k_to_rig.assign(static_cast<std::size_t>(rs.bone_count()), Mat3::identity());
  for (std::size_t j = 0; j < s.k_to_rig.size(); ++j) {
    const int b = s.carrier_of[j];
    if (b >= 0) s.k_to_rig[j] = q[static_cast<std::size_t>(b)].transposed() * s.a * rr.world[j];
  }
}

const std::shared_ptr<const Skeleton>& Retargeter::model() const { return impl_->model; }
const std::shared_ptr<const Skeleton>& Retargeter::rig() const { return impl_->rig; }
const RigMap& Retargeter::map() const { return impl_->map; }
const std::vector<std::string>& Retargeter::unmapped_bones() const { return impl_->unmapped; }
const std::vector<std::string>& Retargeter::ignored_joints() const { return impl_->ignored; }
int Retargeter::up_axis() const { return impl_->up; }
double Retargeter::scale() const { return impl_->scale; }
double Retargeter::rig_leg_length() const { return impl_->rig_leg; }
const std::vector<std::string>& Retargeter::notes() const { return impl_->notes; }

std::string Retargeter::units_guess() const {
  const double leg = impl_->rig_leg;  // a standing adult's hip height: 0.7 .. 1.1 m
  if (leg >= 0.5 && leg <= 1.3) return "metres";
  if (leg >= 50 && leg <= 130) return "centimetres";
  if (leg >= 500 && leg <= 1300) return "millimetres";
  if (leg >= 25 && leg <= 50) return "inches";
  if (leg >= 12 && leg <= 24) return "CMU ASF units (1/0.45 inch)";
  return "unknown";
}

int leading_rest_frames(const Clip& clip, const std::vector<float>& rest_frame) {
  if (clip.frames() < 2 || !clip.skeleton()) return 0;
  const Skeleton& sk = *clip.skeleton();
  std::vector<int> rot;
  for (const Bone& b : sk.bones())
    for (std::size_t d = 0; d < b.dofs.size(); ++d)
      if (is_rotation(b.dofs[d])) rot.push_back(b.first_channel + static_cast<int>(d));
  if (rot.empty() || static_cast<int>(clip.channels()) != sk.channel_count()) return 0;
  const auto at_rest = [&](int f) {
    int n = 0;
    for (int c : rot) {
      const float r = rest_frame.empty() ? 0.0f : rest_frame[static_cast<std::size_t>(c)];
      n += std::abs(clip.at(f, c) - r) <= 1e-3f;
    }
    return static_cast<double>(n) / static_cast<double>(rot.size());
  };
  const double z0 = at_rest(0), z1 = at_rest(1);
  return z0 >= 0.75 && z1 <= z0 - 0.25 ? 1 : 0;
}

}  // namespace motiongen::retarget
