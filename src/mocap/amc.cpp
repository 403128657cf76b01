#include "motiongen/mocap/amc.h"

#include <cmath>

#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/text.h"

namespace motiongen {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

struct FrameState {
  long long number = 0;
  int line = 0;
  int seen = 0;
};

[[noreturn]] void incomplete(const Skeleton& sk, const std::vector<int>& stamp, int frame_index, const FrameState& fs,
                             bool at_end, int last_line) {
  for (int b = 0; b < sk.bone_count(); ++b) {
    if (!sk.bone(b).dofs.empty() && stamp[static_cast<std::size_t>(b)] != frame_index) {
      std::string why =
          "frame " + std::to_string(fs.number) + " is incomplete: no line for bone '" + sk.bone(b).name + "'";
      if (at_end) why += " (the file ends at line " + std::to_string(last_line) + ")";
      fail(fs.line, why);
    }
  }
  fail(fs.line, "frame " + std::to_string(fs.number) + " is incomplete");
}

}  // namespace

Clip parse_amc(std::string_view data, std::shared_ptr<const Skeleton> skeleton, std::optional<double> fps) {
  if (!skeleton) throw Error("no skeleton given for the AMC file");
  const Skeleton& sk = *skeleton;
  if (sk.convention() != Convention::acclaim) throw Error("an AMC file needs an ASF skeleton");
  const int channels = sk.channel_count();
  int required = 0;
  for (const Bone& b : sk.bones()) required += b.dofs.empty() ? 0 : 1;

  std::vector<float> values;
  {
    // Reserve for the whole file up front: one pass counting lines.
    std::size_t lines = 1;
    for (char c : data) lines += c == '\n';
    values.reserve((lines / static_cast<std::size_t>(required + 1) + 1) * static_cast<std::size_t>(channels));
  }
  std::vector<int> stamp(static_cast<std::size_t>(sk.bone_count()), -1);
  // Bone order of the previous frame predicts the next one (skips the hash).
  std::vector<int> predicted;
  std::vector<int> current;
  predicted.reserve(static_cast<std::size_t>(sk.bone_count()));
  current.reserve(static_cast<std::size_t>(sk.bone_count()));

  std::optional<AngleUnit> unit;
  std::optional<double> header_fps;
  int frame_index = -1;
  FrameState fs;
  text::LineReader reader(data);
  std::string_view line;
  bool any_content = false;
  while (reader.next(line)) {
    const int ln = reader.line_number();
    std::size_t p = 0;
    while (p < line.size() && text::is_space(line[p])) ++p;
    if (p == line.size()) continue;
    any_content = true;
    const char first = line[p];
    if (first == '#') {
      if (frame_index < 0) {
        text::Tokens t(line.substr(p + 1));
        std::string_view a, b;
        if (t.next(a) && a == "fps" && t.next(b)) {
          double v = 0;
          if (text::parse_number(b, v) != text::NumberStatus::ok || !(v > 0))
            fail(ln, "'# fps' comment needs a positive number, found " + text::quote(b));
          header_fps = v;
        }
      }
      continue;
    }
    if (first == ':') {
      const std::string_view key = text::trim(line.substr(p));
      if (key == ":FULLY-SPECIFIED") {
      } else if (key == ":DEGREES") {
        unit = AngleUnit::degrees;
      } else if (key == ":RADIANS") {
        unit = AngleUnit::radians;
      } else {
        fail(ln, "unknown AMC keyword " + text::quote(key));
      }
      continue;
    }
    if (is_digit(first) || first == '-' || first == '+') {
      const std::string_view tok = text::trim(line.substr(p));
      long long n = 0;
      if (!text::parse_int(tok, n))
        fail(ln, "frame number " + text::quote(tok) + " is not an integer", static_cast<int>(p) + 1);
      if (frame_index >= 0) {
        if (fs.seen != required) incomplete(sk, stamp, frame_index, fs, false, ln);
        if (n != fs.number + 1)
          fail(ln, "frame number " + std::to_string(n) + " out of order: expected " + std::to_string(fs.number + 1));
        predicted.swap(current);
        current.clear();
      } else if (n < 0) {
        fail(ln, "negative frame number " + std::to_string(n));
      }
      ++frame_index;
      fs.number = n;
      fs.line = ln;
      fs.seen = 0;
      values.resize(values.size() + static_cast<std::size_t>(channels), 0.0f);
      continue;
    }
    // A bone line: name, then one value per DOF.
    std::size_t e = p;
    while (e < line.size() && !text::is_space(line[e])) ++e;
    const std::string_view name = line.substr(p, e - p);
    if (frame_index < 0)
      fail(ln, "bone data " + text::quote(name) + " before the first frame number", static_cast<int>(p) + 1);
    int b = -1;
    const std::size_t k = current.size();
    if (k < predicted.size() && sk.bone(predicted[k]).name == name)
      b = predicted[k];
    else
      b = sk.find_bone(name);
    if (b < 0) fail(ln, "unknown bone " + text::quote(name) + " (not in the skeleton)", static_cast<int>(p) + 1);
    if (stamp[static_cast<std::size_t>(b)] == frame_index)
      fail(ln, "bone '" + std::string(name) + "' appears twice in frame " + std::to_string(fs.number));
    stamp[static_cast<std::size_t>(b)] = frame_index;
    current.push_back(b);
    const Bone& bone = sk.bone(b);
    if (!bone.dofs.empty()) ++fs.seen;
    float* out = values.data() + static_cast<std::size_t>(frame_index) * static_cast<std::size_t>(channels) +
                 static_cast<std::size_t>(bone.first_channel);
    const int need = static_cast<int>(bone.dofs.size());
    int got = 0;
    std::size_t q = e;
    while (true) {
      while (q < line.size() && text::is_space(line[q])) ++q;
      if (q >= line.size()) break;
      std::size_t r = q;
      while (r < line.size() && !text::is_space(line[r])) ++r;
      if (got < need) {
        const std::string_view tok = line.substr(q, r - q);
        const auto st = text::parse_number(tok, out[got]);
        if (st != text::NumberStatus::ok)
          fail(ln, "bone '" + bone.name + "' value " + std::to_string(got + 1) + ": " + text::describe(st, tok),
               static_cast<int>(q) + 1);
      }
      ++got;
      q = r;
    }
    if (got != need)
      fail(ln, "bone '" + bone.name + "' needs " + std::to_string(need) + " value" + (need == 1 ? "" : "s") +
                   ", found " + std::to_string(got));
  }
  if (!any_content) fail(0, "empty file: no AMC content");
  if (frame_index < 0) fail(reader.line_number(), "no frames in the AMC file");
  if (fs.seen != required) incomplete(sk, stamp, frame_index, fs, true, reader.line_number());
  const AngleUnit angle = unit.value_or(sk.units().angle);
  return Clip(std::move(skeleton), sk.channel_names(), fps.value_or(header_fps.value_or(kDefaultAmcFps)),
              std::move(values), angle);
}

Clip load_amc(const std::string& path, std::shared_ptr<const Skeleton> skeleton, std::optional<double> fps) {
  const std::string data = read_file(path);
  try {
    return parse_amc(data, std::move(skeleton), fps);
  } catch (const Error& e) {
    rethrow_with_file(e, path);
  }
}

std::string write_amc(const Clip& clip) {
  if (!clip.skeleton() || !clip.has_full_layout())
    throw Error("AMC output needs every channel of the skeleton, in its order");
  const Skeleton& sk = *clip.skeleton();
  if (sk.convention() != Convention::acclaim) throw Error("AMC output needs an ASF skeleton");
  std::string out;
  out.reserve(static_cast<std::size_t>(clip.frames()) * (static_cast<std::size_t>(clip.channels()) * 10 + 200) + 256);
  out += "# AMC written by motiongen\n";
  if (std::abs(clip.fps() - kDefaultAmcFps) > 1e-9) {
    out += "# fps ";
    text::append_number(out, clip.fps());
    out += '\n';
  }
  out += ":FULLY-SPECIFIED\n";
  out += clip.angle_unit() == AngleUnit::degrees ? ":DEGREES\n" : ":RADIANS\n";
  for (int f = 0; f < clip.frames(); ++f) {
    out += std::to_string(f + 1);
    out += '\n';
    const float* row = clip.row(f);
    for (const Bone& b : sk.bones()) {
      if (b.dofs.empty()) continue;
      out += b.name;
      for (std::size_t d = 0; d < b.dofs.size(); ++d) {
        out += ' ';
        text::append_number(out, row[static_cast<std::size_t>(b.first_channel) + d]);
      }
      out += '\n';
    }
  }
  return out;
}

}  // namespace motiongen
