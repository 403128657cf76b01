// Retargeting through the rest poses: motion carried between a model's
// skeleton (an ASF) and a user's rig (a BVH, or another ASF) by a skeleton
// map, never by copying Euler values by name.
//
// Both skeletons are posed in their rest poses (the ASF's rest; the BVH's
// OFFSET pose, every channel zero, or the first frame of a `--rest` file).
// The rig's world axes are turned onto the model's by A, the signed axis
// permutation that takes the rig's up axis and its left hip's side onto the
// model's (up detected as the axis nearest to the feet-to-root direction,
// overridable). For each mapped bone b (rig joint j), Q_b is the smallest
// rotation taking the bone's rest direction in the model onto the rig's
// (turned by A): the direction from the bone's start to that of the first
// mapped bone below it whose joint is another one and lies elsewhere in both
// skeletons (a leaf: its own end, else its parent's Q). Then, frame by
// frame, with W the rig's world rotations (W0 at rest) and G the model's:
//   rig -> model:  G_b = A W_j W0_j^-1 A^-1 Q_b
//   model -> rig:  W_j = A^-1 G_b Q_b^-1 A W0_j   (b: the deepest bone on j)
// and each local rotation (C^-1 G_parent^-1 G C for an ASF bone,
// W_parent^-1 W for a BVH joint) is decomposed in the bone's own DOF order,
// against the parent's actual rotation, so that a bone with fewer DOF loses
// only what it cannot hold. A three-DOF bone whose next bone is a hinge (one
// DOF: CMU's knees and elbows) first turns about its own axis by the
// smallest angle that lets the hinge reach the rig's direction. The root: Q = identity; its position is turned
// by A and scaled by the ratio of the rest leg lengths (the root's height
// above the lowest mapped joint, along up), or by Settings::scale. All in
// double precision; one pass over the frames, no allocation per frame.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "motiongen/mocap/clip.h"
#include "motiongen/retarget/rig_map.h"

namespace motiongen::retarget {

struct Settings {
  // The rig's up axis: 1 (y) or 2 (z); default: detected from the rest pose.
  std::optional<int> up_axis;
  // Rig length units -> model units (multiplies the root's translation);
  // default: the ratio of the rest leg lengths.
  std::optional<double> scale;
  // The rig's rest pose: one frame of its channels (e.g. the first frame of
  // a `--rest` BVH); empty: every channel zero (the OFFSET pose).
  std::vector<float> rest_frame;
  void validate() const;  // throws Error
};

class Retargeter {
 public:
  // `model`: an ASF skeleton; `rig`: a BVH or ASF skeleton; `map`: model
  // bone -> rig joint. Throws Error for a map naming a bone the model lacks
  // (with the map file's line), a map whose joints do not nest as the model's
  // bones do, or a rig without the required bones.
  Retargeter(std::shared_ptr<const Skeleton> model, std::shared_ptr<const Skeleton> rig, RigMap map,
             Settings settings = {});
  ~Retargeter();
  Retargeter(Retargeter&&) noexcept;
  Retargeter& operator=(Retargeter&&) noexcept;

  // A clip of the rig (full layout) as a clip of the model (full layout,
  // the model's angle unit), same frames and rate. Bones the map leaves out
  // stay at rest.
  Clip to_model(const Clip& rig_clip) const;
  // A clip of the model (full layout) as a clip of the rig. Rig joints no
  // model bone drives (fingers, extra spine joints) and position channels
  // below the root take the values of `hold` (one frame of the rig's
  // channels, e.g. the input's last frame), else those of the rest pose.
  // `hold_model` (with `hold`): that frame on the model's skeleton; each
  // driven joint then keeps the local rotation by which `hold` differs from
  // `hold_model` carried onto the rig (what the model's DOF could not hold),
  // so that frames continuing `hold_model` continue `hold` without a jump.
  Clip to_rig(const Clip& model_clip, const std::vector<float>* hold = nullptr,
              const std::vector<float>* hold_model = nullptr) const;

  const std::shared_ptr<const Skeleton>& model() const;
  const std::shared_ptr<const Skeleton>& rig() const;
  const RigMap& map() const;
  // Model bones with DOF the map leaves out (recognition cannot see them).
  const std::vector<std::string>& unmapped_bones() const;
  // Rig joints with rotation channels no model bone is carried by.
  const std::vector<std::string>& ignored_joints() const;
  int up_axis() const;            // the rig's: 0 x, 1 y, 2 z
  double scale() const;           // rig length -> model length
  double rig_leg_length() const;  // in rig units
  // From the rig's leg length: "metres", "centimetres", "millimetres",
  // "inches", "CMU ASF units (1/0.45 inch)" or "unknown".
  std::string units_guess() const;
  // What the user should know (position channels below the root ignored, a
  // leg length that could not be measured, ...).
  const std::vector<std::string>& notes() const;

 private:
  struct Impl;
  static Mat3 twist_for_hinge(const Impl& s, const std::vector<Mat3>& w, std::size_t b, const Mat3& target);
  std::unique_ptr<Impl> impl_;
};

// 1 when frame 0 of a rig clip is a rest/T-pose frame before the motion
// (common in CMU-as-BVH files): at least 75 % of its rotation channels at
// their rest value (zero, or `rest_frame`'s) to within 0.001 degrees while
// frame 1 has at least 25 points fewer; else 0.
int leading_rest_frames(const Clip& rig_clip, const std::vector<float>& rest_frame = {});

}  // namespace motiongen::retarget
