// train_streamed(): training on clips read from their files a chunk at a
// time, so that the windows held stay within a memory cap.
#include <algorithm>
#include <cmath>

#include "generator/training_data.h"
#include "motiongen/mocap/error.h"

namespace motiongen::generator {

namespace {

// Reads a chunk's clips, makes their training copies' windows, keeps one chunk.
class StreamedWindows : public WindowChunks {
 public:
  StreamedWindows(const std::vector<ClipSource>& sources, std::vector<std::vector<std::size_t>> groups,
                  std::vector<std::size_t> counts, const features::Normalizer& norm, const Settings& s)
      : sources_(sources), groups_(std::move(groups)), counts_(std::move(counts)), norm_(norm), s_(s) {}
  int chunks() const override { return static_cast<int>(groups_.size()); }
  std::size_t windows(int chunk) const override { return counts_[static_cast<std::size_t>(chunk)]; }
  double held_bytes() const override { return held_; }
  const Windows& load(int chunk) override {
    if (chunk == current_) return w_;
    w_ = Windows{};  // the last chunk goes before the next comes
    current_ = -1;
    std::vector<TrainingClip> clips;
    for (std::size_t i : groups_[static_cast<std::size_t>(chunk)])
      clips.push_back({sources_[i].id, sources_[i].load()});
    std::vector<TrainingSeries> world;
    std::vector<TrainingSeries> series = clip_series(clips, s_, &world);
    clips.clear();
    world.clear();
    std::vector<Clip> feats;
    for (TrainingSeries& t : series) feats.push_back(std::move(t.features));
    series.clear();
    w_ = cut_windows(feats, norm_, s_);
    if (w_.starts.size() != windows(chunk))
      throw Error("training clip " + sources_[groups_[static_cast<std::size_t>(chunk)].front()].id +
                  " gave other windows when read again");
    current_ = chunk;
    held_ = std::max(held_, w_.bytes());
    return w_;
  }

 private:
  const std::vector<ClipSource>& sources_;
  std::vector<std::vector<std::size_t>> groups_;  // source indices per chunk
  std::vector<std::size_t> counts_;               // windows per chunk
  const features::Normalizer& norm_;
  Settings s_;
  Windows w_;
  int current_ = -1;
  double held_ = 0;
};

// What the first pass learns of one source.
struct SourceFacts {
  int frames = 0;                  // the clip's
  std::vector<int> series_frames;  // its training copies'
  bool val = false;
};

}  // namespace

Model train_streamed(const std::vector<ClipSource>& sources, const std::string& style, const Settings& settings,
                     double max_memory_gb, TrainReport* report, const Progress& progress, const std::string& resume) {
  settings.validate();
  if (sources.empty()) throw Error("no training clips for style '" + style + "'");
  if (!(max_memory_gb > 0)) throw Error("the memory cap must be positive (GB)");
  Settings s = settings;
  // The validation split by id, drawn as train_series draws it.
  std::vector<std::string> ids;
  for (const ClipSource& src : sources)
    if (std::find(ids.begin(), ids.end(), src.id) == ids.end()) ids.push_back(src.id);
  std::mt19937 rng(s.seed);
  const std::vector<char> is_val = validation_ids(ids.size(), rng);
  // First pass: every clip once, for the rollout, the ranges and the counts.
  std::vector<SourceFacts> facts(sources.size());
  RunData data;
  features::Normalizer world_ref;
  std::vector<std::string> world_names;
  std::shared_ptr<const Skeleton> skeleton;
  double fps = 0;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    std::vector<TrainingClip> one{{sources[i].id, sources[i].load()}};
    const Clip& clip = one[0].clip;
    if (i == 0) {
      fps = clip.fps();
      skeleton = clip.skeleton();
    } else if (std::abs(clip.fps() - fps) > 1e-6) {
      throw Error("training clips at different frame rates (" + sources[i].id + ")");
    }
    SourceFacts& f = facts[i];
    f.frames = clip.frames();
    f.val = is_val[static_cast<std::size_t>(std::find(ids.begin(), ids.end(), sources[i].id) - ids.begin())] != 0;
    std::vector<TrainingSeries> world;
    const std::vector<TrainingSeries> series = clip_series(one, s, &world);
    for (const TrainingSeries& t : series) {
      if (data.names.empty()) {
        data.names = t.features.channel_names();
        data.series_fps = t.features.fps();
      }
      f.series_frames.push_back(t.features.frames());
      if (!f.val) widen(data.norm, t.features);
    }
    for (const TrainingSeries& w : world) {
      if (world_names.empty()) world_names = w.features.channel_names();
      if (!f.val) widen(world_ref, w.features);
    }
  }
  if (data.norm.min.empty()) throw Error("no training clips for style '" + style + "' outside the validation split");
  finish(data.norm, s.uniform_scale);
  std::vector<int> frames;
  for (const SourceFacts& f : facts) frames.push_back(f.frames);
  s.rollout = resolve_rollout_for_frames(settings, frames);
  // Chunks of each part, in source order, whose windows fit half the cap.
  const double cap = max_memory_gb * double(1 << 30) / 2;
  const double frame_bytes = static_cast<double>(data.names.size() * sizeof(float));
  std::vector<std::vector<std::size_t>> groups[2];
  std::vector<std::size_t> counts[2];
  double bytes[2] = {0, 0};
  long feature_frames = 0;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const int part = facts[i].val ? 1 : 0;
    double b = 0;
    std::size_t n = 0;
    for (int sf : facts[i].series_frames) {
      feature_frames += sf;
      const int w = window_count(sf, s);
      if (w == 0) continue;
      n += static_cast<std::size_t>(w);
      b += sf * frame_bytes;
    }
    if (groups[part].empty() || (bytes[part] + b > cap && !groups[part].back().empty())) {
      groups[part].emplace_back();
      counts[part].push_back(0);
      bytes[part] = 0;
    }
    groups[part].back().push_back(i);
    counts[part].back() += n;
    bytes[part] += b;
  }
  for (std::size_t i = 0; i < sources.size(); ++i)
    if (facts[i].val && std::find(data.val_ids.begin(), data.val_ids.end(), sources[i].id) == data.val_ids.end())
      data.val_ids.push_back(sources[i].id);
  StreamedWindows tw(sources, groups[0], counts[0], data.norm, s), vw(sources, groups[1], counts[1], data.norm, s);
  data.train = &tw;
  data.val = &vw;
  TrainReport local;
  if (!report) report = &local;
  Model model = train_core(data, style, s, rng, report, progress, resume, {});
  report->feature_frames = feature_frames;
  report->chunks = tw.chunks();
  model.impl()->fps = fps;
  if (skeleton && skeleton->convention() == Convention::acclaim) model.impl()->skeleton = skeleton;
  if (s.root != RootFrame::world && !world_names.empty()) set_reference_ranges(*model.impl(), world_ref, world_names);
  return model;
}

}  // namespace motiongen::generator
