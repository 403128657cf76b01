#include "motiongen/mocap/gait.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "motiongen/mocap/error.h"
#include "motiongen/mocap/fk.h"

namespace motiongen {

Gait estimate_gait(const Clip& clip) {
  Gait g;
  const std::shared_ptr<const Skeleton>& sk = clip.skeleton();
  if (!sk || sk->convention() != Convention::acclaim || !clip.has_full_layout() || clip.frames() < 4) return g;
  const int lf = clip.find_channel("lfemur.rx"), rf = clip.find_channel("rfemur.rx");
  const int lfoot = sk->find_bone("lfoot"), rfoot = sk->find_bone("rfoot");
  if (lf < 0 || rf < 0 || lfoot < 0 || rfoot < 0) return g;
  const int n = clip.frames();
  std::vector<double> x(static_cast<std::size_t>(n));
  double mean = 0;
  for (int f = 0; f < n; ++f) mean += x[static_cast<std::size_t>(f)] = clip.at(f, lf) - clip.at(f, rf);
  mean /= n;
  double var = 0;
  for (double& v : x) {
    v -= mean;
    var += v * v;
  }
  if (!(var > 0)) return g;
  const int lo = std::max(2, static_cast<int>(0.2 * clip.fps())),
            hi = std::min(n * 3 / 4, static_cast<int>(4.0 * clip.fps()));
  // The first autocorrelation peak above half the best one: the stride, not a multiple of it.
  std::vector<double> r(static_cast<std::size_t>(std::max(hi + 2, 0)), 0.0);
  double best = 0;
  for (int lag = lo; lag <= hi; ++lag) {
    double s = 0;
    for (int f = 0; f + lag < n; ++f) s += x[static_cast<std::size_t>(f)] * x[static_cast<std::size_t>(f + lag)];
    r[static_cast<std::size_t>(lag)] = s / var * n / (n - lag);
    best = std::max(best, r[static_cast<std::size_t>(lag)]);
  }
  int period = 0;
  for (int lag = lo + 1; lag < hi && !period; ++lag) {
    const double v = r[static_cast<std::size_t>(lag)];
    if (v >= 0.5 * best && v >= r[static_cast<std::size_t>(lag - 1)] && v >= r[static_cast<std::size_t>(lag + 1)])
      period = lag;
  }
  if (!period || best < 0.3) return g;
  g.found = true;
  g.stride_hz = clip.fps() / period;
  g.periodicity = r[static_cast<std::size_t>(period)];
  // Feet on the ground: the lowest point of each foot (the foot's and toes' ends).
  const JointPositions p = forward_kinematics(clip);
  const int ltoes = sk->find_bone("ltoes"), rtoes = sk->find_bone("rtoes");
  std::vector<double> left(static_cast<std::size_t>(n)), right(static_cast<std::size_t>(n));
  for (int f = 0; f < n; ++f) {
    double l = p.at(f, lfoot).y, rr = p.at(f, rfoot).y;
    if (ltoes >= 0) l = std::min(l, p.at(f, ltoes).y);
    if (rtoes >= 0) rr = std::min(rr, p.at(f, rtoes).y);
    left[static_cast<std::size_t>(f)] = l;
    right[static_cast<std::size_t>(f)] = rr;
  }
  double leg = 0;
  try {
    leg = rest_leg_length(*sk);
  } catch (const Error&) {
    return g;
  }
  // The ground under the performer: the lowest foot within a stride either
  // side (so that a slope or a drifting floor height does not read as
  // flight; in strides, so that the share does not depend on the frame rate).
  const int half = period;
  // Locomotion only: the legs swing (the thighs' difference varies by 8
  // degrees or more) and the root travels half a leg or more per stride.
  double path = 0;
  for (int f = 1; f < n; ++f) {
    const Vec3 d = p.at(f, 0) - p.at(f - 1, 0);
    path += std::hypot(d.x, d.z);
  }
  const double stride_length = path / (n / clip.fps()) / g.stride_hz;
  const double degree = clip.angle_unit() == AngleUnit::radians ? deg2rad(1.0) : 1.0;
  if (std::sqrt(var / n) < 8.0 * degree || stride_length < 0.5 * leg) {
    g.found = false;
    return g;
  }
  int flight = 0;
  for (int f = 0; f < n; ++f) {
    double ground = 1e300;
    for (int k = std::max(0, f - half); k <= std::min(n - 1, f + half); ++k)
      ground = std::min(ground, std::min(left[static_cast<std::size_t>(k)], right[static_cast<std::size_t>(k)]));
    const double contact = ground + 0.10 * leg;
    flight += left[static_cast<std::size_t>(f)] > contact && right[static_cast<std::size_t>(f)] > contact;
  }
  g.flight_share = static_cast<double>(flight) / n;
  return g;
}

std::string frame_rate_warning(const Clip& clip) {
  const Gait g = estimate_gait(clip);
  if (!g.found) return "";
  const bool walk = g.flight_share < 0.03;
  if (!(walk ? g.stride_hz > 1.6 : g.stride_hz > 2.4)) return "";
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "at %g fps this motion %s at %.0f steps a minute, faster than any real %s: was it recorded at %g fps? "
                "(pass --input-fps %g)",
                clip.fps(), walk ? "walks" : "moves", 120 * g.stride_hz, walk ? "walk" : "gait", clip.fps() / 2,
                clip.fps() / 2);
  return buf;
}

}  // namespace motiongen
