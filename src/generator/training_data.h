// Training data, stage by stage: clips to feature series (every training
// copy), the validation split by id, the normaliser, the windows; and the
// windows of a run as chunks, held all at once (train, train_series) or read
// from the clips' files a chunk at a time (train_streamed). Internal.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "generator/model_impl.h"
#include "motiongen/features/features.h"
#include "motiongen/generator/generator.h"

namespace motiongen::generator {

// The auto rollout for training sequences with `room` model frames each
// beyond the model window: at most kMaxAutoRollout, and short enough for three
// quarters of them.
int rollout_for_room(std::vector<int> room);
// resolve_rollout() on clips of these frame counts.
int resolve_rollout_for_frames(const Settings& s, const std::vector<int>& clip_frames);

// The generator features of every training copy of the clips (mirrored,
// played at each tempo, every rate_step-th frame from each phase), and for
// RootFrame::heading the world-frame features of the same copies (`world`).
std::vector<TrainingSeries> clip_series(const std::vector<TrainingClip>& clips, const Settings& s,
                                        std::vector<TrainingSeries>* world);

// Which of `ids` distinct ids (in order of first appearance) are for
// validation: about 20 %, at least one when there are 3+, drawn from `rng`.
std::vector<char> validation_ids(std::size_t ids, std::mt19937& rng);

struct Split {
  std::vector<Clip> train, val;
  std::vector<std::string> val_ids;
};
// The series split by id (validation_ids on the ids in order of first appearance).
Split split_by_id(const std::vector<TrainingSeries>& series, std::mt19937& rng);

// Min-max per channel, grown clip by clip (empty: the first clip's ranges);
// with `uniform_scale`, finish() gives every channel one span (the largest).
void widen(features::Normalizer& norm, const Clip& clip);
void finish(features::Normalizer& norm, bool uniform_scale);

// The world-frame root features' ranges (`world`, over the training copies)
// as the model's reference ranges, for errors normalised like a world-frame
// model's.
void set_reference_ranges(Model::Impl& m, const features::Normalizer& world, const std::vector<std::string>& names);

struct Windows {
  std::vector<std::vector<float>> series;   // normalised features, frames x features
  std::vector<std::pair<int, int>> starts;  // (series, start)
  double bytes() const;
};
Windows cut_windows(const std::vector<Clip>& feats, const features::Normalizer& norm, const Settings& s);
// The windows a series of `frames` frames gives.
int window_count(int frames, const Settings& s);

// The windows of one part of a run (training or validation), in chunks;
// windows(k) is known without loading chunk k.
class WindowChunks {
 public:
  virtual ~WindowChunks() = default;
  virtual int chunks() const = 0;
  virtual std::size_t windows(int chunk) const = 0;
  virtual const Windows& load(int chunk) = 0;  // may drop the chunk loaded before
  // The most bytes of windows held at once so far.
  virtual double held_bytes() const = 0;
  std::size_t total() const;
};

// One chunk, held from the start.
class HeldWindows : public WindowChunks {
 public:
  explicit HeldWindows(Windows w) : w_(std::move(w)) {}
  int chunks() const override { return 1; }
  std::size_t windows(int) const override { return w_.starts.size(); }
  const Windows& load(int) override { return w_; }
  double held_bytes() const override { return w_.bytes(); }

 private:
  Windows w_;
};

// What a training run starts from: the feature names, the normaliser fit on
// the training part, the series' rate, the validation ids and both parts'
// windows.
struct RunData {
  std::vector<std::string> names;
  features::Normalizer norm;
  double series_fps = 0;
  std::vector<std::string> val_ids;
  WindowChunks* train = nullptr;
  WindowChunks* val = nullptr;
};

// The training loop on `data` (settings validated, rollout resolved; `rng`:
// the run's generator after the validation split drew from it). The report's
// feature_bytes are the windows held; its feature_frames are left to the caller.
Model train_core(const RunData& data, const std::string& style, const Settings& s, const std::mt19937& rng,
                 TrainReport* report, const Progress& progress, const std::string& resume, const Snapshots& snapshots);

}  // namespace motiongen::generator
