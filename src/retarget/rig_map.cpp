// Skeleton maps: the built-in ones, detection from joint names, map files.
#include "motiongen/retarget/rig_map.h"

#include <algorithm>
#include <cctype>
#include <unordered_map>
#include <unordered_set>

#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/text.h"

namespace motiongen::retarget {

namespace {

struct Builtin {
  RigMap map;
  std::vector<std::string> signature;  // joints (without prefix) only this kind of rig has
};

RigMap make(std::string name, std::vector<std::pair<const char*, const char*>> pairs) {
  RigMap m;
  m.name = std::move(name);
  for (const auto& [bone, joint] : pairs) m.entries.push_back({bone, joint, 0});
  return m;
}

// The left side; the right side is the same with l -> r, Left -> Right.
const std::vector<std::pair<const char*, const char*>> kCmuBvhLeft = {
    {"lhipjoint", "LHipJoint"},  {"lfemur", "LeftUpLeg"},        {"ltibia", "LeftLeg"},
    {"lfoot", "LeftFoot"},       {"ltoes", "LeftToeBase"},       {"lclavicle", "LeftShoulder"},
    {"lhumerus", "LeftArm"},     {"lradius", "LeftForeArm"},     {"lwrist", "LeftHand"},
    {"lhand", "LeftFingerBase"}, {"lfingers", "LeftHandIndex1"}, {"lthumb", "LThumb"}};
const std::vector<std::pair<const char*, const char*>> kMixamoLeft = {
    {"lfemur", "LeftUpLeg"},        {"ltibia", "LeftLeg"},         {"lfoot", "LeftFoot"},
    {"ltoes", "LeftToeBase"},       {"lclavicle", "LeftShoulder"}, {"lhumerus", "LeftArm"},
    {"lradius", "LeftForeArm"},     {"lwrist", "LeftHand"},        {"lhand", "LeftHand"},
    {"lfingers", "LeftHandIndex1"}, {"lthumb", "LeftHandThumb1"}};
const std::vector<std::pair<const char*, const char*>> kPymoLeft = {
    {"lfemur", "LeftUpLeg"},       {"ltibia", "LeftLeg"},        {"lfoot", "LeftFoot"},       {"ltoes", "LeftToeBase"},
    {"lclavicle", "LeftShoulder"}, {"lhumerus", "LeftArm"},      {"lradius", "LeftForeArm"},  {"lwrist", "LeftHand"},
    {"lhand", "LeftHand"},         {"lfingers", "LeftHand_End"}, {"lthumb", "LeftHandThumb1"}};

std::string right_of(const std::string& s) {
  if (s.rfind("Left", 0) == 0) return "Right" + s.substr(4);
  if (s.rfind("L", 0) == 0) return "R" + s.substr(1);
  if (s.rfind("l", 0) == 0) return "r" + s.substr(1);
  return s;
}

RigMap with_sides(std::string name, std::vector<std::pair<const char*, const char*>> middle,
                  const std::vector<std::pair<const char*, const char*>>& left) {
  RigMap m = make(std::move(name), std::move(middle));
  const std::size_t n = m.entries.size();
  for (const auto& [bone, joint] : left) m.entries.push_back({bone, joint, 0});
  for (std::size_t i = n, e = m.entries.size(); i < e; ++i)
    m.entries.push_back({right_of(m.entries[i].bone), right_of(m.entries[i].joint), 0});
  return m;
}

const std::vector<Builtin>& builtins() {
  static const std::vector<Builtin> maps = [] {
    std::vector<Builtin> v;
    v.push_back({with_sides("cmu-bvh",
                            {{"root", "Hips"},
                             {"lowerback", "LowerBack"},
                             {"upperback", "Spine"},
                             {"thorax", "Spine1"},
                             {"lowerneck", "Neck"},
                             {"upperneck", "Neck1"},
                             {"head", "Head"}},
                            kCmuBvhLeft),
                 {"LowerBack", "LHipJoint"}});
    v.push_back({with_sides("mixamo",
                            {{"root", "Hips"},
                             {"lowerback", "Spine"},
                             {"upperback", "Spine1"},
                             {"thorax", "Spine2"},
                             {"lowerneck", "Neck"},
                             {"head", "Head"}},
                            kMixamoLeft),
                 {"Spine1", "Neck"}});
    v.push_back({with_sides("pymo-23", {{"root", "Hips"}, {"upperback", "Spine"}, {"head", "Head"}}, kPymoLeft),
                 {"LeftHand_End", "RightHand_End"}});
    {
      // ASF names: every CMU/HDM05 bone carried by the joint of its own name.
      std::vector<std::pair<const char*, const char*>> mid = {
          {"root", "root"},     {"lowerback", "lowerback"}, {"upperback", "upperback"},
          {"thorax", "thorax"}, {"lowerneck", "lowerneck"}, {"upperneck", "upperneck"},
          {"head", "head"}};
      std::vector<std::pair<const char*, const char*>> left;
      for (const auto& entry : kCmuBvhLeft) left.emplace_back(entry.first, entry.first);
      v.push_back({with_sides("asf", mid, left), {"lfemur", "rfemur"}});
    }
    return v;
  }();
  return maps;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The rig's joints by their name without `prefix` (where they have it),
// lower-cased: the names a map's joints are looked up by.
std::unordered_map<std::string, std::string> joints_by_name(const Skeleton& rig, const std::string& prefix) {
  std::unordered_map<std::string, std::string> names;
  for (const Bone& b : rig.bones()) {
    const bool has = !prefix.empty() && b.name.compare(0, prefix.size(), prefix) == 0;
    names.emplace(lower(has ? b.name.substr(prefix.size()) : b.name), b.name);
  }
  return names;
}

}  // namespace

const std::string* RigMap::joint_for(const std::string& bone) const {
  for (const MapEntry& e : entries)
    if (e.bone == bone) return &e.joint;
  return nullptr;
}

const std::vector<std::string>& required_bones() {
  static const std::vector<std::string> bones = {"root",  "lfemur",   "ltibia",  "lfoot",    "rfemur",  "rtibia",
                                                 "rfoot", "lhumerus", "lradius", "rhumerus", "rradius", "head"};
  return bones;
}

const std::vector<RigMap>& builtin_maps() {
  static const std::vector<RigMap> maps = [] {
    std::vector<RigMap> v;
    for (const Builtin& b : builtins()) v.push_back(b.map);
    return v;
  }();
  return maps;
}

std::optional<RigMap> detect_map(const Skeleton& rig, std::string* why) {
  std::optional<RigMap> best;
  std::size_t best_count = 0;
  std::vector<std::string> closest_missing;
  std::string closest_name;
  for (const Builtin& b : builtins()) {
    // A prefix on the joints (Mixamo's "mixamorig:"), read off the joint
    // named as the map's root ("mixamorig:Hips"; the rig's root may be
    // another joint above it). Names compare without case.
    const std::string map_root = lower(*b.map.joint_for("root"));
    std::string prefix;
    for (const Bone& bone : rig.bones()) {
      const std::string n = lower(bone.name);
      if (n.size() > map_root.size() && n.compare(n.size() - map_root.size(), map_root.size(), map_root) == 0) {
        prefix = bone.name.substr(0, n.size() - map_root.size());
        break;
      }
    }
    const std::unordered_map<std::string, std::string> names = joints_by_name(rig, prefix);
    std::vector<std::string> missing;
    for (const std::string& bone : required_bones())
      if (!names.count(lower(*b.map.joint_for(bone)))) missing.push_back(*b.map.joint_for(bone));
    for (const std::string& sig : b.signature)
      if (!names.count(lower(sig))) missing.push_back(sig);
    if (!missing.empty()) {
      if (closest_name.empty() || missing.size() < closest_missing.size()) {  // ties: the earlier map
        closest_missing = missing;
        closest_name = b.map.name;
      }
      continue;
    }
    RigMap m;
    m.name = b.map.name;
    for (const MapEntry& e : b.map.entries)
      if (const auto it = names.find(lower(e.joint)); it != names.end()) m.entries.push_back({e.bone, it->second, 0});
    if (!best || m.entries.size() > best_count) {
      best_count = m.entries.size();
      best = std::move(m);
    }
  }
  if (!best && why) {
    std::string list;
    for (std::size_t i = 0; i < closest_missing.size() && i < 4; ++i)
      list += (i ? ", " : "") + text::quote(closest_missing[i]);
    *why = "the closest built-in map (" + closest_name + ") needs the joints " + list;
  }
  return best;
}

RigMap detect_map_or_throw(const Skeleton& rig, const std::string& rig_file) {
  std::string why;
  if (std::optional<RigMap> m = detect_map(rig, &why)) return *m;
  throw Error("no built-in skeleton map fits this rig's joint names: " + why +
                  "; write a map file (one 'MODEL_BONE RIG_JOINT' pair per line, e.g. 'lfemur LeftThigh'; "
                  "`motiongen retarget --print-map asf` shows the bones) and pass it with --map FILE",
              rig_file);
}

RigMap parse_map(const std::string& text_in, const std::string& path, const Skeleton& rig) {
  RigMap m;
  m.name = path;
  std::unordered_set<std::string> seen;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text_in.size()) {
    const std::size_t end = std::min(text_in.find('\n', pos), text_in.size());
    std::string_view line(text_in.data() + pos, end - pos);
    ++line_no;
    pos = end + 1;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    std::vector<std::string> tokens;
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && text::is_space(line[i])) ++i;
      std::size_t j = i;
      while (j < line.size() && !text::is_space(line[j])) ++j;
      if (j > i) tokens.emplace_back(line.substr(i, j - i));
      i = j;
    }
    if (tokens.empty()) continue;
    if (tokens.size() != 2)
      throw Error("expected 'MODEL_BONE RIG_JOINT' (two names), found " + std::to_string(tokens.size()) + " fields",
                  path, line_no);
    if (rig.find_bone(tokens[1]) < 0) {
      // Else the one joint named so without case, or after a prefix ending in ':'
      // (a map written for `Hips` fits a `mixamorig:Hips` rig).
      const std::string want = lower(tokens[1]);
      std::string found;
      int matches = 0;
      for (const Bone& b : rig.bones()) {
        const std::string n = lower(b.name);
        const bool after_prefix = n.size() > want.size() && n.compare(n.size() - want.size(), want.size(), want) == 0 &&
                                  n[n.size() - want.size() - 1] == ':';
        if (n == want || after_prefix) {
          found = b.name;
          ++matches;
        }
      }
      if (matches != 1)
        throw Error(
            "the rig has no joint " + text::quote(tokens[1]) + " (for the model bone " + text::quote(tokens[0]) + ")",
            path, line_no);
      tokens[1] = found;
    }
    if (!seen.insert(tokens[0]).second)
      throw Error("the model bone " + text::quote(tokens[0]) + " is mapped twice", path, line_no);
    m.entries.push_back({tokens[0], tokens[1], line_no});
  }
  if (m.entries.empty()) throw Error("the map names no bones", path);
  return m;
}

RigMap load_map(const std::string& path, const Skeleton& rig) { return parse_map(read_file(path), path, rig); }

std::string map_text(const RigMap& map) {
  std::string out = "# motiongen skeleton map (" + map.name + "): MODEL_BONE RIG_JOINT\n";
  for (const MapEntry& e : map.entries) out += e.bone + " " + e.joint + "\n";
  return out;
}

}  // namespace motiongen::retarget
