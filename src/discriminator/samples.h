// Samples of feature clips: the windows a clip is recognised by, the crops
// templates are built from, and the shifts of whole short clips.
#pragma once

#include <cstddef>
#include <vector>

#include "motiongen/discriminator/settings.h"
#include "motiongen/dtw/dtw.h"
#include "motiongen/mocap/clip.h"

namespace motiongen::discriminator {

// One window of one clip, channel-major: data[c * len + t].
struct Sample {
  int clip = 0;
  int style = -1;
  int start = 0;
  int len = 0;
  bool whole = false;  // a clip shorter than the window: compared at every shift (Settings::short_crop)
  std::vector<float> data;
  const float* channel(int c) const {
    return data.data() + static_cast<std::size_t>(c) * static_cast<std::size_t>(len);
  }
};

Sample make_sample(const ClipView& window, int clip_index, int style);

// The samples a clip is recognised by: its windows, or the whole clip when
// it is shorter than a window.
std::vector<Sample> cut_samples(const Clip& features, int clip_index, int style, const Settings& settings);

// The samples templates are built from: the windows, except that a clip
// shorter than the window gives crops of short_crop frames every
// short_crop_stride frames (the whole clip when it is not longer than that).
std::vector<Sample> template_samples(const Clip& features, int clip_index, int style, const Settings& settings);

// Samples of every training clip: the windows recognised by and the
// template material (the windows themselves without crops).
struct TrainingSamples {
  std::vector<Sample> windows;
  std::vector<Sample> crops;  // with short_crop > 0 only
  bool cropped = false;
  const std::vector<Sample>& material() const { return cropped ? crops : windows; }
};
TrainingSamples cut_training_samples(const std::vector<Clip>& features, const std::vector<int>& clip_style,
                                     const Settings& settings);

std::vector<const Sample*> pointers(const std::vector<Sample>& samples);

// Shifts of a template of length m along a whole-clip sample of length n
// (n > m): 0, step, 2 step, ... and n - m.
template <class F>
void for_each_shift(int n, int m, int step, F&& f) {
  for (int s = 0; s < n - m; s += step) f(s);
  f(n - m);
}
// Whether a sample is compared with a template of this length at every
// shift (full-band DTW keeps both ends fixed and warps freely: no shifts).
bool shifts(const Sample& sample, int template_len, const dtw::Band& band);
int shift_step(const dtw::Band& band);

}  // namespace motiongen::discriminator
