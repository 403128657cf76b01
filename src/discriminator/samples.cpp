#include "discriminator/samples.h"

namespace motiongen::discriminator {

Sample make_sample(const ClipView& window, int clip_index, int style) {
  Sample smp;
  smp.clip = clip_index;
  smp.style = style;
  smp.start = window.start;
  smp.len = window.frames;
  smp.data.resize(static_cast<std::size_t>(window.frames) * static_cast<std::size_t>(window.channels));
  for (int t = 0; t < window.frames; ++t)
    for (int c = 0; c < window.channels; ++c)
      smp.data[static_cast<std::size_t>(c) * static_cast<std::size_t>(window.frames) + static_cast<std::size_t>(t)] =
          window.at(t, c);
  return smp;
}

std::vector<Sample> cut_samples(const Clip& features, int clip_index, int style, const Settings& settings) {
  std::vector<Sample> out;
  for (const ClipView& w : windows(features, settings.window, settings.stride)) {
    out.push_back(make_sample(w, clip_index, style));
    out.back().whole = settings.short_crop > 0 && features.frames() < settings.window;
  }
  return out;
}

std::vector<Sample> template_samples(const Clip& features, int clip_index, int style, const Settings& settings) {
  if (settings.short_crop <= 0 || features.frames() >= settings.window || features.frames() <= settings.short_crop)
    return cut_samples(features, clip_index, style, settings);
  std::vector<Sample> out;
  for (const ClipView& w : windows(features, settings.short_crop, settings.short_crop_stride))
    out.push_back(make_sample(w, clip_index, style));
  return out;
}

TrainingSamples cut_training_samples(const std::vector<Clip>& features, const std::vector<int>& clip_style,
                                     const Settings& settings) {
  TrainingSamples out;
  out.cropped = settings.short_crop > 0;
  for (std::size_t i = 0; i < features.size(); ++i) {
    const int clip = static_cast<int>(i);
    for (auto& s : cut_samples(features[i], clip, clip_style[i], settings)) out.windows.push_back(std::move(s));
    if (out.cropped)
      for (auto& s : template_samples(features[i], clip, clip_style[i], settings)) out.crops.push_back(std::move(s));
  }
  return out;
}

std::vector<const Sample*> pointers(const std::vector<Sample>& samples) {
  std::vector<const Sample*> out;
  out.reserve(samples.size());
  for (const Sample& s : samples) out.push_back(&s);
  return out;
}

bool shifts(const Sample& sample, int template_len, const dtw::Band& band) {
  return sample.whole && !band.full && sample.len > template_len;
}

int shift_step(const dtw::Band& band) { return band.radius + 1; }

}  // namespace motiongen::discriminator
