// Rigs for the retargeting tests, written as BVH text: a rig with Mixamo's
// standard joint names and proportions (Y up, centimetres, T-pose, facing
// +Z, Mixamo's channel order), and helpers that re-express a rig in other
// axes and units.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace motiongen::test_rigs {

struct JointSpec {
  std::string name;
  int parent;  // index into the list, -1 for the root
  double x, y, z;
  bool end = false;  // a leaf: gets an End Site at (0, 0, 0)
};

inline std::vector<JointSpec> mixamo_joints() {
  std::vector<JointSpec> j = {
      {"Hips", -1, 0, 100, 0},
      {"Spine", 0, 0, 10, 0.5},
      {"Spine1", 1, 0, 12, 0},
      {"Spine2", 2, 0, 13, -0.5},
      {"Neck", 3, 0, 15, 0},
      {"Head", 4, 0, 10, 2},
      {"HeadTop_End", 5, 0, 18, 2, true},
  };
  // Arms and legs, left then right (x mirrored).
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1 : -1;
    const char* L = side == 0 ? "Left" : "Right";
    auto name = [&](const char* part) { return std::string(L) + part; };
    const int sh = static_cast<int>(j.size());
    j.push_back({name("Shoulder"), 3, s * 6, 12, 0});
    j.push_back({name("Arm"), sh, s * 12, 0, 0});
    j.push_back({name("ForeArm"), sh + 1, s * 27, 0, 0});
    j.push_back({name("Hand"), sh + 2, s * 26, 0, 0});
    const int hand = sh + 3;
    j.push_back({name("HandThumb1"), hand, s * 3, -1, 3});
    j.push_back({name("HandThumb2"), hand + 1, s * 3, 0, 1, true});
    j.push_back({name("HandIndex1"), hand, s * 9, 0, 2});
    j.push_back({name("HandIndex2"), hand + 3, s * 4, 0, 0, true});
    const int up = static_cast<int>(j.size());
    j.push_back({name("UpLeg"), 0, s * 9, -6, 0});
    j.push_back({name("Leg"), up, 0, -42, 0});
    j.push_back({name("Foot"), up + 1, 0, -40, 0});
    j.push_back({name("ToeBase"), up + 2, 0, -8, 12});
    j.push_back({name("Toe_End"), up + 3, 0, 0, 8, true});
  }
  return j;
}

// BVH text of the rig with `frames` frames of its rest pose. `axes` turns
// each offset: "y-up" as is, "z-up" (x, y, z) -> (x, -z, y); `scale`
// multiplies every offset.
inline std::string rig_bvh(const std::vector<JointSpec>& joints, const std::string& prefix, int frames,
                           const std::string& axes = "y-up", double scale = 1.0) {
  std::string out = "HIERARCHY\n";
  std::vector<std::vector<int>> children(joints.size());
  for (std::size_t i = 1; i < joints.size(); ++i)
    children[static_cast<std::size_t>(joints[i].parent)].push_back(static_cast<int>(i));
  int channels = 0;
  char buf[256];
  auto emit = [&](auto&& self, int i, int depth) -> void {
    const JointSpec& s = joints[static_cast<std::size_t>(i)];
    const std::string pad(static_cast<std::size_t>(depth) * 2, ' ');
    double x = s.x * scale, y = s.y * scale, z = s.z * scale;
    if (axes == "z-up") {
      const double ny = -z, nz = y;
      y = ny;
      z = nz;
    }
    out += pad + (s.parent < 0 ? "ROOT " : "JOINT ") + prefix + s.name + "\n" + pad + "{\n";
    std::snprintf(buf, sizeof buf, "%s  OFFSET %.6f %.6f %.6f\n", pad.c_str(), x, y, z);
    out += buf;
    if (s.parent < 0) {
      out += pad + "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
      channels += 6;
    } else {
      out += pad + "  CHANNELS 3 Zrotation Xrotation Yrotation\n";
      channels += 3;
    }
    for (int c : children[static_cast<std::size_t>(i)]) self(self, c, depth + 1);
    if (s.end) out += pad + "  End Site\n" + pad + "  {\n" + pad + "    OFFSET 0 0 0\n" + pad + "  }\n";
    out += pad + "}\n";
  };
  emit(emit, 0, 0);
  out += "MOTION\nFrames: " + std::to_string(frames) + "\nFrame Time: 0.00833333\n";
  for (int f = 0; f < frames; ++f) {
    for (int c = 0; c < channels; ++c) out += c ? " 0" : "0";
    out += "\n";
  }
  return out;
}

inline std::string mixamo_bvh(const std::string& prefix, int frames, const std::string& axes = "y-up",
                              double scale = 1.0) {
  return rig_bvh(mixamo_joints(), prefix, frames, axes, scale);
}

// The rig under an extra root joint (an exporter's "Armature") with three
// position channels, every frame's values shifted by three zeros.
inline std::string with_extra_root(std::string text, const std::string& name = "Armature") {
  const std::size_t root = text.find("ROOT ");
  text.replace(root, 4, "JOINT");
  text.insert(root, "ROOT " + name + "\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition Zposition\n");
  text.insert(text.find("MOTION"), "}\n");
  std::size_t row = text.find('\n', text.find("Frame Time:")) + 1;
  while (row < text.size()) {
    text.insert(row, "0 0 0 ");
    row = text.find('\n', row);
    if (row == std::string::npos) break;
    ++row;
  }
  return text;
}

}  // namespace motiongen::test_rigs
