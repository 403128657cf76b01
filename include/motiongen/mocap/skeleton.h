// Skeleton: the immutable, validated runtime description of a hierarchy.
//
// One type serves both conventions our formats use:
//  - Acclaim (ASF/AMC): bone b is a segment from its parent's end point along
//    `direction * length`; its world rotation is G_b = G_parent * C_b * R_b * C_b^-1
//    with C_b from the ASF `axis` and R_b composed from the DOF in file order
//    (the first listed DOF is applied first: `dof rx ry rz` -> R = Rz*Ry*Rx).
//  - BVH: joint j sits at `offset` from its parent joint; W_j = W_parent * R_j
//    with R_j composed from the channels in file order (the first listed
//    channel is the leftmost factor: `Zrotation Xrotation Yrotation` -> Rz*Rx*Ry).
//
// Skeletons are built by SkeletonBuilder from a permissive RawSkeleton, which
// validates names, parents, DOF and limits and sorts bones so that every
// parent precedes its children (index 0 is the root).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "motiongen/mocap/math.h"

namespace motiongen {

enum class Convention { acclaim, bvh };
enum class AngleUnit { degrees, radians };

// One channel of motion data: a rotation or translation about/along an axis,
// or the Acclaim bone-length change `l`.
enum class Dof { rx, ry, rz, tx, ty, tz, l };

std::string_view dof_name(Dof d);                      // "rx", ..., "l"
std::optional<Dof> dof_from_name(std::string_view s);  // case-insensitive
inline bool is_rotation(Dof d) { return d == Dof::rx || d == Dof::ry || d == Dof::rz; }
inline bool is_translation(Dof d) { return d == Dof::tx || d == Dof::ty || d == Dof::tz; }
inline int dof_axis(Dof d) {  // 0,1,2 for x,y,z; -1 for l
  switch (d) {
    case Dof::rx:
    case Dof::tx:
      return 0;
    case Dof::ry:
    case Dof::ty:
      return 1;
    case Dof::rz:
    case Dof::tz:
      return 2;
    case Dof::l:
      return -1;
  }
  return -1;
}

struct Limit {
  double min = 0, max = 0;  // may be +-infinity
};

struct Bone {
  std::string name;
  int parent = -1;                 // index into Skeleton::bones(); -1 for the root
  Vec3 direction;                  // unit vector (zero for zero-length bones)
  double length = 0;               // in the skeleton's length unit
  Vec3 offset;                     // direction * length (BVH OFFSET)
  Vec3 axis_degrees;               // Acclaim `axis` angles (root: `orientation`)
  std::string axis_order = "XYZ";  // Acclaim axis order, first letter applied first
  Mat3 axis_matrix;                // C
  Mat3 axis_matrix_inv;            // C^-1
  std::vector<Dof> dofs;           // in file order
  std::vector<Limit> limits;       // empty, or one per DOF
  std::optional<Vec3> end_site;    // BVH `End Site` offset
  int first_channel = 0;           // index of dofs[0] in a clip of this skeleton
  int id = 0;                      // ASF `id` (0 where absent)
  std::vector<int> children;       // indices, in file order
};

struct Units {
  double mass = 1.0;
  double length = 1.0;  // ASF `length` scale as written (e.g. 0.45)
  AngleUnit angle = AngleUnit::degrees;
};

class Skeleton {
 public:
  Skeleton() = default;
  Skeleton(const Skeleton&) = delete;  // holds views into its own names
  Skeleton& operator=(const Skeleton&) = delete;

  Convention convention() const { return convention_; }
  const std::string& name() const { return name_; }
  const Units& units() const { return units_; }
  const std::vector<Bone>& bones() const { return bones_; }
  const Bone& bone(int i) const { return bones_[static_cast<std::size_t>(i)]; }
  int bone_count() const { return static_cast<int>(bones_.size()); }
  int channel_count() const { return channel_count_; }
  // "bone.dof" for every channel, in channel order (bone order, DOF in file order).
  const std::vector<std::string>& channel_names() const { return channel_names_; }
  // Index of the bone with this name, or -1.
  int find_bone(std::string_view name) const;
  // Index of the channel "bone.dof", or -1.
  int find_channel(std::string_view name) const;
  // Acclaim root position / BVH root offset.
  Vec3 root_position() const { return bones_.empty() ? Vec3{} : bones_[0].offset; }
  // Version string from ASF `:version` (empty for BVH).
  const std::string& version() const { return version_; }
  const std::string& documentation() const { return documentation_; }

 private:
  friend class SkeletonBuilder;
  Convention convention_ = Convention::acclaim;
  std::string name_;
  std::string version_;
  std::string documentation_;
  Units units_;
  std::vector<Bone> bones_;
  std::vector<std::string> channel_names_;
  std::unordered_map<std::string_view, int> bone_index_;
  std::unordered_map<std::string_view, int> channel_index_;
  int channel_count_ = 0;
};

// Permissive parse result; everything a builder needs to validate, with the
// source line of each item for error messages.
struct RawBone {
  std::string name;
  int line = 0;  // where the bone's definition starts
  int id = 0;
  std::optional<Vec3> direction;  // Acclaim
  std::optional<double> length;   // Acclaim
  std::optional<Vec3> offset;     // BVH
  Vec3 axis_degrees;
  std::string axis_order = "XYZ";
  std::vector<std::string> dofs;  // tokens as written
  int dof_line = 0;
  std::vector<Limit> limits;
  int limits_line = 0;
  std::optional<Vec3> end_site;
  std::string parent;  // BVH: known at parse time; Acclaim: from :hierarchy
};

struct RawHierarchyEntry {
  std::string parent;
  std::vector<std::string> children;
  int line = 0;
};

struct RawSkeleton {
  Convention convention = Convention::acclaim;
  std::string name;
  std::string version;
  std::string documentation;
  Units units;
  RawBone root;                              // name "root" for Acclaim
  std::vector<RawBone> bones;                // excluding the root, in file order
  std::vector<RawHierarchyEntry> hierarchy;  // Acclaim only
  int hierarchy_line = 0;                    // 0: no :hierarchy section
  bool has_root = false;
  int root_line = 0;
};

class SkeletonBuilder {
 public:
  // Validates and builds; throws Error with the offending line on failure.
  static std::shared_ptr<const Skeleton> build(const RawSkeleton& raw);
};

// C = R_{order[2]} * R_{order[1]} * R_{order[0]} (first letter applied first).
Mat3 acclaim_axis_matrix(Vec3 degrees, std::string_view order);

}  // namespace motiongen
