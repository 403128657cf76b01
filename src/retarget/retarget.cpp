// Retargeting through the rest poses (the formulas are in retarget.h).
#include "motiongen/retarget/retarget.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "motiongen/mocap/error.h"
#include "motiongen/mocap/text.h"
#include "retarget/kinematics.h"

namespace motiongen::retarget {

using detail::BoneKin;
using detail::SkeletonKin;

namespace {

Vec3 normalized(Vec3 v) { return (1.0 / norm(v)) * v; }
Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Vec3 unit_axis(int axis, double sign) {
  Vec3 v;
  v[axis] = sign;
  return v;
}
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
  return r;
}

bool is_ancestor_or_self(const Skeleton& sk, int a, int b) {
  for (int x = b; x >= 0; x = sk.bone(x).parent)
    if (x == a) return true;
  return false;
}

Mat3 axis_angle(Vec3 u, double angle) {
  const double c = std::cos(angle), sn = std::sin(angle), t = 1 - c;
  Mat3 r;
  r.m = {{{t * u.x * u.x + c, t * u.x * u.y - sn * u.z, t * u.x * u.z + sn * u.y},
          {t * u.x * u.y + sn * u.z, t * u.y * u.y + c, t * u.y * u.z - sn * u.x},
          {t * u.x * u.z - sn * u.y, t * u.y * u.z + sn * u.x, t * u.z * u.z + c}}};
  return r;
}

}  // namespace

void Settings::validate() const {
  if (up_axis && *up_axis != 1 && *up_axis != 2) throw Error("the up axis must be y or z");
  if (scale && !(std::isfinite(*scale) && *scale > 0)) throw Error("the scale must be a positive number");
}

struct Retargeter::Impl {
  std::shared_ptr<const Skeleton> model, rig;
  RigMap map;
  SkeletonKin mk, rk;
  std::vector<int> joint_of;     // per model bone: rig joint, -1 unmapped
  std::vector<int> carrier_of;   // per rig joint: the deepest model bone it carries, -1 none
  std::vector<Mat3> m_to_model;  // per model bone: W0^-1 A^-1 Q  (G = A W M)
  std::vector<Mat3> k_to_rig;    // per rig joint: Q^-1 A W0     (W = A^-1 G K)
  Mat3 a, a_inv;
  // Twist fix-up for a 3-DOF bone whose next mapped bone is a hinge (one
  // rotation DOF: knees, elbows): the bone's twist about its own axis is the
  // one, nearest the rig's, that lets the hinge reach the rig's direction.
  struct Hinge {
    int child = -1;
    Vec3 axis;     // the hinge axis in the bone's frame (C_child e_axis)
    double k = 0;  // axis . child rest direction (kept by any hinge angle)
  };
  std::vector<Hinge> hinge;
  std::vector<Vec3> dir;        // per model bone: its rest direction used for Q (unit; zero when none)
  std::vector<int> root_chain;  // rig joints from the rig's root down to the model root's joint
  std::vector<float> rest_frame;
  int up = 1;
  double scale = 1, rig_leg = 0;
  std::vector<std::string> unmapped, ignored, notes;
};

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
      if (b >= 0 && s.joint_of[static_cast<std::size_t>(b)] < 0) missing.push_back(bone);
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
  for (int x = root_joint; x >= 0; x = rs.bone(x).parent) s.root_chain.insert(s.root_chain.begin(), x);
  s.carrier_of.assign(static_cast<std::size_t>(rs.bone_count()), -1);
  for (int b = 0; b < ms.bone_count(); ++b) {
    const int j = s.joint_of[static_cast<std::size_t>(b)];
    if (j < 0) continue;
    int& c = s.carrier_of[static_cast<std::size_t>(j)];
    if (c < 0 || s.mk.bones[static_cast<std::size_t>(b)].depth > s.mk.bones[static_cast<std::size_t>(c)].depth) c = b;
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

// `target` (bone b's world rotation) turned about the bone's own axis by the
// smallest angle that puts the rig's direction of b's hinge child within the
// hinge's reach: with u the bone axis, h the hinge axis and t the child's
// wanted direction, (R_u(theta) h) . t = h . d_child.
Mat3 Retargeter::twist_for_hinge(const Impl& s, const std::vector<Mat3>& w, std::size_t b, const Mat3& target) {
  const Impl::Hinge& h = s.hinge[b];
  const std::size_t c = static_cast<std::size_t>(h.child);
  const int jc = s.joint_of[c];
  if (jc < 0) return target;
  const Vec3 t = normalized((s.a * w[static_cast<std::size_t>(jc)] * s.m_to_model[c]) * s.dir[c]);
  const Vec3 u = normalized(target * s.dir[b]);
  const Vec3 hw = target * h.axis;
  const Vec3 h_perp = hw - dot(hw, u) * u;
  const double ca = dot(h_perp, t), sa = dot(cross(u, h_perp), t), rhs = h.k - dot(hw, u) * dot(u, t);
  const double r = std::hypot(ca, sa);
  if (r < 1e-9) return target;  // the hinge axis along the bone: twist does not matter
  // ca cos(theta) + sa sin(theta) = r cos(theta - phi) = rhs
  const double phi = std::atan2(sa, ca);
  const double x = std::acos(std::max(-1.0, std::min(1.0, rhs / r)));
  const auto wrap = [](double a) { return std::remainder(a, 2 * kPi); };
  const double t1 = wrap(phi + x), t2 = wrap(phi - x);
  const double theta = std::abs(t1) <= std::abs(t2) ? t1 : t2;
  return axis_angle(u, theta) * target;
}

Clip Retargeter::to_model(const Clip& clip) const {
  const Impl& s = *impl_;
  if (clip.skeleton() != s.rig && (!clip.skeleton() || clip.skeleton()->channel_names() != s.rig->channel_names()))
    throw Error("retargeting: the clip is not of the rig the retargeter was built for");
  if (!clip.has_full_layout()) throw Error("retargeting needs the rig's full channel layout");
  const Skeleton& ms = *s.model;
  const Skeleton& rs = *s.rig;
  const std::size_t nm = static_cast<std::size_t>(ms.bone_count()), nr = static_cast<std::size_t>(rs.bone_count());
  const double in_rad = clip.angle_unit() == AngleUnit::radians ? 1.0 : deg2rad(1.0);
  const std::size_t mc = static_cast<std::size_t>(ms.channel_count());
  std::vector<float> values(static_cast<std::size_t>(clip.frames()) * mc, 0.0f);
  std::vector<Mat3> w(nr), g(nm);
  std::vector<std::array<double, 3>> prev(nm, {0, 0, 0});
  const Bone& model_root = ms.bone(0);
  for (int f = 0; f < clip.frames(); ++f) {
    const float* in = clip.row(f);
    float* out = values.data() + static_cast<std::size_t>(f) * mc;
    for (std::size_t j = 0; j < nr; ++j) {
      const BoneKin& k = s.rk.bones[j];
      const Mat3& pw = k.parent < 0 ? Mat3::identity() : w[static_cast<std::size_t>(k.parent)];
      w[j] = k.rotations ? detail::world_of(k, pw, detail::compose_local(k, in, in_rad)) : pw;
    }
    // The root joint's world position (rig units), down the chain from the rig's root.
    Vec3 p{};
    for (std::size_t i = 0; i < s.root_chain.size(); ++i) {
      const int j = s.root_chain[i];
      const Bone& bone = rs.bone(j);
      const BoneKin& k = s.rk.bones[static_cast<std::size_t>(j)];
      Vec3 at = bone.offset;
      for (int a = 0; a < 3; ++a)
        if (k.tchan[static_cast<std::size_t>(a)] >= 0) {
          const float v = in[k.tchan[static_cast<std::size_t>(a)]];
          at[a] = s.rk.acclaim ? at[a] + v : v;
        }
      p = i == 0 ? at : p + w[static_cast<std::size_t>(k.parent)] * at;
    }
    const Vec3 pm = s.scale * (s.a * p);
    for (std::size_t b = 0; b < nm; ++b) {
      const BoneKin& k = s.mk.bones[b];
      const Mat3& pg = k.parent < 0 ? Mat3::identity() : g[static_cast<std::size_t>(k.parent)];
      const int j = s.joint_of[b];
      if (j < 0 || k.rotations == 0) {
        g[b] = pg;  // at rest
      } else {
        Mat3 target = s.a * w[static_cast<std::size_t>(j)] * s.m_to_model[b];
        if (s.hinge[b].child >= 0) target = twist_for_hinge(s, w, b, target);
        const Mat3 local = detail::decompose_into(k, detail::local_for(k, pg, target), prev[b], s.mk.angle_scale, out);
        g[b] = k.rotations == 3 ? target : detail::world_of(k, pg, local);
      }
    }
    for (int a = 0; a < 3; ++a) {
      const int ch = s.mk.bones[0].tchan[static_cast<std::size_t>(a)];
      if (ch >= 0) out[ch] = static_cast<float>(pm[a] - model_root.offset[a]);
    }
  }
  return Clip(s.model, ms.channel_names(), clip.fps(), std::move(values), ms.units().angle);
}

Clip Retargeter::to_rig(const Clip& clip, const std::vector<float>* hold, const std::vector<float>* hold_model) const {
  const Impl& s = *impl_;
  std::vector<Mat3> offset;  // per rig joint: L_hold * L_(hold_model on the rig)^-1
  if (hold && hold_model) {
    if (hold_model->size() != static_cast<std::size_t>(s.model->channel_count()))
      throw Error("retargeting: the held model frame has the wrong number of values");
    const Clip carried =
        to_rig(Clip(s.model, s.model->channel_names(), clip.fps(), *hold_model, clip.angle_unit()), hold);
    const double rad = s.rk.acclaim && s.rig->units().angle == AngleUnit::radians ? 1.0 : deg2rad(1.0);
    offset.assign(static_cast<std::size_t>(s.rig->bone_count()), Mat3::identity());
    for (std::size_t j = 0; j < offset.size(); ++j) {
      const BoneKin& k = s.rk.bones[j];
      if (s.carrier_of[j] < 0 || k.rotations == 0) continue;
      offset[j] =
          detail::compose_local(k, hold->data(), rad) * detail::compose_local(k, carried.row(0), rad).transposed();
    }
  }
  if (!clip.skeleton() || clip.skeleton()->channel_names() != s.model->channel_names() || !clip.has_full_layout())
    throw Error("retargeting: the clip does not have the model skeleton's full channel layout");
  const Skeleton& ms = *s.model;
  const Skeleton& rs = *s.rig;
  const std::size_t rc = static_cast<std::size_t>(rs.channel_count());
  if (hold && hold->size() != rc) throw Error("retargeting: the held rig frame has the wrong number of values");
  std::vector<float> base = hold ? *hold : s.rest_frame;
  if (base.empty()) base.assign(rc, 0.0f);
  const std::size_t nm = static_cast<std::size_t>(ms.bone_count()), nr = static_cast<std::size_t>(rs.bone_count());
  const double in_rad = clip.angle_unit() == AngleUnit::radians ? 1.0 : deg2rad(1.0);
  const double base_rad = s.rk.acclaim && rs.units().angle == AngleUnit::radians ? 1.0 : deg2rad(1.0);
  std::vector<float> values(static_cast<std::size_t>(clip.frames()) * rc);
  std::vector<Mat3> g(nm), w(nr), held_local(nr);
  std::vector<std::array<double, 3>> prev(nr, {0, 0, 0});
  for (std::size_t j = 0; j < nr; ++j) {
    const BoneKin& k = s.rk.bones[j];
    held_local[j] = detail::compose_local(k, base.data(), base_rad);
    for (std::size_t i = 0; i < 3; ++i)
      if (k.chan[i] >= 0) prev[j][i] = base[static_cast<std::size_t>(k.chan[i])] / s.rk.angle_scale;
  }
  const Bone& model_root = ms.bone(0);
  for (int f = 0; f < clip.frames(); ++f) {
    const float* in = clip.row(f);
    float* out = values.data() + static_cast<std::size_t>(f) * rc;
    std::copy(base.begin(), base.end(), out);
    for (std::size_t b = 0; b < nm; ++b) {
      const BoneKin& k = s.mk.bones[b];
      const Mat3& pg = k.parent < 0 ? Mat3::identity() : g[static_cast<std::size_t>(k.parent)];
      g[b] = k.rotations ? detail::world_of(k, pg, detail::compose_local(k, in, in_rad)) : pg;
    }
    for (std::size_t j = 0; j < nr; ++j) {
      const BoneKin& k = s.rk.bones[j];
      const Mat3& pw = k.parent < 0 ? Mat3::identity() : w[static_cast<std::size_t>(k.parent)];
      const int b = s.carrier_of[j];
      if (b < 0 || k.rotations == 0) {
        w[j] = k.rotations ? detail::world_of(k, pw, held_local[j]) : pw;
        continue;
      }
      const Mat3 target = s.a_inv * g[static_cast<std::size_t>(b)] * s.k_to_rig[j];
      if (!offset.empty()) {  // the held difference on top; children still aim at their own targets
        detail::decompose_into(k, offset[j] * detail::local_for(k, pw, target), prev[j], s.rk.angle_scale, out);
        w[j] = target;
        continue;
      }
      const Mat3 local = detail::decompose_into(k, detail::local_for(k, pw, target), prev[j], s.rk.angle_scale, out);
      w[j] = k.rotations == 3 ? target : detail::world_of(k, pw, local);
    }
    // The root: its model position, back in the rig's axes and units, as the
    // root joint's position channels (relative to its parent when it has one).
    Vec3 pm = model_root.offset;
    for (int a = 0; a < 3; ++a) {
      const int ch = s.mk.bones[0].tchan[static_cast<std::size_t>(a)];
      if (ch >= 0) pm[a] += in[ch];
    }
    const Vec3 pr = (1.0 / s.scale) * (s.a_inv * pm);
    Vec3 parent_p{};
    Mat3 parent_w = Mat3::identity();
    for (std::size_t i = 0; i + 1 < s.root_chain.size(); ++i) {
      const int j = s.root_chain[i];
      const BoneKin& k = s.rk.bones[static_cast<std::size_t>(j)];
      Vec3 at = rs.bone(j).offset;
      for (int a = 0; a < 3; ++a)
        if (k.tchan[static_cast<std::size_t>(a)] >= 0) {
          const float v = out[k.tchan[static_cast<std::size_t>(a)]];
          at[a] = s.rk.acclaim ? at[a] + v : v;
        }
      parent_p = i == 0 ? at : parent_p + parent_w * at;
      parent_w = w[static_cast<std::size_t>(j)];
    }
    const int rj = s.joint_of[0];
    const Vec3 local_p = s.root_chain.size() > 1 ? parent_w.transposed() * (pr - parent_p) : pr;
    const BoneKin& rk = s.rk.bones[static_cast<std::size_t>(rj)];
    for (int a = 0; a < 3; ++a) {
      const int ch = rk.tchan[static_cast<std::size_t>(a)];
      if (ch >= 0) out[ch] = static_cast<float>(s.rk.acclaim ? local_p[a] - rs.bone(rj).offset[a] : local_p[a]);
    }
  }
  const AngleUnit unit = s.rk.acclaim ? rs.units().angle : AngleUnit::degrees;
  return Clip(s.rig, rs.channel_names(), clip.fps(), std::move(values), unit);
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
