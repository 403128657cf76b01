#include "motiongen/eval/repair_baselines.h"

#include <algorithm>

#include "motiongen/mocap/error.h"

namespace motiongen::eval {

Clip repair_linear(const Clip& clip, const std::vector<std::string>& bones, int first, int last) {
  check_frame_span(clip, first, last);
  const std::vector<int> ch = bone_channels(clip, bones);
  Clip out = clip;
  const int a = std::max(0, first - 1), b = std::min(clip.frames() - 1, last + 1);
  for (int c : ch)
    for (int f = first; f <= last; ++f) {
      const double w = b == a ? 0.0 : static_cast<double>(f - a) / (b - a);
      const double va = first > 0 ? clip.at(a, c) : clip.at(b, c);
      const double vb = last + 1 < clip.frames() ? clip.at(b, c) : va;
      out.at(f, c) = static_cast<float>(va + w * (vb - va));
    }
  return out;
}

Clip repair_cubic(const Clip& clip, const std::vector<std::string>& bones, int first, int last) {
  check_frame_span(clip, first, last);
  if (first < 1 || last + 1 >= clip.frames()) return repair_linear(clip, bones, first, last);
  const std::vector<int> ch = bone_channels(clip, bones);
  Clip out = clip;
  const int a = first - 1, b = last + 1;
  const int a0 = std::max(0, a - 1), b1 = std::min(clip.frames() - 1, b + 1);
  const double span = b - a;
  for (int c : ch) {
    const double p0 = clip.at(a, c), p1 = clip.at(b, c);
    // Tangents from the neighbours (per frame), scaled to the gap.
    const double m0 = (a > a0 ? p0 - clip.at(a0, c) : 0.0) * span;
    const double m1 = (b1 > b ? clip.at(b1, c) - p1 : 0.0) * span;
    for (int f = first; f <= last; ++f) {
      const double t = (f - a) / span, t2 = t * t, t3 = t2 * t;
      out.at(f, c) = static_cast<float>((2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * p1 +
                                        (t3 - t2) * m1);
    }
  }
  return out;
}

}  // namespace motiongen::eval
