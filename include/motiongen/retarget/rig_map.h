// Skeleton maps: for each bone of a model's skeleton (an ASF: the CMU
// 31-bone skeleton, the HDM05 ones), the rig joint that carries it.
//
// Built-in maps (see builtin_maps()):
//  - "asf":     joints named as the ASF bones (`root`, `lfemur`, ...), e.g. a
//               BVH written from an AMC by `motiongen convert`;
//  - "cmu-bvh": the CMU skeleton as BVH (`Hips`, `LHipJoint`, `LeftUpLeg`,
//               ..., `LowerBack`, `Spine`, `Spine1`, `Neck`, `Neck1`, ...): one
//               joint per ASF bone;
//  - "mixamo":  Mixamo's rig (`Hips`, `Spine`, `Spine1`, `Spine2`, `Neck`,
//               `Head`, `LeftUpLeg`, ...), with or without a `mixamorig:`
//               prefix (detection reads any prefix off the joint named as
//               the map's root; joints without it keep their names);
//  - "pymo-23": the 23-joint rig of PyMO's demo data (`Hips`, `Spine`,
//               `Head`, `LeftShoulder`, ..., `LeftHand_End`, ...).
// Several model bones may share one rig joint (Mixamo's `LeftHand` carries
// both `lwrist`, the forearm's twist, and `lhand`, the wrist's bend); each
// model bone takes what its DOF can of the joint's rotation, in chain order.
// Model bones a map leaves out are not seen by the rig: recognition leaves
// their DOF out, generation keeps them at rest.
//
// A map file (`--map FILE`) has one `MODEL_BONE RIG_JOINT` pair per line,
// separated by white space; `#` starts a comment; a rig joint is found by
// its exact name, else by the one name equal to it without case or after a
// prefix ending in ':' (so `--print-map mixamo` fits a `mixamorig:` rig); a
// model bone listed twice or a joint the rig does not have is an error
// naming FILE:LINE.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "motiongen/mocap/skeleton.h"

namespace motiongen::retarget {

struct MapEntry {
  std::string bone;   // model (ASF) bone name
  std::string joint;  // rig joint name, exactly as the rig spells it
  int line = 0;       // line in a map file (0: built in)
};

struct RigMap {
  std::string name;  // built-in map name, or the map file's path
  std::vector<MapEntry> entries;
  // The rig joint carrying `bone`, or nullptr.
  const std::string* joint_for(const std::string& bone) const;
};

// The model bones every map must place (a map without them cannot give the
// body's pose): the root, both legs down to the feet, both arms down to the
// forearms, and the head.
const std::vector<std::string>& required_bones();

// The built-in maps, as templates (rig joint names without any prefix).
const std::vector<RigMap>& builtin_maps();

// The built-in map that fits the rig's joint names: every required bone's
// joint present, and the joints only that kind of rig has (names compare
// without case; a prefix such as `mixamorig:`, read off the joint named as
// the map's root, is allowed; the rig's root may be a joint above that
// one); of several, the one placing the most bones. Entries whose joint
// the rig lacks are dropped (a rig without fingers). std::nullopt when none
// fits; `why` (optional) then names the closest map's first missing
// required joints.
std::optional<RigMap> detect_map(const Skeleton& rig, std::string* why = nullptr);

// detect_map or throw Error (file = `rig_file`) naming the first missing
// required bones and how to write a map file.
RigMap detect_map_or_throw(const Skeleton& rig, const std::string& rig_file);

// Parses a map file for this rig (errors carry FILE:LINE).
RigMap parse_map(const std::string& text, const std::string& path, const Skeleton& rig);
RigMap load_map(const std::string& path, const Skeleton& rig);

// The map as map-file text (a header comment, then one pair per line).
std::string map_text(const RigMap& map);

}  // namespace motiongen::retarget
