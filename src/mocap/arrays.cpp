#include "motiongen/mocap/arrays.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "motiongen/mocap/error.h"
#include "motiongen/mocap/fk.h"

namespace motiongen {

ArrayContent array_content_from_name(const std::string& name) {
  if (name == "channels") return ArrayContent::channels;
  if (name == "positions") return ArrayContent::positions;
  if (name == "rotations") return ArrayContent::rotations;
  throw Error("array content must be channels, positions or rotations, not '" + name + "'");
}

std::string array_content_name(ArrayContent what) {
  switch (what) {
    case ArrayContent::channels:
      return "channels";
    case ArrayContent::positions:
      return "positions";
    case ArrayContent::rotations:
      return "rotations";
  }
  return "";
}

namespace {

std::vector<std::string> rotation_suffixes(RotationForm form) {
  switch (form) {
    case RotationForm::matrix:
      return {"m00", "m01", "m02", "m10", "m11", "m12", "m20", "m21", "m22"};
    case RotationForm::quat:
      return {"qw", "qx", "qy", "qz"};
    case RotationForm::expmap:
      return {"ex", "ey", "ez"};
    case RotationForm::sixd:
      return {"r00", "r10", "r20", "r01", "r11", "r21"};
  }
  return {};
}

}  // namespace

ClipArray clip_array(const Clip& clip, const ArraySettings& s) {
  ClipArray a;
  const std::size_t frames = static_cast<std::size_t>(clip.frames());
  if (s.what == ArrayContent::channels) {
    a.shape = {frames, static_cast<std::size_t>(clip.channels())};
    a.values.assign(clip.data().begin(), clip.data().end());
    a.names = clip.channel_names();
    a.columns = a.names;
    return a;
  }
  if (s.what == ArrayContent::positions) {
    const JointPositions p = forward_kinematics(clip);
    a.shape = {frames, static_cast<std::size_t>(p.points), 3};
    a.values.reserve(p.xyz.size() * 3);
    for (const Vec3& v : p.xyz) a.values.insert(a.values.end(), {v.x, v.y, v.z});
    a.names = p.names;
    a.parents = p.parents;
    for (const std::string& n : a.names)
      for (const char* axis : {".x", ".y", ".z"}) a.columns.push_back(n + axis);
    return a;
  }
  const std::vector<Mat3> r = joint_rotations(clip, s.space);
  const Skeleton& sk = *clip.skeleton();
  a.shape = {frames, static_cast<std::size_t>(sk.bone_count())};
  if (s.rotation == RotationForm::matrix)
    a.shape.insert(a.shape.end(), {3, 3});
  else
    a.shape.push_back(static_cast<std::size_t>(rotation_form_size(s.rotation)));
  const std::size_t k = static_cast<std::size_t>(rotation_form_size(s.rotation));
  a.values.resize(r.size() * k);
  for (std::size_t i = 0; i < r.size(); ++i) rotation_values(r[i], s.rotation, a.values.data() + i * k);
  const std::vector<std::string> suffixes = rotation_suffixes(s.rotation);
  for (const Bone& b : sk.bones()) {
    a.names.push_back(b.name);
    a.parents.push_back(b.parent);
    for (const std::string& x : suffixes) a.columns.push_back(b.name + "." + x);
  }
  return a;
}

std::string npy_bytes(const ClipArray& array, bool float64) {
  // Header: magic, version 1.0, a little-endian uint16 length, then a Python
  // dict literal padded with spaces and a newline to a multiple of 64 bytes.
  std::string shape = "(";
  for (std::size_t i = 0; i < array.shape.size(); ++i) shape += (i ? ", " : "") + std::to_string(array.shape[i]);
  shape += array.shape.size() == 1 ? ",)" : ")";
  std::string dict =
      std::string("{'descr': '") + (float64 ? "<f8" : "<f4") + "', 'fortran_order': False, 'shape': " + shape + ", }";
  const std::size_t unpadded = 10 + dict.size() + 1;
  dict.append((64 - unpadded % 64) % 64, ' ');
  dict += '\n';
  std::string out = "\x93NUMPY";
  out += static_cast<char>(1);
  out += static_cast<char>(0);
  const std::uint16_t len = static_cast<std::uint16_t>(dict.size());
  out += static_cast<char>(len & 0xff);
  out += static_cast<char>(len >> 8);
  out += dict;
  const std::size_t head = out.size();
  const std::size_t width = float64 ? 8 : 4;
  out.resize(head + array.values.size() * width);
  char* d = out.data() + head;
  for (double v : array.values) {  // x86-64 and aarch64 are little-endian, as '<' says
    if (float64) {
      std::memcpy(d, &v, 8);
    } else {
      const float f = static_cast<float>(v);
      std::memcpy(d, &f, 4);
    }
    d += width;
  }
  return out;
}

std::string csv_text(const ClipArray& array, bool float64) {
  std::string out;
  for (std::size_t i = 0; i < array.columns.size(); ++i) out += (i ? "," : "") + array.columns[i];
  out += '\n';
  const std::size_t per_row = std::max<std::size_t>(1, array.columns.size());
  char buf[32];
  for (std::size_t k = 0; k < array.values.size(); ++k) {
    const double v = float64 ? array.values[k] : static_cast<double>(static_cast<float>(array.values[k]));
    std::snprintf(buf, sizeof buf, float64 ? "%.17g" : "%.9g", v);
    out += buf;
    out += (k + 1) % per_row == 0 ? '\n' : ',';
  }
  return out;
}

}  // namespace motiongen
