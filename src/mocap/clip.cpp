#include "motiongen/mocap/clip.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "motiongen/mocap/error.h"

namespace motiongen {

Clip::Clip(std::shared_ptr<const Skeleton> skeleton, std::vector<std::string> channel_names, double fps,
           std::vector<float> data, AngleUnit angle_unit)
    : skeleton_(std::move(skeleton)),
      names_(std::move(channel_names)),
      fps_(fps),
      angle_unit_(angle_unit),
      data_(std::move(data)) {
  if (!(fps_ > 0) || !std::isfinite(fps_)) throw Error("frame rate must be positive");
  if (names_.empty()) {
    if (!data_.empty()) throw Error("clip data without channels");
    frames_ = 0;
    return;
  }
  if (data_.size() % names_.size() != 0) throw Error("clip data is not a whole number of frames");
  frames_ = static_cast<int>(data_.size() / names_.size());
}

Clip Clip::zeros(std::shared_ptr<const Skeleton> skeleton, double fps, int frames) {
  auto names = skeleton->channel_names();
  std::vector<float> data(static_cast<std::size_t>(frames) * names.size(), 0.0f);
  return Clip(std::move(skeleton), std::move(names), fps, std::move(data));
}

int Clip::find_channel(std::string_view name) const {
  if (has_full_layout()) return skeleton_->find_channel(name);
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return static_cast<int>(i);
  return -1;
}

bool Clip::has_full_layout() const { return skeleton_ && skeleton_->channel_names() == names_; }

ClipView Clip::window(int start, int length) const {
  if (start < 0 || length < 0 || start + length > frames_)
    throw Error("window [" + std::to_string(start) + ", " + std::to_string(start + length) + ") outside a clip of " +
                std::to_string(frames_) + " frames");
  ClipView v;
  v.data = data_.data() + static_cast<std::ptrdiff_t>(start) * channels();
  v.start = start;
  v.frames = length;
  v.channels = channels();
  v.fps = static_cast<float>(fps_);
  return v;
}

bool is_rotation_channel(std::string_view name) {
  const std::size_t n = name.size();
  return n >= 3 && name[n - 3] == '.' && name[n - 2] == 'r' &&
         (name[n - 1] == 'x' || name[n - 1] == 'y' || name[n - 1] == 'z');
}

Clip select_channels(const Clip& clip, const std::vector<std::string>& names) {
  std::vector<int> src;
  src.reserve(names.size());
  for (const std::string& n : names) {
    const int c = clip.find_channel(n);
    if (c < 0) throw Error("no channel '" + n + "' in the clip");
    src.push_back(c);
  }
  std::vector<float> data(static_cast<std::size_t>(clip.frames()) * names.size());
  for (int f = 0; f < clip.frames(); ++f) {
    const float* in = clip.row(f);
    float* out = data.data() + static_cast<std::size_t>(f) * names.size();
    for (std::size_t k = 0; k < src.size(); ++k) out[k] = in[src[k]];
  }
  return Clip(clip.skeleton(), names, clip.fps(), std::move(data), clip.angle_unit());
}

std::vector<std::string> rotational_channel_names(const Skeleton& skeleton) {
  std::vector<std::string> out;
  for (const std::string& n : skeleton.channel_names())
    if (is_rotation_channel(n)) out.push_back(n);
  return out;
}

double full_turn(const Clip& clip) { return clip.angle_unit() == AngleUnit::degrees ? 360.0 : 2 * kPi; }

void unwrap_angles(Clip& clip) {
  const double turn = full_turn(clip);
  for (int c = 0; c < clip.channels(); ++c) {
    if (!is_rotation_channel(clip.channel_names()[static_cast<std::size_t>(c)])) continue;
    double shift = 0;
    double prev = clip.frames() > 0 ? clip.at(0, c) : 0;
    for (int f = 1; f < clip.frames(); ++f) {
      const double raw = clip.at(f, c);
      const double step = raw + shift - prev;
      shift -= turn * std::round(step / turn);
      prev = raw + shift;
      clip.at(f, c) = static_cast<float>(prev);
    }
  }
}

void wrap_median(Clip& clip) {
  const double turn = full_turn(clip);
  std::vector<float> column(static_cast<std::size_t>(clip.frames()));
  for (int c = 0; c < clip.channels(); ++c) {
    if (clip.frames() == 0 || !is_rotation_channel(clip.channel_names()[static_cast<std::size_t>(c)])) continue;
    for (int f = 0; f < clip.frames(); ++f) column[static_cast<std::size_t>(f)] = clip.at(f, c);
    auto mid = column.begin() + static_cast<std::ptrdiff_t>(column.size() / 2);
    std::nth_element(column.begin(), mid, column.end());
    const double median = *mid;
    const double k = std::floor((median + turn / 2) / turn);
    if (k == 0) continue;
    const float shift = static_cast<float>(-k * turn);
    for (int f = 0; f < clip.frames(); ++f) clip.at(f, c) += shift;
  }
}

Clip frame_range(const Clip& clip, int first, int count) {
  if (first < 0 || count < 0 || first + count > clip.frames())
    throw Error("frames " + std::to_string(first + 1) + "-" + std::to_string(first + count) +
                " are outside the clip's " + std::to_string(clip.frames()));
  std::vector<float> d(
      clip.row(0) + static_cast<std::size_t>(first) * static_cast<std::size_t>(clip.channels()),
      clip.row(0) + static_cast<std::size_t>(first + count) * static_cast<std::size_t>(clip.channels()));
  return Clip(clip.skeleton(), clip.channel_names(), clip.fps(), std::move(d), clip.angle_unit());
}

Clip concat_frames(const Clip& a, const Clip& b) {
  if (a.channel_names() != b.channel_names()) throw Error("cannot join clips with different channels");
  std::vector<float> d = a.data();
  d.insert(d.end(), b.data().begin(), b.data().end());
  return Clip(a.skeleton(), a.channel_names(), a.fps(), std::move(d), a.angle_unit());
}

Clip concat_channels(const Clip& features, const Clip& extra) {
  if (features.frames() != extra.frames() || std::abs(features.fps() - extra.fps()) > 1e-9)
    throw Error("appended channels need the same frames and rate");
  std::vector<std::string> names = features.channel_names();
  names.insert(names.end(), extra.channel_names().begin(), extra.channel_names().end());
  const int a = features.channels(), b = extra.channels();
  std::vector<float> data(static_cast<std::size_t>(features.frames()) * static_cast<std::size_t>(a + b));
  for (int f = 0; f < features.frames(); ++f) {
    float* out = data.data() + static_cast<std::size_t>(f) * static_cast<std::size_t>(a + b);
    std::copy(features.row(f), features.row(f) + a, out);
    std::copy(extra.row(f), extra.row(f) + b, out + a);
  }
  return Clip(features.skeleton(), std::move(names), features.fps(), std::move(data), features.angle_unit());
}

void check_frame_span(const Clip& clip, int first, int last) {
  if (first < 0 || last < first || last >= clip.frames())
    throw Error("gap frames " + std::to_string(first + 1) + "-" + std::to_string(last + 1) +
                " are outside the clip's " + std::to_string(clip.frames()) + " frames");
}

std::vector<int> bone_channels(const Clip& clip, const std::vector<std::string>& bones) {
  std::vector<int> out;
  for (const std::string& b : bones) {
    const int bone = clip.skeleton()->find_bone(b);
    if (bone < 0) throw Error("no bone '" + b + "' in the skeleton");
    const Bone& bn = clip.skeleton()->bone(bone);
    if (bn.dofs.empty()) throw Error("bone '" + b + "' has no DOF to repair");
    for (std::size_t d = 0; d < bn.dofs.size(); ++d) out.push_back(bn.first_channel + static_cast<int>(d));
  }
  return out;
}

Clip resample(const Clip& clip, double fps) {
  if (!(fps > 0) || !std::isfinite(fps)) throw Error("target frame rate must be positive");
  Clip src = clip;
  unwrap_angles(src);
  const int n = src.frames();
  const int channels = src.channels();
  const double last = n == 0 ? 0.0 : std::floor((n - 1) * fps / src.fps() + 1e-9);
  if (!(last < static_cast<double>(std::numeric_limits<int>::max() / std::max(1, channels))))
    throw Error("resampling " + std::to_string(n) + " frames to " + std::to_string(fps) + " fps gives too many frames");
  const int m = n == 0 ? 0 : static_cast<int>(last) + 1;
  std::vector<float> data(static_cast<std::size_t>(m) * static_cast<std::size_t>(channels));
  for (int k = 0; k < m; ++k) {
    const double s = k * src.fps() / fps;
    const int i0 = std::min(n - 1, static_cast<int>(std::floor(s)));
    const int i1 = std::min(n - 1, i0 + 1);
    const double w = s - i0;
    const float* a = src.row(i0);
    const float* b = src.row(i1);
    float* out = data.data() + static_cast<std::size_t>(k) * static_cast<std::size_t>(channels);
    for (int c = 0; c < channels; ++c) out[c] = static_cast<float>(a[c] + w * (static_cast<double>(b[c]) - a[c]));
  }
  return Clip(src.skeleton(), src.channel_names(), fps, std::move(data), src.angle_unit());
}

std::vector<ClipView> windows(const Clip& clip, int length, int stride) {
  if (length <= 0 || stride <= 0) throw Error("window length and stride must be positive");
  std::vector<ClipView> out;
  if (clip.frames() == 0) return out;
  if (clip.frames() <= length) {
    out.push_back(clip.view());
    return out;
  }
  for (int s = 0; s + length <= clip.frames(); s += stride) out.push_back(clip.window(s, length));
  return out;
}

}  // namespace motiongen
