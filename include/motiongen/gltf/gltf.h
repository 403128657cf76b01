// glTF 2.0 output: a clip as a skinned skeleton with one animation, for
// Blender, three.js and game engines.
//
// The skeleton is written in the BVH convention (an ASF clip goes through
// acclaim_to_bvh first): one joint node per joint, at its OFFSET from its
// parent, named as the joint; a skin over all of them with inverse bind
// matrices of the rest pose (every rotation zero); no mesh. The animation
// holds one rotation channel per joint that rotates (unit quaternions x y z w,
// the joint's local rotation R) and a translation channel per joint with
// position channels (the root), keyed
// at every frame time f / fps with LINEAR interpolation. Lengths stay in the
// skeleton's units (glTF reads them as metres).
#pragma once

#include <string>

#include "motiongen/mocap/clip.h"

namespace motiongen::gltf {

struct GltfSettings {
  bool binary = true;  // .glb (one file) or .gltf (JSON with the buffer embedded as base64)
};

// The file's bytes. Throws Error for a clip without its skeleton's full
// channel layout.
std::string write_gltf(const Clip& clip, const GltfSettings& settings = {});

}  // namespace motiongen::gltf
