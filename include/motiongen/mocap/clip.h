// Clip: a frames x channels matrix of motion values in one contiguous
// row-major float buffer, with channel names ("lfemur.rx"), a frame rate and
// the skeleton it animates. Angles are in `angle_unit()` (degrees for every
// file we read unless the AMC says :RADIANS); translations in skeleton units.
//
// ClipView is a non-owning window into a clip's frames (no copy).
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "motiongen/mocap/skeleton.h"

namespace motiongen {

struct ClipView {
  const float* data = nullptr;
  int start = 0;  // first frame, in the clip it views
  int frames = 0;
  int channels = 0;
  float fps = 0;
  const float* row(int f) const { return data + static_cast<std::ptrdiff_t>(f) * channels; }
  float at(int f, int c) const { return row(f)[c]; }
};

class Clip {
 public:
  Clip() = default;
  // `data` holds frames * names.size() values, row-major. Throws Error if the
  // sizes disagree or fps is not positive.
  Clip(std::shared_ptr<const Skeleton> skeleton, std::vector<std::string> channel_names, double fps,
       std::vector<float> data, AngleUnit angle_unit = AngleUnit::degrees);
  // All channels of the skeleton, zero-filled.
  static Clip zeros(std::shared_ptr<const Skeleton> skeleton, double fps, int frames);

  int frames() const { return frames_; }
  int channels() const { return static_cast<int>(names_.size()); }
  double fps() const { return fps_; }
  double duration_seconds() const { return frames_ / fps_; }
  AngleUnit angle_unit() const { return angle_unit_; }
  const std::vector<std::string>& channel_names() const { return names_; }
  int find_channel(std::string_view name) const;  // -1 when absent
  const std::shared_ptr<const Skeleton>& skeleton() const { return skeleton_; }
  // True when the channels are exactly the skeleton's, in its order.
  bool has_full_layout() const;

  float* row(int f) { return data_.data() + static_cast<std::ptrdiff_t>(f) * channels(); }
  const float* row(int f) const { return data_.data() + static_cast<std::ptrdiff_t>(f) * channels(); }
  float& at(int f, int c) { return row(f)[c]; }
  float at(int f, int c) const { return row(f)[c]; }
  const std::vector<float>& data() const { return data_; }
  std::vector<float>& data() { return data_; }

  ClipView view() const { return window(0, frames_); }
  // Frames [start, start + length); throws Error when out of range.
  ClipView window(int start, int length) const;

 private:
  std::shared_ptr<const Skeleton> skeleton_;
  std::vector<std::string> names_;
  double fps_ = 120.0;
  int frames_ = 0;
  AngleUnit angle_unit_ = AngleUnit::degrees;
  std::vector<float> data_;
};

// True for channel names ending in ".rx", ".ry" or ".rz".
bool is_rotation_channel(std::string_view name);

// The named channels, in the order given; throws Error naming an unknown one.
Clip select_channels(const Clip& clip, const std::vector<std::string>& names);

// Every rotational DOF of the skeleton, in channel order: the root's rx ry rz
// and all bone rotations, i.e. all channels but translations and `l`.
// For a CMU/HDM05 ASF: 62 channels - root tx ty tz = 59 (the paper's
// "29 joints, 59 freedom degrees").
std::vector<std::string> rotational_channel_names(const Skeleton& skeleton);
inline Clip feature_channels(const Clip& clip) {
  return select_channels(clip, rotational_channel_names(*clip.skeleton()));
}

// A full turn in the clip's angle unit: 360 (degrees) or 2 pi (radians).
double full_turn(const Clip& clip);

// Adds multiples of 360 degrees (2 pi for radians) along each rotation channel
// so that no frame-to-frame step exceeds half a turn.
void unwrap_angles(Clip& clip);

// Shifts each rotation channel by the multiple of a full turn that brings its
// median into [-180, 180) degrees (angles in mocap data drift by whole turns).
void wrap_median(Clip& clip);

// Frames [first, first + count) as a clip of their own (throws Error when the
// range is outside the clip).
Clip frame_range(const Clip& clip, int first, int count);

// The frames of `a` followed by those of `b` (same channels; throws Error otherwise).
Clip concat_frames(const Clip& a, const Clip& b);
// The channels of `features` followed by those of `extra`, frame for frame
// (same frames and rate; throws Error otherwise); skeleton and angle unit
// of `features`.
Clip concat_channels(const Clip& features, const Clip& extra);

// The channels of the named bones (in the skeleton's layout), bone by bone;
// throws Error for an unknown bone or a bone without DOF.
std::vector<int> bone_channels(const Clip& clip, const std::vector<std::string>& bones);
// Throws Error unless frames first..last (0-based, inclusive) lie in the clip
// (the message counts frames from 1).
void check_frame_span(const Clip& clip, int first, int last);

// Linear resampling to `fps` over the same time span (frame 0 stays at t=0;
// the last frame is the last sample time not past the input's last frame).
// Rotation channels are unwrapped before interpolating.
Clip resample(const Clip& clip, double fps);

// Windows of `length` frames every `stride` frames (the last partial window
// is dropped); a clip shorter than `length` gives one window of the whole clip.
std::vector<ClipView> windows(const Clip& clip, int length, int stride);

}  // namespace motiongen
