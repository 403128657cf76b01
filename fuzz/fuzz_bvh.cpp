// libFuzzer target: BVH parser. Any input must parse or throw
// motiongen::Error; parsed clips round-trip exactly and FK runs.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "motiongen/mocap/bvh.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/fk.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  motiongen::Clip clip;
  try {
    clip = motiongen::parse_bvh(text);
  } catch (const motiongen::Error&) {
    return 0;
  }
  const motiongen::Clip again = motiongen::parse_bvh(motiongen::write_bvh(clip));
  if (again.data() != clip.data()) std::abort();
  if (clip.frames() * clip.skeleton()->bone_count() < 100000) motiongen::forward_kinematics(clip);
  return 0;
}
