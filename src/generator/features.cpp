// Generator features and the root's heading frame.
#include "generator/features.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "motiongen/features/features.h"
#include "motiongen/mocap/convert.h"
#include "motiongen/mocap/error.h"

namespace motiongen::generator {

Clip subsample(const Clip& clip, int step, int phase) {
  std::vector<float> d;
  int n = 0;
  for (int f = phase; f < clip.frames(); f += step, ++n) d.insert(d.end(), clip.row(f), clip.row(f) + clip.channels());
  return Clip(clip.skeleton(), clip.channel_names(), clip.fps() / step, std::move(d), clip.angle_unit());
}

double heading_alpha(double fps, double seconds) { return 1.0 - std::exp(-1.0 / (fps * seconds)); }

Clip features_of(const Clip& clip, RootFrame root, double heading_seconds, std::vector<double>* mean_before,
                 double* mean_after, Clip* world) {
  const Clip rot = features::extract(clip, features::Kind::euler);
  const int tx = clip.find_channel("root.tx"), ty = clip.find_channel("root.ty"), tz = clip.find_channel("root.tz");
  if (tx < 0 || ty < 0 || tz < 0) throw Error("generator features need the root's tx ty tz channels");
  std::vector<std::string> names = rot.channel_names();
  const bool heading = root == RootFrame::heading;
  names.push_back(heading ? "root.heading_vx" : "root.vx");
  names.push_back(heading ? "root.heading_vz" : "root.vz");
  names.push_back("root.height");
  const std::size_t feature_count = names.size();
  std::vector<float> d(static_cast<std::size_t>(clip.frames()) * feature_count);
  for (int f = 0; f < clip.frames(); ++f) {
    float* out = d.data() + static_cast<std::size_t>(f) * feature_count;
    std::copy(rot.row(f), rot.row(f) + rot.channels(), out);
    // Backward differences (frame 0 repeats frame 1's velocity).
    const int a = f == 0 ? 0 : f - 1, b = f == 0 ? std::min(1, clip.frames() - 1) : f;
    out[feature_count - 3] = clip.at(b, tx) - clip.at(a, tx);
    out[feature_count - 2] = clip.at(b, tz) - clip.at(a, tz);
    out[feature_count - 1] = clip.at(f, ty);
  }
  if (world) {
    std::vector<std::string> world_names = rot.channel_names();
    world_names.insert(world_names.end(), {"root.vx", "root.vz", "root.height"});
    *world = Clip(clip.skeleton(), std::move(world_names), clip.fps(), d, clip.angle_unit());
  }
  if (heading && !clip.has_full_layout()) throw Error("heading-relative features need the clip's full skeleton layout");
  if (heading && clip.frames() > 0) {
    // Pitch and roll; the heading as its offset from its running mean (bounded,
    // and what the model predicts: errors move the mean only by alpha times
    // the offset's error, not by the whole error every frame, as a predicted
    // rate of turn would); the velocity in the running mean heading's axes.
    const features::RootHeading split(*clip.skeleton());
    const int rx = rot.find_channel("root.rx"), ry = rot.find_channel("root.ry"), rz = rot.find_channel("root.rz");
    if (rx < 0 || ry < 0 || rz < 0) throw Error("heading-relative features need the root's rx ry rz channels");
    names[static_cast<std::size_t>(rx)] = "root.pitch";
    names[static_cast<std::size_t>(ry)] = "root.heading_offset";
    names[static_cast<std::size_t>(rz)] = "root.roll";
    const double unit = clip.angle_unit() == AngleUnit::degrees ? 1.0 : deg2rad(1.0);  // split() gives degrees
    const double alpha = heading_alpha(clip.fps(), heading_seconds);
    std::vector<std::array<double, 3>> hpr(static_cast<std::size_t>(clip.frames()));
    for (int f = 0; f < clip.frames(); ++f)
      hpr[static_cast<std::size_t>(f)] =
          split.split(clip.row(f), clip.angle_unit(), f ? hpr[static_cast<std::size_t>(f - 1)][0] : 0.0);
    if (mean_before) mean_before->resize(static_cast<std::size_t>(clip.frames()));
    double mean = hpr[0][0];
    for (int f = 0; f < clip.frames(); ++f) {
      float* out = d.data() + static_cast<std::size_t>(f) * feature_count;
      const auto& h = hpr[static_cast<std::size_t>(f)];
      if (mean_before) (*mean_before)[static_cast<std::size_t>(f)] = mean;
      out[rx] = static_cast<float>(h[1] * unit);
      out[rz] = static_cast<float>(h[2] * unit);
      const double offset = h[0] - mean;
      out[ry] = static_cast<float>(offset * unit);
      // The velocity in the mean heading's axes: R_y(-mean) v.
      const double c = std::cos(deg2rad(mean)), sn = std::sin(deg2rad(mean));
      const double vx = out[feature_count - 3], vz = out[feature_count - 2];
      out[feature_count - 3] = static_cast<float>(c * vx - sn * vz);
      out[feature_count - 2] = static_cast<float>(sn * vx + c * vz);
      mean += alpha * offset;
    }
    if (mean_after) *mean_after = mean;
  }
  return Clip(clip.skeleton(), names, clip.fps(), std::move(d), clip.angle_unit());
}

Clip generator_features(const Clip& clip, RootFrame root, double heading_seconds) {
  return features_of(clip, root, heading_seconds);
}

}  // namespace motiongen::generator
