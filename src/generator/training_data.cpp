#include "generator/training_data.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numeric>

#include "generator/features.h"
#include "motiongen/mocap/convert.h"
#include "motiongen/mocap/error.h"

namespace motiongen::generator {

int rollout_for_room(std::vector<int> room) {
  std::sort(room.begin(), room.end());
  return std::clamp(room[room.size() / 4], 1, kMaxAutoRollout);
}

std::vector<TrainingSeries> clip_series(const std::vector<TrainingClip>& clips, const Settings& s,
                                        std::vector<TrainingSeries>* world) {
  const double fps = clips[0].clip.fps();
  std::vector<TrainingSeries> series;
  for (const TrainingClip& c : clips) {
    if (std::abs(c.clip.fps() - fps) > 1e-6) throw Error("training clips at different frame rates");
    std::vector<Clip> mirrored;
    if (s.mirror) mirrored.push_back(mirror_left_right(c.clip));
    for (const Clip* source : std::initializer_list<const Clip*>{&c.clip, mirrored.empty() ? nullptr : &mirrored[0]}) {
      if (!source) continue;
      for (double tempo : s.tempo) {
        // Played `tempo` times as fast: the same frames taken as a clip at
        // fps * tempo, resampled back to fps.
        const Clip played = tempo == 1.0 ? *source
                                         : resample(Clip(source->skeleton(), source->channel_names(), fps * tempo,
                                                         source->data(), source->angle_unit()),
                                                    fps);
        for (int phase = 0; phase < s.rate_step; ++phase) {
          const Clip part = subsample(played, s.rate_step, phase);
          Clip world_part;
          series.push_back({c.id, features_of(part, s.root, s.heading_seconds, nullptr, nullptr,
                                              s.root != RootFrame::world ? &world_part : nullptr)});
          if (s.root != RootFrame::world) world->push_back({c.id, std::move(world_part)});
        }
      }
    }
  }
  return series;
}

std::vector<char> validation_ids(std::size_t ids, std::mt19937& rng) {
  std::vector<int> order(ids);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  const std::size_t nval = ids >= 3 ? std::max<std::size_t>(1, ids / 5) : 0;
  std::vector<char> is_val(ids, 0);
  for (std::size_t k = 0; k < nval; ++k) is_val[static_cast<std::size_t>(order[k])] = 1;
  return is_val;
}

Split split_by_id(const std::vector<TrainingSeries>& series, std::mt19937& rng) {
  std::vector<std::string> ids;
  std::vector<int> group(series.size());
  for (std::size_t i = 0; i < series.size(); ++i) {
    const auto it = std::find(ids.begin(), ids.end(), series[i].id);
    group[i] = static_cast<int>(it - ids.begin());
    if (it == ids.end()) ids.push_back(series[i].id);
    if (series[i].features.channel_names() != series[0].features.channel_names())
      throw Error("training series with different feature layouts");
    if (std::abs(series[i].features.fps() - series[0].features.fps()) > 1e-6)
      throw Error("training series at different frame rates");
  }
  const std::vector<char> is_val = validation_ids(ids.size(), rng);
  Split split;
  for (std::size_t i = 0; i < series.size(); ++i)
    (is_val[static_cast<std::size_t>(group[i])] ? split.val : split.train).push_back(series[i].features);
  for (std::size_t g = 0; g < ids.size(); ++g)
    if (is_val[g]) split.val_ids.push_back(ids[g]);
  return split;
}

void widen(features::Normalizer& norm, const Clip& clip) {
  const auto c = static_cast<std::size_t>(clip.channels());
  if (norm.min.empty()) {
    norm.min.assign(c, std::numeric_limits<float>::infinity());
    norm.max.assign(c, -std::numeric_limits<float>::infinity());
  }
  if (norm.min.size() != c) throw Error("clips with different feature layouts");
  for (int f = 0; f < clip.frames(); ++f) {
    const float* row = clip.row(f);
    for (std::size_t k = 0; k < c; ++k) {
      norm.min[k] = std::min(norm.min[k], row[k]);
      norm.max[k] = std::max(norm.max[k], row[k]);
    }
  }
}

void finish(features::Normalizer& norm, bool uniform_scale) {
  if (norm.min.empty()) throw Error("no training clips to normalise");
  if (!uniform_scale) return;
  float span = 0;
  for (std::size_t k = 0; k < norm.min.size(); ++k) span = std::max(span, norm.max[k] - norm.min[k]);
  if (span > 1e-6f)
    for (std::size_t k = 0; k < norm.min.size(); ++k) norm.max[k] = norm.min[k] + span;
}

void set_reference_ranges(Model::Impl& m, const features::Normalizer& world, const std::vector<std::string>& names) {
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (std::find(m.names.begin(), m.names.end(), names[k]) != m.names.end()) continue;
    m.reference_names.push_back(names[k]);
    m.reference_min.push_back(world.min[k]);
    m.reference_max.push_back(world.max[k]);
  }
}

double Windows::bytes() const {
  double b = 0;
  for (const std::vector<float>& v : series) b += static_cast<double>(v.size() * sizeof(float));
  return b;
}

int window_count(int frames, const Settings& s) {
  const int need = s.model_window() + s.rollout;
  return frames < need ? 0 : (frames - need) / s.window_stride + 1;
}

Windows cut_windows(const std::vector<Clip>& feats, const features::Normalizer& norm, const Settings& s) {
  Windows w;
  const int need = s.model_window() + s.rollout;
  for (const Clip& f : feats) {
    if (f.frames() < need) continue;
    Clip n = f;
    norm.apply(n);
    const int idx = static_cast<int>(w.series.size());
    w.series.push_back(n.data());
    for (int st = 0; st + need <= n.frames(); st += s.window_stride) w.starts.emplace_back(idx, st);
  }
  return w;
}

std::size_t WindowChunks::total() const {
  std::size_t n = 0;
  for (int k = 0; k < chunks(); ++k) n += windows(k);
  return n;
}

}  // namespace motiongen::generator
