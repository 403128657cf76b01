#include "motiongen/mocap/asf.h"

#include <cmath>

#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/text.h"

namespace motiongen {
namespace {

using text::Tokens;

enum class Section { none, units, documentation, root, bonedata, hierarchy, other };

double number(std::string_view token, int line, int column, bool allow_inf = false) {
  double v = 0;
  const auto st = text::parse_number(token, v, allow_inf);
  if (st != text::NumberStatus::ok) fail(line, text::describe(st, token), column);
  return v;
}

// Reads exactly `n` numbers from the rest of the line.
Vec3 read_vec3(Tokens& t, int line, const char* what) {
  Vec3 v;
  std::string_view tok;
  for (int i = 0; i < 3; ++i) {
    if (!t.next(tok)) fail(line, std::string(what) + " needs 3 numbers");
    v[i] = number(tok, line, t.column());
  }
  return v;
}

void expect_end_of_line(Tokens& t, int line, const char* what) {
  std::string_view tok;
  if (t.next(tok)) fail(line, std::string("unexpected ") + text::quote(tok) + " after " + what, t.column());
}

// Limits: "(min max)" pairs, possibly several per line; parentheses may touch
// the numbers or stand alone.
void read_limits(std::string_view rest, int line, RawBone& bone) {
  std::string cleaned(rest);
  int depth = 0;
  for (char& c : cleaned) {
    if (c == '(') {
      if (depth++ != 0) fail(line, "nested '(' in limits");
      c = ' ';
    } else if (c == ')') {
      if (--depth != 0) fail(line, "unbalanced ')' in limits");
      c = ' ';
    }
  }
  if (depth != 0) fail(line, "limits pair without ')'");
  Tokens t(cleaned);
  std::string_view a, b;
  while (t.next(a)) {
    const double lo = number(a, line, t.column(), true);
    if (!t.next(b)) fail(line, "limits need pairs of numbers");
    const double hi = number(b, line, t.column(), true);
    bone.limits.push_back({lo, hi});
  }
}

}  // namespace

RawSkeleton parse_asf_raw(std::string_view data) {
  RawSkeleton raw;
  raw.convention = Convention::acclaim;
  raw.root.name = "root";
  text::LineReader reader(data);
  std::string_view line;
  Section section = Section::none;
  bool in_block = false;  // inside begin/end in :bonedata or :hierarchy
  int block_line = 0;
  bool in_limits = false;
  bool any_content = false;
  bool has_bonedata = false;
  RawBone bone;

  while (reader.next(line)) {
    const int ln = reader.line_number();
    const std::string_view trimmed = text::trim(line);
    if (trimmed.empty() || trimmed[0] == '#') continue;
    any_content = true;
    Tokens t(trimmed);
    std::string_view key;
    t.next(key);

    if (key[0] == ':') {
      if (in_block)
        fail(ln, "section " + text::quote(key) + " inside a 'begin' block (missing 'end' for line " +
                     std::to_string(block_line) + ")");
      in_limits = false;
      std::string_view value;
      if (key == ":version") {
        section = Section::other;
        if (t.next(value)) raw.version = std::string(value);
      } else if (key == ":name") {
        section = Section::other;
        if (t.next(value)) raw.name = std::string(value);
      } else if (key == ":units") {
        section = Section::units;
      } else if (key == ":documentation") {
        section = Section::documentation;
      } else if (key == ":root") {
        if (raw.has_root) fail(ln, "second :root section");
        section = Section::root;
        raw.has_root = true;
        raw.root_line = ln;
        raw.root.line = ln;
      } else if (key == ":bonedata") {
        if (has_bonedata) fail(ln, "second :bonedata section");
        section = Section::bonedata;
        has_bonedata = true;
      } else if (key == ":hierarchy") {
        if (raw.hierarchy_line) fail(ln, "second :hierarchy section");
        section = Section::hierarchy;
        raw.hierarchy_line = ln;
      } else {
        fail(ln, "unknown ASF section " + text::quote(key));
      }
      continue;
    }

    switch (section) {
      case Section::none:
        fail(ln, "expected an ASF section such as ':version' or ':root', found " + text::quote(key), 1);
      case Section::other:
        fail(ln, "unexpected " + text::quote(key) + " after a one-line section");
      case Section::documentation:
        if (!raw.documentation.empty()) raw.documentation += '\n';
        raw.documentation += std::string(trimmed);
        break;
      case Section::units: {
        std::string_view value;
        if (!t.next(value)) fail(ln, "units entry " + text::quote(key) + " without a value");
        if (key == "mass") {
          raw.units.mass = number(value, ln, t.column());
        } else if (key == "length") {
          raw.units.length = number(value, ln, t.column());
          if (!(raw.units.length > 0)) fail(ln, "length unit must be positive", t.column());
        } else if (key == "angle") {
          if (value == "deg" || value == "degrees")
            raw.units.angle = AngleUnit::degrees;
          else if (value == "rad" || value == "radians")
            raw.units.angle = AngleUnit::radians;
          else
            fail(ln, "angle unit must be 'deg' or 'rad', not " + text::quote(value), t.column());
        } else {
          fail(ln, "unknown units entry " + text::quote(key));
        }
        expect_end_of_line(t, ln, "the units value");
        break;
      }
      case Section::root: {
        if (key == "order") {
          std::string_view tok;
          while (t.next(tok)) raw.root.dofs.emplace_back(tok);
          raw.root.dof_line = ln;
        } else if (key == "axis") {
          std::string_view tok;
          if (!t.next(tok)) fail(ln, "root axis needs an order such as XYZ");
          raw.root.axis_order = std::string(tok);
          expect_end_of_line(t, ln, "the root axis");
        } else if (key == "position") {
          raw.root.offset = read_vec3(t, ln, "root position");
          expect_end_of_line(t, ln, "the root position");
        } else if (key == "orientation") {
          raw.root.axis_degrees = read_vec3(t, ln, "root orientation");
          expect_end_of_line(t, ln, "the root orientation");
        } else {
          fail(ln, "unknown root field " + text::quote(key));
        }
        break;
      }
      case Section::bonedata: {
        if (!in_block) {
          if (key != "begin") fail(ln, "expected 'begin' in :bonedata, found " + text::quote(key));
          in_block = true;
          block_line = ln;
          bone = RawBone{};
          bone.line = ln;
          break;
        }
        if (in_limits && key[0] == '(') {
          read_limits(trimmed, ln, bone);
          break;
        }
        in_limits = false;
        if (key == "begin") {
          fail(ln, "'begin' inside a bone (missing 'end' for line " + std::to_string(block_line) + ")");
        } else if (key == "end") {
          if (bone.name.empty()) fail(block_line, "bone without a name");
          if (!bone.direction) fail(block_line, "bone '" + bone.name + "' has no direction");
          if (!bone.length) fail(block_line, "bone '" + bone.name + "' has no length");
          raw.bones.push_back(std::move(bone));
          bone = RawBone{};
          in_block = false;
        } else if (key == "id") {
          std::string_view tok;
          long long id = 0;
          if (!t.next(tok) || !text::parse_int(tok, id)) fail(ln, "bone id must be an integer");
          bone.id = static_cast<int>(id);
        } else if (key == "name") {
          std::string_view tok;
          if (!t.next(tok)) fail(ln, "bone name missing");
          if (!bone.name.empty()) fail(ln, "bone has two names");
          bone.name = std::string(tok);
          expect_end_of_line(t, ln, "the bone name");
        } else if (key == "direction") {
          bone.direction = read_vec3(t, ln, "direction");
          expect_end_of_line(t, ln, "the direction");
        } else if (key == "length") {
          std::string_view tok;
          if (!t.next(tok)) fail(ln, "length needs a number");
          bone.length = number(tok, ln, t.column());
          expect_end_of_line(t, ln, "the length");
        } else if (key == "axis") {
          bone.axis_degrees = read_vec3(t, ln, "axis");
          std::string_view tok;
          if (!t.next(tok)) fail(ln, "axis needs an order such as XYZ after its 3 angles");
          bone.axis_order = std::string(tok);
          expect_end_of_line(t, ln, "the axis");
        } else if (key == "dof") {
          std::string_view tok;
          while (t.next(tok)) bone.dofs.emplace_back(tok);
          bone.dof_line = ln;
        } else if (key == "limits") {
          bone.limits_line = ln;
          in_limits = true;
          read_limits(trimmed.substr(6), ln, bone);
        } else if (key == "bodymass" || key == "cofmass") {
          // Optional physical properties: accepted, not used.
        } else {
          fail(ln, "unknown bone field " + text::quote(key));
        }
        break;
      }
      case Section::hierarchy: {
        if (!in_block) {
          if (key != "begin") fail(ln, "expected 'begin' in :hierarchy, found " + text::quote(key));
          in_block = true;
          block_line = ln;
          break;
        }
        if (key == "end") {
          in_block = false;
          section = Section::other;
          break;
        }
        RawHierarchyEntry e;
        e.parent = std::string(key);
        e.line = ln;
        std::string_view tok;
        while (t.next(tok)) e.children.emplace_back(tok);
        if (e.children.empty()) fail(ln, "hierarchy line for " + text::quote(key) + " names no children");
        raw.hierarchy.push_back(std::move(e));
        break;
      }
    }
  }
  if (!any_content) fail(0, "empty file: no ASF content");
  if (in_block) fail(block_line, "'begin' without 'end'");
  if (!raw.has_root) fail(0, "missing :root section");
  if (!has_bonedata) fail(0, "missing :bonedata section");
  if (!raw.hierarchy_line) fail(0, "missing :hierarchy section");
  return raw;
}

std::shared_ptr<const Skeleton> parse_asf(std::string_view text) {
  const RawSkeleton raw = parse_asf_raw(text);
  auto sk = SkeletonBuilder::build(raw);
  // Root DOF must be translations and rotations only.
  for (Dof d : sk->bone(0).dofs)
    if (d == Dof::l) fail(raw.root_line, "root order cannot contain 'l'");
  return sk;
}

std::shared_ptr<const Skeleton> load_asf(const std::string& path) {
  const std::string data = read_file(path);
  try {
    return parse_asf(data);
  } catch (const Error& e) {
    rethrow_with_file(e, path);
  }
}

namespace {

void put(std::string& out, double v) { text::append_number(out, v); }

void put_limit(std::string& out, double v) {
  if (std::isinf(v))
    out += v < 0 ? "-inf" : "inf";
  else
    put(out, v);
}

std::string upper(std::string_view s) {
  std::string u(s);
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

}  // namespace

std::string write_asf(const Skeleton& sk) {
  if (sk.convention() != Convention::acclaim)
    throw Error("cannot write a BVH skeleton as ASF directly; convert it first");
  const bool radians = sk.units().angle == AngleUnit::radians;
  const double angle_scale = radians ? deg2rad(1.0) : 1.0;
  std::string out;
  out += "# ASF written by motiongen\n";
  out += ":version " + (sk.version().empty() ? std::string("1.10") : sk.version()) + "\n";
  out += ":name " + (sk.name().empty() ? std::string("motiongen") : sk.name()) + "\n";
  out += ":units\n  mass ";
  put(out, sk.units().mass);
  out += "\n  length ";
  put(out, sk.units().length);
  out += radians ? "\n  angle rad\n" : "\n  angle deg\n";
  if (!sk.documentation().empty()) {
    out += ":documentation\n";
    std::size_t start = 0;
    const std::string& doc = sk.documentation();
    while (start <= doc.size()) {
      const std::size_t nl = doc.find('\n', start);
      const std::string_view l(doc.data() + start, (nl == std::string::npos ? doc.size() : nl) - start);
      // A documentation line must not look like a section keyword.
      out += "  ";
      out += l;
      out += '\n';
      if (nl == std::string::npos) break;
      start = nl + 1;
    }
  }
  const Bone& root = sk.bone(0);
  out += ":root\n  order";
  for (Dof d : root.dofs) out += " " + upper(dof_name(d));
  out += "\n  axis " + root.axis_order + "\n  position ";
  for (int i = 0; i < 3; ++i) {
    if (i) out += ' ';
    put(out, root.offset[i]);
  }
  out += "\n  orientation ";
  for (int i = 0; i < 3; ++i) {
    if (i) out += ' ';
    put(out, root.axis_degrees[i] * angle_scale);
  }
  out += "\n:bonedata\n";
  for (int b = 1; b < sk.bone_count(); ++b) {
    const Bone& bone = sk.bone(b);
    out += "  begin\n    id " + std::to_string(bone.id ? bone.id : b) + "\n    name " + bone.name + "\n    direction ";
    for (int i = 0; i < 3; ++i) {
      if (i) out += ' ';
      put(out, bone.direction[i]);
    }
    out += "\n    length ";
    put(out, bone.length);
    out += "\n    axis ";
    for (int i = 0; i < 3; ++i) {
      put(out, bone.axis_degrees[i] * angle_scale);
      out += ' ';
    }
    out += bone.axis_order + "\n";
    if (!bone.dofs.empty()) {
      out += "    dof";
      for (Dof d : bone.dofs) out += " " + std::string(dof_name(d));
      out += "\n";
    }
    for (std::size_t i = 0; i < bone.limits.size(); ++i) {
      out += i == 0 ? "    limits (" : "           (";
      put_limit(out, bone.limits[i].min);
      out += ' ';
      put_limit(out, bone.limits[i].max);
      out += ")\n";
    }
    out += "  end\n";
  }
  out += ":hierarchy\n  begin\n";
  for (const Bone& bone : sk.bones()) {
    if (bone.children.empty()) continue;
    out += "    " + bone.name;
    for (int c : bone.children) out += " " + sk.bone(c).name;
    out += "\n";
  }
  out += "  end\n";
  return out;
}

}  // namespace motiongen
