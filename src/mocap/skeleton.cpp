#include "motiongen/mocap/skeleton.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "motiongen/mocap/error.h"

namespace motiongen {

std::string_view dof_name(Dof d) {
  switch (d) {
    case Dof::rx:
      return "rx";
    case Dof::ry:
      return "ry";
    case Dof::rz:
      return "rz";
    case Dof::tx:
      return "tx";
    case Dof::ty:
      return "ty";
    case Dof::tz:
      return "tz";
    case Dof::l:
      return "l";
  }
  return "?";
}

std::optional<Dof> dof_from_name(std::string_view s) {
  std::string lower(s);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  static const std::pair<const char*, Dof> table[] = {{"rx", Dof::rx}, {"ry", Dof::ry}, {"rz", Dof::rz},
                                                      {"tx", Dof::tx}, {"ty", Dof::ty}, {"tz", Dof::tz},
                                                      {"l", Dof::l}};
  for (const auto& [name, dof] : table)
    if (lower == name) return dof;
  return std::nullopt;
}

Mat3 acclaim_axis_matrix(Vec3 degrees, std::string_view order) {
  Mat3 c = Mat3::identity();
  for (char letter : order) {
    const int axis = std::toupper(static_cast<unsigned char>(letter)) - 'X';
    c = axis_rotation(axis, deg2rad(degrees[axis])) * c;
  }
  return c;
}

int Skeleton::find_bone(std::string_view name) const {
  const auto it = bone_index_.find(name);
  return it == bone_index_.end() ? -1 : it->second;
}

int Skeleton::find_channel(std::string_view name) const {
  const auto it = channel_index_.find(name);
  return it == channel_index_.end() ? -1 : it->second;
}

namespace {

bool valid_axis_order(const std::string& order) {
  if (order.size() != 3) return false;
  std::string up = order;
  for (char& c : up) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  std::sort(up.begin(), up.end());
  return up == "XYZ";
}

Bone make_bone(const RawBone& raw, Convention convention, AngleUnit angle) {
  Bone b;
  b.name = raw.name;
  b.id = raw.id;
  if (raw.name.empty()) fail(raw.line, "bone without a name");
  if (!valid_axis_order(raw.axis_order))
    fail(raw.line, "bone '" + raw.name + "': axis order '" + raw.axis_order + "' is not a permutation of XYZ");
  b.axis_order = raw.axis_order;
  for (char& c : b.axis_order) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  b.axis_degrees = raw.axis_degrees;
  if (angle == AngleUnit::radians) b.axis_degrees = rad2deg(1.0) * raw.axis_degrees;
  b.axis_matrix = acclaim_axis_matrix(b.axis_degrees, b.axis_order);
  b.axis_matrix_inv = b.axis_matrix.transposed();
  if (convention == Convention::bvh) {
    b.offset = raw.offset.value_or(Vec3{});
    b.length = norm(b.offset);
    if (b.length > 0) b.direction = (1.0 / b.length) * b.offset;
  } else {
    const Vec3 d = raw.direction.value_or(Vec3{});
    const double len = raw.length.value_or(0.0);
    if (len < 0) fail(raw.line, "bone '" + raw.name + "': negative length");
    const double n = norm(d);
    if (n > 0)
      b.direction = (1.0 / n) * d;
    else if (len > 0)
      fail(raw.line, "bone '" + raw.name + "': zero direction with non-zero length");
    b.length = len;
    b.offset = len * b.direction;
  }
  const int dof_line = raw.dof_line ? raw.dof_line : raw.line;
  for (const std::string& token : raw.dofs) {
    const auto d = dof_from_name(token);
    if (!d) fail(dof_line, "bone '" + raw.name + "': unknown DOF '" + token + "'");
    if (std::find(b.dofs.begin(), b.dofs.end(), *d) != b.dofs.end())
      fail(dof_line, "bone '" + raw.name + "': DOF '" + token + "' listed twice");
    b.dofs.push_back(*d);
  }
  if (!raw.limits.empty() && raw.limits.size() != raw.dofs.size())
    fail(raw.limits_line ? raw.limits_line : raw.line, "bone '" + raw.name + "': " + std::to_string(raw.limits.size()) +
                                                           " limits for " + std::to_string(raw.dofs.size()) + " DOF");
  for (const Limit& l : raw.limits)
    if (l.min > l.max) fail(raw.limits_line, "bone '" + raw.name + "': limit minimum above maximum");
  b.limits = raw.limits;
  b.end_site = raw.end_site;
  return b;
}

}  // namespace

std::shared_ptr<const Skeleton> SkeletonBuilder::build(const RawSkeleton& raw) {
  if (!raw.has_root) fail(0, raw.convention == Convention::bvh ? "no ROOT joint" : "missing :root section");
  auto sk = std::make_shared<Skeleton>();
  sk->convention_ = raw.convention;
  sk->name_ = raw.name;
  sk->version_ = raw.version;
  sk->documentation_ = raw.documentation;
  sk->units_ = raw.units;

  // Index all bones by name (root first), checking uniqueness.
  std::vector<const RawBone*> all;
  all.push_back(&raw.root);
  for (const RawBone& b : raw.bones) all.push_back(&b);
  std::unordered_map<std::string, int> index;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const RawBone& b = *all[i];
    if (b.name.empty()) fail(b.line, "bone without a name");
    if (!index.emplace(b.name, static_cast<int>(i)).second) fail(b.line, "duplicate bone name '" + b.name + "'");
  }

  // Parent of each raw bone.
  std::vector<int> parent(all.size(), -1);
  std::vector<int> parent_line(all.size(), 0);
  std::vector<std::vector<int>> children(all.size());
  if (raw.convention == Convention::acclaim) {
    if (raw.hierarchy_line == 0 && !raw.bones.empty()) fail(0, "missing :hierarchy section");
    for (const RawHierarchyEntry& e : raw.hierarchy) {
      const auto p = index.find(e.parent);
      if (p == index.end()) fail(e.line, "unknown bone '" + e.parent + "' in :hierarchy");
      for (const std::string& c : e.children) {
        const auto ci = index.find(c);
        if (ci == index.end()) fail(e.line, "unknown bone '" + c + "' in :hierarchy");
        if (ci->second == 0) fail(e.line, "the root cannot be a child ('" + e.parent + " " + c + "')");
        if (ci->second == p->second) fail(e.line, "bone '" + c + "' is its own parent");
        if (parent[static_cast<std::size_t>(ci->second)] != -1)
          fail(e.line, "bone '" + c + "' has two parents in :hierarchy");
        parent[static_cast<std::size_t>(ci->second)] = p->second;
        parent_line[static_cast<std::size_t>(ci->second)] = e.line;
        children[static_cast<std::size_t>(p->second)].push_back(ci->second);
      }
    }
  } else {
    for (std::size_t i = 1; i < all.size(); ++i) {
      const auto p = index.find(all[i]->parent);
      if (p == index.end()) fail(all[i]->line, "joint '" + all[i]->name + "' has no parent");
      parent[i] = p->second;
      parent_line[i] = all[i]->line;
      children[static_cast<std::size_t>(p->second)].push_back(static_cast<int>(i));
    }
  }

  // Depth-first order from the root; bones not reached are in a cycle or detached.
  std::vector<int> order;
  std::vector<int> new_index(all.size(), -1);
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    new_index[static_cast<std::size_t>(i)] = static_cast<int>(order.size());
    order.push_back(i);
    const auto& ch = children[static_cast<std::size_t>(i)];
    for (auto it = ch.rbegin(); it != ch.rend(); ++it) stack.push_back(*it);
  }
  if (order.size() != all.size()) {
    for (std::size_t i = 0; i < all.size(); ++i) {
      if (new_index[i] != -1) continue;
      // Walk up the parents: a repeat means a cycle.
      std::vector<char> seen(all.size(), 0);
      std::size_t j = i;
      while (parent[j] != -1 && !seen[j]) {
        seen[j] = 1;
        j = static_cast<std::size_t>(parent[j]);
      }
      if (parent[j] != -1) fail(parent_line[j], "parent cycle involving bone '" + all[j]->name + "'");
      fail(all[i]->line, "bone '" + all[i]->name + "' is not connected to the root in :hierarchy");
    }
  }

  const AngleUnit angle = raw.units.angle;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const int i = order[k];
    Bone b = make_bone(*all[static_cast<std::size_t>(i)], raw.convention, angle);
    if (i == 0) {
      b.offset = all[0]->offset.value_or(Vec3{});
      b.direction = Vec3{};
      b.length = 0;
    }
    b.parent = parent[static_cast<std::size_t>(i)] < 0
                   ? -1
                   : new_index[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    for (int c : children[static_cast<std::size_t>(i)]) b.children.push_back(new_index[static_cast<std::size_t>(c)]);
    sk->bones_.push_back(std::move(b));
  }

  int channel = 0;
  for (Bone& b : sk->bones_) {
    b.first_channel = channel;
    channel += static_cast<int>(b.dofs.size());
    for (Dof d : b.dofs) sk->channel_names_.push_back(b.name + "." + std::string(dof_name(d)));
  }
  sk->channel_count_ = channel;
  for (std::size_t i = 0; i < sk->bones_.size(); ++i) sk->bone_index_.emplace(sk->bones_[i].name, static_cast<int>(i));
  for (std::size_t i = 0; i < sk->channel_names_.size(); ++i)
    sk->channel_index_.emplace(sk->channel_names_[i], static_cast<int>(i));
  return sk;
}

}  // namespace motiongen
