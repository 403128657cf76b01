#include "motiongen/mocap/bvh.h"

#include <cctype>
#include <cmath>
#include <cstdio>

#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/text.h"

namespace motiongen {
namespace {

struct Token {
  std::string_view text;
  int line = 0;
  int column = 0;
};

std::optional<Dof> channel_dof(std::string_view name) {
  std::string l(name);
  for (char& c : l) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (l.size() != 9) return std::nullopt;
  const char axis = l[0];
  const std::string_view kind = std::string_view(l).substr(1);
  if (axis != 'x' && axis != 'y' && axis != 'z') return std::nullopt;
  const int a = axis - 'x';
  if (kind == "rotation") return static_cast<Dof>(static_cast<int>(Dof::rx) + a);
  if (kind == "position") return static_cast<Dof>(static_cast<int>(Dof::tx) + a);
  return std::nullopt;
}

const char* channel_name(Dof d) {
  switch (d) {
    case Dof::rx:
      return "Xrotation";
    case Dof::ry:
      return "Yrotation";
    case Dof::rz:
      return "Zrotation";
    case Dof::tx:
      return "Xposition";
    case Dof::ty:
      return "Yposition";
    case Dof::tz:
      return "Zposition";
    case Dof::l:
      break;
  }
  return "?";
}

class HierarchyParser {
 public:
  HierarchyParser(std::vector<Token> tokens, int end_line) : t_(std::move(tokens)), end_line_(end_line) {}

  RawSkeleton run() {
    RawSkeleton raw;
    raw.convention = Convention::bvh;
    raw.units.length = 1.0;
    raw.units.angle = AngleUnit::degrees;
    const Token& h = take("HIERARCHY");
    if (h.text != "HIERARCHY") fail(h.line, "expected 'HIERARCHY', found " + text::quote(h.text), h.column);
    const Token& r = take("ROOT");
    if (r.text != "ROOT") fail(r.line, "expected 'ROOT', found " + text::quote(r.text), r.column);
    raw.has_root = true;
    raw.root_line = r.line;
    raw.root.line = r.line;
    raw.root.name = name_after(r);
    joint_body(raw, raw.root, 0);
    if (pos_ < t_.size()) {
      const Token& x = t_[pos_];
      if (x.text == "ROOT") fail(x.line, "a second ROOT: files with several skeletons are not supported");
      fail(x.line, "expected 'MOTION' after the hierarchy, found " + text::quote(x.text), x.column);
    }
    return raw;
  }

 private:
  const Token& take(const char* what) {
    if (pos_ >= t_.size()) fail(end_line_, std::string("unexpected end of the hierarchy: expected ") + what);
    return t_[pos_++];
  }
  const Token* peek() const { return pos_ < t_.size() ? &t_[pos_] : nullptr; }

  std::string name_after(const Token& keyword) {
    std::string name;
    while (pos_ < t_.size() && t_[pos_].line == keyword.line && t_[pos_].text != "{") {
      if (!name.empty()) name += ' ';
      name += std::string(t_[pos_++].text);
    }
    if (name.empty()) fail(keyword.line, "joint name missing after " + text::quote(keyword.text));
    return name;
  }

  void expect(const char* what) {
    const Token& x = take(what);
    if (x.text != what) fail(x.line, std::string("expected '") + what + "', found " + text::quote(x.text), x.column);
  }

  Vec3 offset() {
    Vec3 v;
    for (int i = 0; i < 3; ++i) {
      const Token& x = take("3 OFFSET numbers");
      double d = 0;
      const auto st = text::parse_number(x.text, d);
      if (st != text::NumberStatus::ok) fail(x.line, "OFFSET: " + text::describe(st, x.text), x.column);
      v[i] = d;
    }
    return v;
  }

  void joint_body(RawSkeleton& raw, RawBone& bone, int depth) {
    if (depth > kMaxDepth) fail(bone.line, "joints nested deeper than " + std::to_string(kMaxDepth) + " levels");
    expect("{");
    bool has_offset = false, has_channels = false;
    const std::string name = bone.name;
    while (true) {
      const Token& x = take("'}'");
      if (x.text == "}") break;
      if (x.text == "OFFSET") {
        if (has_offset) fail(x.line, "joint '" + name + "' has two OFFSET lines");
        has_offset = true;
        bone.offset = offset();
      } else if (x.text == "CHANNELS") {
        if (has_channels) fail(x.line, "joint '" + name + "' has two CHANNELS lines");
        has_channels = true;
        const Token& n = take("a channel count");
        long long count = 0;
        if (!text::parse_int(n.text, count) || count < 0 || count > 6)
          fail(n.line, "CHANNELS count must be 0 to 6, found " + text::quote(n.text), n.column);
        bone.dof_line = x.line;
        for (long long i = 0; i < count; ++i) {
          const Token* c = peek();
          const auto dof = c ? channel_dof(c->text) : std::nullopt;
          if (!dof)
            fail(x.line, "CHANNELS " + std::to_string(count) + " lists " + std::to_string(i) + " channel names" +
                             (c ? " (then " + text::quote(c->text) + ")" : ""));
          ++pos_;
          bone.dofs.emplace_back(dof_name(*dof));
        }
        if (const Token* c = peek(); c && channel_dof(c->text))
          fail(x.line, "CHANNELS " + std::to_string(count) + " lists more channel names", c->column);
      } else if (x.text == "JOINT") {
        if (!has_offset) fail(x.line, "joint '" + name + "' has no OFFSET before its children");
        RawBone child;
        child.line = x.line;
        child.name = name_after(x);
        child.parent = name;
        raw.bones.push_back(RawBone{});
        const std::size_t slot = raw.bones.size() - 1;
        joint_body(raw, child, depth + 1);
        raw.bones[slot] = std::move(child);
      } else if (x.text == "End") {
        const Token& s = take("'Site'");
        if (s.text != "Site") fail(s.line, "expected 'Site' after 'End'", s.column);
        if (bone.end_site) fail(x.line, "joint '" + name + "' has two End Sites");
        expect("{");
        const Token& o = take("OFFSET");
        if (o.text != "OFFSET") fail(o.line, "End Site needs an OFFSET, found " + text::quote(o.text), o.column);
        bone.end_site = offset();
        const Token& close = take("'}'");
        if (close.text != "}")
          fail(close.line, "End Site may only hold an OFFSET, found " + text::quote(close.text), close.column);
      } else if (x.text == "MOTION" || x.text == "ROOT") {
        fail(x.line, "joint '" + name + "' is not closed with '}' before " + text::quote(x.text));
      } else {
        fail(x.line, "unexpected " + text::quote(x.text) + " in joint '" + name + "'", x.column);
      }
    }
    if (!has_offset) fail(bone.line, "joint '" + name + "' has no OFFSET");
  }

  static constexpr int kMaxDepth = 1000;
  std::vector<Token> t_;
  std::size_t pos_ = 0;
  int end_line_;
};

}  // namespace

Clip parse_bvh(std::string_view data) {
  text::LineReader reader(data);
  std::string_view line;
  std::vector<Token> tokens;
  int motion_line = 0;
  bool any_content = false;
  while (reader.next(line)) {
    text::Tokens t(line);
    std::string_view tok;
    while (t.next(tok)) {
      any_content = true;
      if (tok == "MOTION") {
        motion_line = reader.line_number();
        break;
      }
      tokens.push_back({tok, reader.line_number(), t.column()});
    }
    if (motion_line) {
      if (!t.empty_rest()) fail(motion_line, "unexpected text after 'MOTION'");
      break;
    }
  }
  if (!any_content) fail(0, "empty file: no BVH content");
  RawSkeleton raw = HierarchyParser(std::move(tokens), reader.line_number()).run();
  if (!motion_line) fail(reader.line_number(), "no MOTION section");
  auto skeleton = SkeletonBuilder::build(raw);
  const int channels = skeleton->channel_count();

  // "Frames: N" and "Frame Time: T", each on its own line.
  auto header = [&](std::string_view key, std::string_view& value) {
    while (reader.next(line)) {
      const std::string_view tl = text::trim(line);
      if (tl.empty()) continue;
      if (tl.substr(0, key.size()) != key)
        fail(reader.line_number(), "expected '" + std::string(key) + "', found " + text::quote(tl));
      value = text::trim(tl.substr(key.size()));
      return;
    }
    fail(reader.line_number(), "missing '" + std::string(key) + "'");
  };
  std::string_view value;
  header("Frames:", value);
  long long frames = 0;
  if (!text::parse_int(value, frames) || frames < 0)
    fail(reader.line_number(), "frame count must be a non-negative integer, found " + text::quote(value));
  header("Frame Time:", value);
  double frame_time = 0;
  if (text::parse_number(value, frame_time) != text::NumberStatus::ok || !(frame_time > 0))
    fail(reader.line_number(), "Frame Time must be a positive number, found " + text::quote(value));

  std::vector<float> values;
  // A frame row takes at least 2 bytes per channel: never reserve beyond what the file can hold.
  const std::size_t max_rows = reader.remaining_bytes() / (2 * static_cast<std::size_t>(std::max(channels, 1))) + 1;
  values.reserve(std::min(static_cast<std::size_t>(frames), max_rows) * static_cast<std::size_t>(channels));
  long long row = 0;
  while (reader.next(line)) {
    const int ln = reader.line_number();
    text::Tokens t(line);
    std::string_view tok;
    if (t.empty_rest()) continue;
    if (row >= frames) fail(ln, "more frame rows than 'Frames: " + std::to_string(frames) + "'");
    const std::size_t base = values.size();
    values.resize(base + static_cast<std::size_t>(channels));
    int got = 0;
    while (t.next(tok)) {
      if (got < channels) {
        const auto st = text::parse_number(tok, values[base + static_cast<std::size_t>(got)]);
        if (st != text::NumberStatus::ok)
          fail(
              ln,
              "frame " + std::to_string(row + 1) + " value " + std::to_string(got + 1) + ": " + text::describe(st, tok),
              t.column());
      }
      ++got;
    }
    if (got != channels)
      fail(ln, "frame " + std::to_string(row + 1) + " has " + std::to_string(got) + " values; the hierarchy has " +
                   std::to_string(channels) + " channels");
    ++row;
  }
  if (row != frames)
    fail(reader.line_number(),
         "'Frames: " + std::to_string(frames) + "' but the file has " + std::to_string(row) + " frame rows");
  // Frame Time is printed with few digits (Blender: 6 decimals): snap the rate
  // to a whole number of frames per second when the printed value allows it.
  double fps = 1.0 / frame_time;
  const double whole = std::round(fps);
  if (whole >= 1 && std::abs(1.0 / whole - frame_time) <= 1e-6) fps = whole;
  return Clip(skeleton, skeleton->channel_names(), fps, std::move(values), AngleUnit::degrees);
}

Clip load_bvh(const std::string& path) {
  const std::string data = read_file(path);
  try {
    return parse_bvh(data);
  } catch (const Error& e) {
    rethrow_with_file(e, path);
  }
}

namespace {

void put_vec(std::string& out, Vec3 v) {
  for (int i = 0; i < 3; ++i) {
    out += ' ';
    text::append_number(out, v[i]);
  }
}

void write_joint(const Skeleton& sk, int b, int depth, std::string& out) {
  const Bone& bone = sk.bone(b);
  const std::string ind(static_cast<std::size_t>(depth), '\t');
  out += ind + (b == 0 ? "ROOT " : "JOINT ") + bone.name + "\n" + ind + "{\n";
  out += ind + "\tOFFSET";
  put_vec(out, bone.offset);
  out += "\n" + ind + "\tCHANNELS " + std::to_string(bone.dofs.size());
  for (Dof d : bone.dofs) out += std::string(" ") + channel_name(d);
  out += "\n";
  for (int c : bone.children) write_joint(sk, c, depth + 1, out);
  if (bone.end_site) {
    out += ind + "\tEnd Site\n" + ind + "\t{\n" + ind + "\t\tOFFSET";
    put_vec(out, *bone.end_site);
    out += "\n" + ind + "\t}\n";
  }
  out += ind + "}\n";
}

}  // namespace

std::string write_bvh(const Clip& clip) {
  if (!clip.skeleton() || !clip.has_full_layout())
    throw Error("BVH output needs every channel of the skeleton, in its order");
  const Skeleton& sk = *clip.skeleton();
  if (sk.convention() != Convention::bvh) throw Error("BVH output needs a BVH skeleton; convert it first");
  for (const Bone& b : sk.bones())
    for (Dof d : b.dofs)
      if (d == Dof::l) throw Error("BVH has no bone-length channel (joint '" + b.name + "')");
  if (clip.angle_unit() != AngleUnit::degrees) throw Error("BVH output needs angles in degrees");
  std::string out;
  out.reserve(static_cast<std::size_t>(clip.frames()) * static_cast<std::size_t>(clip.channels()) * 10 + 4096);
  out += "HIERARCHY\n";
  write_joint(sk, 0, 0, out);
  out += "MOTION\nFrames: " + std::to_string(clip.frames()) + "\nFrame Time: ";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", 1.0 / clip.fps());
  out += buf;
  out += '\n';
  for (int f = 0; f < clip.frames(); ++f) {
    const float* row = clip.row(f);
    for (int c = 0; c < clip.channels(); ++c) {
      if (c) out += ' ';
      text::append_number(out, row[c]);
    }
    out += '\n';
  }
  return out;
}

}  // namespace motiongen
