// libFuzzer target: skeleton map files (--map). Any input must parse or throw
// motiongen::Error naming the map file and line (one line); a map that
// parses either builds a retargeter between a fixed model skeleton and a
// fixed rig, whose round trip of a frame stays finite, or throws one line.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fuzz_support.h"
#include "motiongen/mocap/bvh.h"
#include "motiongen/mocap/convert.h"
#include "motiongen/mocap/error.h"
#include "motiongen/retarget/retarget.h"

namespace {

// A small rig; `names` gives each joint's name (the rig's, or the ASF's).
std::string rig_text(const char* const* names) {
  const int parent[] = {-1, 0, 1, 2, 0, 4, 5, 0, 7, 8, 7, 10, 7, 12};
  const char* offset[] = {"0 10 0", "1 -1 0", "0 -4 0", "0 -4 0", "-1 -1 0", "0 -4 0", "0 -4 0",
                          "0 2 0",  "2 3 0",  "3 0 0",  "-2 3 0", "-3 0 0",  "0 4 0"};
  std::string out = "HIERARCHY\n";
  int depth[14] = {0};
  std::vector<int> open;
  for (int j = 0; j < 13; ++j) {
    while (!open.empty() && open.back() != parent[j]) {
      out += "}\n";
      open.pop_back();
    }
    depth[j] = static_cast<int>(open.size());
    out += std::string(j == 0 ? "ROOT " : "JOINT ") + names[j] + "\n{\nOFFSET " + offset[j] + "\n" +
           (j == 0 ? "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                   : "CHANNELS 3 Zrotation Xrotation Yrotation\n");
    bool leaf = true;
    for (int k = j + 1; k < 13; ++k) leaf = leaf && parent[k] != j;
    if (leaf) out += "End Site\n{\nOFFSET 0 1 0\n}\n";
    open.push_back(j);
  }
  while (!open.empty()) {
    out += "}\n";
    open.pop_back();
  }
  out += "MOTION\nFrames: 1\nFrame Time: 0.01\n";
  for (int c = 0; c < 6 + 12 * 3; ++c) out += c ? " 5" : "5";
  return out + "\n";
}

const char* const kRig[] = {"Hips",  "LeftUpLeg", "LeftLeg",     "LeftFoot", "RightUpLeg",   "RightLeg", "RightFoot",
                            "Spine", "LeftArm",   "LeftForeArm", "RightArm", "RightForeArm", "Head"};
const char* const kAsf[] = {"root",   "lfemur",   "ltibia",  "lfoot",    "rfemur",  "rtibia", "rfoot",
                            "thorax", "lhumerus", "lradius", "rhumerus", "rradius", "head"};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const motiongen::Clip rig = motiongen::parse_bvh(rig_text(kRig));
  static const motiongen::Clip model = motiongen::bvh_to_acclaim(motiongen::parse_bvh(rig_text(kAsf)));
  const std::string text(reinterpret_cast<const char*>(data), size);
  motiongen::retarget::RigMap map;
  try {
    map = motiongen::retarget::parse_map(text, "rig.map", *rig.skeleton());
  } catch (const motiongen::Error& e) {
    if (!one_line_naming(e, "rig.map")) std::abort();
    return 0;
  }
  try {
    const motiongen::retarget::Retargeter rt(model.skeleton(), rig.skeleton(), map);
    const motiongen::Clip back = rt.to_rig(rt.to_model(rig));
    for (float v : back.data())
      if (!std::isfinite(v)) std::abort();
  } catch (const motiongen::Error& e) {
    if (std::string(e.what()).find('\n') != std::string::npos) std::abort();
  }
  return 0;
}
