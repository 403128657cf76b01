#include "motiongen/features/features.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "motiongen/mocap/error.h"
#include "motiongen/mocap/fk.h"

namespace motiongen::features {

std::string kind_name(Kind k) { return k == Kind::euler ? "euler" : "expmap"; }

Kind kind_from_name(const std::string& s) {
  if (s == "euler") return Kind::euler;
  if (s == "expmap") return Kind::expmap;
  throw Error("unknown feature kind '" + s + "' (euler or expmap)");
}

namespace {

// Of v and its equivalents v + 2 pi k * axis, the one closest to `near`.
Vec3 closest_equivalent(Vec3 v, Vec3 near) {
  const double a = norm(v);
  if (a < 1e-9) return v;
  const Vec3 axis = (1.0 / a) * v;
  Vec3 best = v;
  const Vec3 off = v - near;
  double best_d = dot(off, off);
  for (int k = -2; k <= 2; ++k) {
    if (k == 0) continue;
    const Vec3 cand = v + (2 * kPi * k) * axis;
    const Vec3 o = cand - near;
    const double d = dot(o, o);
    if (d < best_d) {
      best_d = d;
      best = cand;
    }
  }
  return best;
}

}  // namespace

// |w| = 2 sin(angle) and tr - 1 = 2 cos(angle): the angle by atan2 (well
// conditioned at both ends, where acos is not).
Vec3 rotation_log(const Mat3& r) {
  const double tr = r.m[0][0] + r.m[1][1] + r.m[2][2];
  const Vec3 w{r.m[2][1] - r.m[1][2], r.m[0][2] - r.m[2][0], r.m[1][0] - r.m[0][1]};
  const double sin2 = norm(w);
  const double angle = std::atan2(sin2, tr - 1);
  if (angle < 1e-6) return 0.5 * w;
  if (kPi - angle < 1e-4) {
    // Near a half turn R ~ 2 a a^T - I: the axis from the column of the
    // largest diagonal entry (a_k^2 = (R_kk + 1) / 2, a_j = (R_kj + R_jk) /
    // (4 a_k)), its sign from the antisymmetric part w (= 2 sin(angle) a).
    int k = 0;
    for (int i = 1; i < 3; ++i)
      if (r.m[i][i] > r.m[k][k]) k = i;
    double a[3];
    a[k] = std::sqrt(std::max(0.0, (r.m[k][k] + 1) / 2));
    for (int j = 0; j < 3; ++j)
      if (j != k) a[j] = a[k] > 0 ? (r.m[k][j] + r.m[j][k]) / (4 * a[k]) : 0.0;
    Vec3 axis{a[0], a[1], a[2]};
    const double n = norm(axis);
    if (n > 0) axis = (1.0 / n) * axis;
    if (dot(axis, w) < 0) axis = -1.0 * axis;
    return angle * axis;
  }
  return (angle / sin2) * w;
}

Clip extract(const Clip& clip, Kind kind) {
  if (!clip.skeleton()) throw Error("features need a clip with its skeleton");
  const Skeleton& sk = *clip.skeleton();
  if (kind == Kind::euler) {
    Clip f = feature_channels(clip);
    wrap_median(f);
    return f;
  }
  if (!clip.has_full_layout()) throw Error("expmap features need the clip's full channel layout");
  const double to_rad = clip.angle_unit() == AngleUnit::degrees ? deg2rad(1.0) : 1.0;
  std::vector<std::string> names;
  struct Part {
    int bone;
    int single;  // channel of a 1-DOF bone, or -1
    int out;
  };
  std::vector<Part> parts;
  for (int b = 0; b < sk.bone_count(); ++b) {
    const Bone& bone = sk.bone(b);
    int rotations = 0, single = -1;
    for (std::size_t d = 0; d < bone.dofs.size(); ++d)
      if (is_rotation(bone.dofs[d])) {
        ++rotations;
        single = bone.first_channel + static_cast<int>(d);
      }
    if (rotations == 0) continue;
    parts.push_back({b, rotations == 1 ? single : -1, static_cast<int>(names.size())});
    if (rotations == 1) {
      names.push_back(clip.channel_names()[static_cast<std::size_t>(single)]);
    } else {
      for (int k = 0; k < 3; ++k) names.push_back(bone.name + ".e" + std::to_string(k));
    }
  }
  const std::size_t width = names.size();
  std::vector<float> data(static_cast<std::size_t>(clip.frames()) * width);
  std::vector<Vec3> previous(parts.size());
  for (int f = 0; f < clip.frames(); ++f) {
    const float* row = clip.row(f);
    float* out = data.data() + static_cast<std::size_t>(f) * width;
    for (std::size_t p = 0; p < parts.size(); ++p) {
      const Part& part = parts[p];
      if (part.single >= 0) {
        out[part.out] = row[part.single];
        continue;
      }
      const Bone& bone = sk.bone(part.bone);
      Mat3 r = Mat3::identity();
      for (std::size_t d = 0; d < bone.dofs.size(); ++d)
        if (is_rotation(bone.dofs[d]))
          rotate_about_axis(r, dof_axis(bone.dofs[d]), row[static_cast<std::size_t>(bone.first_channel) + d] * to_rad);
      Vec3 v = rotation_log(r);
      if (f > 0) v = closest_equivalent(v, previous[p]);
      previous[p] = v;
      for (int k = 0; k < 3; ++k) out[part.out + k] = static_cast<float>(rad2deg(v[k]));
    }
  }
  Clip result(clip.skeleton(), names, clip.fps(), std::move(data), AngleUnit::degrees);
  // Single-DOF channels are Euler angles: give them the same median shift.
  wrap_median(result);
  return result;
}

Clip root_motion(const Clip& clip) {
  if (!clip.skeleton()) throw Error("root motion needs a clip with its skeleton");
  const Skeleton& sk = *clip.skeleton();
  if (sk.bone_count() == 0) throw Error("root motion: the skeleton has no root");
  const std::string& root = sk.bone(0).name;
  std::array<int, 3> ch{};
  const char* names[3] = {".tx", ".ty", ".tz"};
  for (int k = 0; k < 3; ++k) {
    ch[static_cast<std::size_t>(k)] = clip.find_channel(root + names[k]);
    if (ch[static_cast<std::size_t>(k)] < 0)
      throw Error("root motion needs the root's translation channel '" + root + names[k] + "'");
  }
  const double leg = rest_leg_length(sk);
  const int n = clip.frames();
  const int half = std::max(1, static_cast<int>(std::lround(kRootMotionHalfSpan * clip.fps())));
  std::vector<float> data(static_cast<std::size_t>(n) * 2, 0.0f);
  for (int f = 0; f < n; ++f) {
    const int a = std::max(0, f - half), b = std::min(n - 1, f + half);
    if (b == a) continue;  // a single frame does not move
    const double scale = clip.fps() / ((b - a) * leg);
    const float* ra = clip.row(a);
    const float* rb = clip.row(b);
    const double dx = rb[ch[0]] - ra[ch[0]], dy = rb[ch[1]] - ra[ch[1]], dz = rb[ch[2]] - ra[ch[2]];
    data[static_cast<std::size_t>(f) * 2] = static_cast<float>(std::hypot(dx, dz) * scale);
    data[static_cast<std::size_t>(f) * 2 + 1] = static_cast<float>(dy * scale);
  }
  return Clip(clip.skeleton(), {"root_motion.speed", "root_motion.vy"}, clip.fps(), std::move(data), clip.angle_unit());
}

void Normalizer::fit(const std::vector<const Clip*>& clips) {
  if (clips.empty()) throw Error("no training clips to normalise");
  const int c = clips[0]->channels();
  min.assign(static_cast<std::size_t>(c), std::numeric_limits<float>::infinity());
  max.assign(static_cast<std::size_t>(c), -std::numeric_limits<float>::infinity());
  for (const Clip* clip : clips) {
    if (clip->channels() != c) throw Error("clips with different feature layouts");
    for (int f = 0; f < clip->frames(); ++f)
      for (int k = 0; k < c; ++k) {
        min[static_cast<std::size_t>(k)] = std::min(min[static_cast<std::size_t>(k)], clip->at(f, k));
        max[static_cast<std::size_t>(k)] = std::max(max[static_cast<std::size_t>(k)], clip->at(f, k));
      }
  }
}

void Normalizer::apply(Clip& clip) const {
  if (static_cast<std::size_t>(clip.channels()) != min.size())
    throw Error("feature layout does not match the normaliser");
  for (int f = 0; f < clip.frames(); ++f) {
    float* row = clip.row(f);
    for (std::size_t k = 0; k < min.size(); ++k) {
      const float span = max[k] - min[k];
      row[k] = span > 1e-6f ? (row[k] - min[k]) / span : 0.5f;
    }
  }
}

void Normalizer::invert(Clip& clip) const {
  for (int f = 0; f < clip.frames(); ++f) {
    float* row = clip.row(f);
    for (std::size_t k = 0; k < min.size(); ++k) {
      const float span = max[k] - min[k];
      row[k] = span > 1e-6f ? row[k] * span + min[k] : min[k];
    }
  }
}

void center_channels(Clip& clip) {
  const int n = clip.frames(), C = clip.channels();
  if (n == 0) return;
  std::vector<double> mean(static_cast<std::size_t>(C), 0.0);
  for (int f = 0; f < n; ++f)
    for (int c = 0; c < C; ++c) mean[static_cast<std::size_t>(c)] += clip.at(f, c);
  for (double& m : mean) m /= n;
  for (int f = 0; f < n; ++f)
    for (int c = 0; c < C; ++c) clip.at(f, c) = static_cast<float>(clip.at(f, c) - mean[static_cast<std::size_t>(c)]);
}

RootHeading::RootHeading(const Skeleton& skeleton) : convention_(skeleton.convention()) {
  if (skeleton.bone_count() == 0) throw Error("the skeleton has no root");
  const Bone& root = skeleton.bone(0);
  int n = 0;
  for (std::size_t d = 0; d < root.dofs.size(); ++d) {
    if (!is_rotation(root.dofs[d])) continue;
    if (n == 3) break;
    channel_[static_cast<std::size_t>(n)] = root.first_channel + static_cast<int>(d);
    axis_[static_cast<std::size_t>(n)] = dof_axis(root.dofs[d]);
    ++n;
  }
  if (n != 3 || axis_[0] == axis_[1] || axis_[1] == axis_[2] || axis_[0] == axis_[2])
    throw Error("the root '" + root.name +
                "' needs three rotational DOF about different axes for heading-relative features");
  if (convention_ == Convention::acclaim) {
    c_ = root.axis_matrix;
    c_inv_ = root.axis_matrix_inv;
  }
}

std::array<double, 3> RootHeading::split(const float* row, AngleUnit unit, double near_heading) const {
  const double to_rad = unit == AngleUnit::degrees ? deg2rad(1.0) : 1.0;
  // Acclaim: the first DOF is applied first (rightmost factor); BVH: the first
  // channel is the leftmost factor.
  Mat3 r = Mat3::identity();
  for (int k = 0; k < 3; ++k) {
    const Mat3 a =
        axis_rotation(axis_[static_cast<std::size_t>(k)], row[channel_[static_cast<std::size_t>(k)]] * to_rad);
    r = convention_ == Convention::acclaim ? a * r : r * a;
  }
  const Mat3 g = convention_ == Convention::acclaim ? c_ * r * c_inv_ : r;
  return euler_from_matrix(g, {1, 0, 2}, {near_heading, 0.0, 0.0});
}

void RootHeading::compose(const std::array<double, 3>& hpr, float* row, AngleUnit unit) const {
  const double to_deg = unit == AngleUnit::degrees ? 1.0 : rad2deg(1.0);
  const Mat3 g =
      axis_rotation(1, deg2rad(hpr[0])) * axis_rotation(0, deg2rad(hpr[1])) * axis_rotation(2, deg2rad(hpr[2]));
  const Mat3 r = convention_ == Convention::acclaim ? c_inv_ * g * c_ : g;
  // Euler order of the factors, leftmost first.
  std::array<int, 3> axes = axis_, ch = channel_;
  if (convention_ == Convention::acclaim) {
    std::swap(axes[0], axes[2]);
    std::swap(ch[0], ch[2]);
  }
  std::array<double, 3> near;
  for (int k = 0; k < 3; ++k) near[static_cast<std::size_t>(k)] = row[ch[static_cast<std::size_t>(k)]] * to_deg;
  const std::array<double, 3> e = euler_from_matrix(r, axes, near);
  for (int k = 0; k < 3; ++k)
    row[ch[static_cast<std::size_t>(k)]] = static_cast<float>(e[static_cast<std::size_t>(k)] / to_deg);
}

}  // namespace motiongen::features
