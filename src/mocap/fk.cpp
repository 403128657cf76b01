#include "motiongen/mocap/fk.h"

#include <algorithm>
#include <memory>

#include "motiongen/mocap/error.h"

namespace motiongen {

JointPositions forward_kinematics(const Clip& clip) { return forward_kinematics(clip, nullptr, nullptr); }

JointPositions forward_kinematics(const Clip& clip, std::vector<Mat3>* local_out, std::vector<Mat3>* world_out) {
  if (!clip.skeleton() || !clip.has_full_layout())
    throw Error("forward kinematics needs every channel of the skeleton, in its order");
  const Skeleton& sk = *clip.skeleton();
  const bool acclaim = sk.convention() == Convention::acclaim;
  const double to_rad = clip.angle_unit() == AngleUnit::degrees ? deg2rad(1.0) : 1.0;
  const int nb = sk.bone_count();

  JointPositions out;
  out.frames = clip.frames();
  for (int b = 0; b < nb; ++b) {
    out.names.push_back(sk.bone(b).name);
    out.parents.push_back(sk.bone(b).parent);
    out.bone_of_point.push_back(b);
  }
  if (!acclaim) {
    for (int b = 0; b < nb; ++b) {
      if (!sk.bone(b).end_site) continue;
      out.names.push_back(sk.bone(b).name + ".end");
      out.parents.push_back(b);
      out.bone_of_point.push_back(b);
    }
  }
  out.points = static_cast<int>(out.names.size());
  out.xyz.resize(static_cast<std::size_t>(out.frames) * static_cast<std::size_t>(out.points));

  const std::size_t frame_bones = static_cast<std::size_t>(out.frames) * static_cast<std::size_t>(nb);
  if (local_out) local_out->assign(frame_bones, Mat3::identity());
  if (world_out) world_out->assign(frame_bones, Mat3::identity());
  std::vector<Mat3> global(static_cast<std::size_t>(nb));  // scratch, reused per frame
  for (int f = 0; f < clip.frames(); ++f) {
    const std::size_t frame_base = static_cast<std::size_t>(f) * static_cast<std::size_t>(nb);
    const float* row = clip.row(f);
    Vec3* pos = out.xyz.data() + static_cast<std::size_t>(f) * static_cast<std::size_t>(out.points);
    int end_point = nb;
    for (int b = 0; b < nb; ++b) {
      const Bone& bone = sk.bone(b);
      Mat3 local = Mat3::identity();
      Vec3 translation{};
      bool translated[3] = {false, false, false};
      double length = bone.length;
      for (std::size_t d = 0; d < bone.dofs.size(); ++d) {
        const double v = row[static_cast<std::size_t>(bone.first_channel) + d];
        const Dof dof = bone.dofs[d];
        if (is_rotation(dof)) {
          const Mat3 r = axis_rotation(dof_axis(dof), v * to_rad);
          local = acclaim ? r * local : local * r;
        } else if (is_translation(dof)) {
          translation[dof_axis(dof)] += v;
          translated[dof_axis(dof)] = true;
        } else {
          length += v;
        }
      }
      const bool root = bone.parent < 0;
      const Mat3& parent_rot = root ? Mat3::identity() : global[static_cast<std::size_t>(bone.parent)];
      const Vec3 parent_pos = root ? Vec3{} : pos[bone.parent];
      if (acclaim) {
        const Mat3 relative = bone.axis_matrix * local * bone.axis_matrix_inv;
        const Mat3 g = parent_rot * relative;
        global[static_cast<std::size_t>(b)] = g;
        if (local_out) (*local_out)[frame_base + static_cast<std::size_t>(b)] = relative;
        if (root) {
          pos[b] = bone.offset + translation;
        } else {
          const Vec3 t = parent_rot * (bone.axis_matrix * translation);
          pos[b] = parent_pos + t + g * (length * bone.direction);
        }
      } else {
        // A position channel replaces that axis of the OFFSET (as Blender and
        // most BVH tools read it: the root's channels are its absolute position).
        Vec3 at = bone.offset;
        for (int k = 0; k < 3; ++k)
          if (translated[k]) at[k] = translation[k];
        global[static_cast<std::size_t>(b)] = parent_rot * local;
        if (local_out) (*local_out)[frame_base + static_cast<std::size_t>(b)] = local;
        pos[b] = parent_pos + parent_rot * at;
        if (bone.end_site) pos[end_point++] = pos[b] + global[static_cast<std::size_t>(b)] * *bone.end_site;
      }
      if (world_out) (*world_out)[frame_base + static_cast<std::size_t>(b)] = global[static_cast<std::size_t>(b)];
    }
  }
  return out;
}

double rest_leg_length(const Skeleton& skeleton) {
  std::shared_ptr<const Skeleton> view(std::shared_ptr<const Skeleton>{}, &skeleton);  // non-owning
  const JointPositions rest = forward_kinematics(Clip::zeros(view, 120, 1));
  if (rest.points == 0) throw Error("the skeleton has no bones");
  double lowest = rest.at(0, 0)[1];
  for (int p = 1; p < rest.points; ++p) lowest = std::min(lowest, rest.at(0, p)[1]);
  const double leg = rest.at(0, 0)[1] - lowest;
  if (!(leg > 0))
    throw Error("no point of the skeleton's rest pose lies below its root: no leg length to scale root motion by");
  return leg;
}

}  // namespace motiongen
