// Foot skating: horizontal speed of the feet's ground-contact points.
#include "motiongen/mocap/foot_skating.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "motiongen/mocap/error.h"
#include "motiongen/mocap/fk.h"

namespace motiongen {

void FootSkatingSettings::validate() const {
  if (!(contact_height > 0)) throw Error("foot skating: the contact height must be positive");
  if (!(ground_window_seconds >= 0)) throw Error("foot skating: the ground window must not be negative");
}

FootSkating foot_skating(const Clip& clip, const FootSkatingSettings& s) {
  s.validate();
  FootSkating out;
  const auto& sk = clip.skeleton();
  if (!sk || sk->convention() != Convention::acclaim || clip.frames() < 2) return out;
  std::vector<int> bones;
  for (const char* name : {"lfoot", "ltoes", "rfoot", "rtoes"})
    if (const int b = sk->find_bone(name); b >= 0) bones.push_back(b);
  if (sk->find_bone("lfoot") < 0 || sk->find_bone("rfoot") < 0) return out;
  double leg = 0;
  try {
    leg = rest_leg_length(*sk);
  } catch (const Error&) {
    return out;
  }
  const JointPositions p = forward_kinematics(clip);
  // FK's points are the bones' ends, in bone order after the root.
  std::vector<int> points;
  for (int b : bones)
    for (int q = 0; q < p.points; ++q)
      if (p.bone_of_point[static_cast<std::size_t>(q)] == b) points.push_back(q);
  if (points.empty()) return out;
  const int n = clip.frames();
  std::vector<double> lowest(static_cast<std::size_t>(n));
  for (int f = 0; f < n; ++f) {
    double m = 1e300;
    for (int q : points) m = std::min(m, p.at(f, q).y);
    lowest[static_cast<std::size_t>(f)] = m;
  }
  const int half = static_cast<int>(std::lround(s.ground_window_seconds * clip.fps()));
  std::vector<double> ground(static_cast<std::size_t>(n));
  for (int f = 0; f < n; ++f) {
    const auto from = lowest.begin() + std::max(0, f - half), to = lowest.begin() + std::min(n, f + half + 1);
    ground[static_cast<std::size_t>(f)] = *std::min_element(from, to);
  }
  // Each pair of consecutive frames weighs a point's horizontal speed by how
  // close to the ground it is: 2 - 2^(h / H) (1 on the ground, 0 at the
  // contact height H and above), h its mean height above the ground.
  const double limit = s.contact_height * leg;
  double weighted = 0, weights = 0;
  int contact = 0;
  for (int q : points)
    for (int f = 0; f < n; ++f) {
      const double h = p.at(f, q).y - ground[static_cast<std::size_t>(f)];
      if (h <= limit) ++contact;
      if (f + 1 == n) continue;
      const double h2 = p.at(f + 1, q).y - ground[static_cast<std::size_t>(f + 1)];
      const double w = 2 - std::pow(2.0, std::max(0.0, 0.5 * (h + h2)) / limit);
      if (w <= 0) continue;
      const Vec3 d = p.at(f + 1, q) - p.at(f, q);
      weighted += w * std::hypot(d.x, d.z);
      weights += w;
      ++out.contact_pairs;
    }
  out.found = out.contact_pairs > 0;
  out.contact_share = static_cast<double>(contact) / (static_cast<double>(points.size()) * n);
  if (out.found) out.speed = weighted / weights * clip.fps() / leg;
  double path = 0;
  for (int f = 1; f < n; ++f) {
    const Vec3 d = p.at(f, 0) - p.at(f - 1, 0);
    path += std::hypot(d.x, d.z);
  }
  out.travel = path / (n - 1) * clip.fps() / leg;
  return out;
}

}  // namespace motiongen
