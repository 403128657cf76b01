// Retargeting frame by frame: rig -> model and model -> rig (the formulas
// are in retarget.h; the plan they read is built in retarget.cpp).
#include <algorithm>
#include <cmath>

#include "motiongen/mocap/error.h"
#include "retarget/retarget_impl.h"

namespace motiongen::retarget {

using detail::BoneKin;

namespace {

Mat3 axis_angle(Vec3 u, double angle) {
  const double c = std::cos(angle), sn = std::sin(angle), t = 1 - c;
  Mat3 r;
  r.m = {{{t * u.x * u.x + c, t * u.x * u.y - sn * u.z, t * u.x * u.z + sn * u.y},
          {t * u.x * u.y + sn * u.z, t * u.y * u.y + c, t * u.y * u.z - sn * u.x},
          {t * u.x * u.z - sn * u.y, t * u.y * u.z + sn * u.x, t * u.z * u.z + c}}};
  return r;
}

}  // namespace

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

}  // namespace motiongen::retarget
