// Animated skeletons from 3D scene files (FBX, glTF 2.0, Collada, ...) through
// assimp: the animation sampled at its frame rate into a Clip of the file's
// rig, in the BVH convention, so that it is recognised, continued and
// repaired like a BVH of that rig (a Mixamo FBX through the built-in map).
//
// Joints: the nodes the animation moves and the nodes between them and the
// lowest node above them all, minus scene nodes at the top that hold still and
// have one joint below them (an armature object): their transform is applied
// to the joints. The rig's rest pose is the node tree as stored (FBX: the
// bind pose; glTF: the nodes' own transforms); each joint's OFFSET is its rest
// position relative to its parent in world axes, so that every rotation zero
// is that rest pose, and a frame's rotation is the world rotation of the joint
// relative to its rest. Channels: the root Xposition Yposition Zposition, and
// Zrotation Xrotation Yrotation for every joint. Leaf joints get no End Site.
// Lengths are the file's world units (as assimp gives them, scale included).
#pragma once

#include <string>

#include "motiongen/mocap/clip.h"

namespace motiongen::scene {

struct SceneOptions {
  int animation = 0;  // which of the file's animations
  double fps = 0;     // sampling rate; 0: one frame per key, at the keys' spacing (a whole rate within float rounding)
};

// Throws Error naming the file: unreadable, no animation, no joints, or a
// joint scaled unevenly.
Clip load_scene(const std::string& path, const SceneOptions& options = {});

// Extensions load_scene reads ("fbx", "glb", "gltf", "dae").
bool is_scene_extension(const std::string& ext);

// Makes load_motion read those extensions with load_scene (LoadOptions::fps
// as SceneOptions::fps). Idempotent.
void register_scene_readers();

}  // namespace motiongen::scene
