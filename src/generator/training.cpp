// Training: AMC clips to feature series (train), and the training core on
// feature series (train_series), each a short list of the stages below.
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <numeric>
#include <random>

#include "generator/checkpoint.h"
#include "generator/distributed.h"
#include "generator/features.h"
#include "generator/model_impl.h"
#include "motiongen/mocap/convert.h"
#include "motiongen/mocap/error.h"

namespace motiongen::generator {

void keep_training_buffers_resident() {
  // Training frees and allocates the same large activation buffers every
  // step; above glibc's mmap threshold each would go back to the system.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

namespace {

// The auto rollout for training sequences with `room` model frames each
// beyond the model window: at most kMaxAutoRollout, and short enough for three
// quarters of them.
int rollout_for_room(std::vector<int> room) {
  std::sort(room.begin(), room.end());
  return std::clamp(room[room.size() / 4], 1, kMaxAutoRollout);
}

int resolve_series_rollout(const Settings& s, const std::vector<TrainingSeries>& series) {
  if (s.rollout != Settings::kAutoRollout) return s.rollout;
  if (s.arch == Arch::paper) return Settings::paper().rollout;
  std::vector<int> room;
  for (const TrainingSeries& t : series) room.push_back(t.features.frames() - s.model_window());
  return rollout_for_room(room);
}

// --- train(): clips to feature series ---

// The generator features of every training copy of the clips (mirrored,
// played at each tempo, every rate_step-th frame from each phase), and for
// RootFrame::heading the world-frame features of the same copies (`world`).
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

// The world-frame root features' ranges over the training part of `world`
// (all copies), for errors normalised like a world-frame model's.
void set_reference_ranges(Model::Impl& m, const std::vector<TrainingSeries>& world,
                          const std::vector<std::string>& val_clips) {
  std::vector<const Clip*> ptrs;
  for (const TrainingSeries& w : world)
    if (std::find(val_clips.begin(), val_clips.end(), w.id) == val_clips.end()) ptrs.push_back(&w.features);
  features::Normalizer ref;
  ref.fit(ptrs);
  const std::vector<std::string>& wn = ptrs.front()->channel_names();
  for (std::size_t k = 0; k < wn.size(); ++k) {
    if (std::find(m.names.begin(), m.names.end(), wn[k]) != m.names.end()) continue;
    m.reference_names.push_back(wn[k]);
    m.reference_min.push_back(ref.min[k]);
    m.reference_max.push_back(ref.max[k]);
  }
}

// --- train_series(): the stages ---

struct Split {
  std::vector<Clip> train, val;
  std::vector<std::string> val_ids;
};

// Validation split by id (about 20 %, at least one id, when there are 3+),
// ids in order of first appearance, shuffled by `rng`.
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
  std::vector<int> order(ids.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  const std::size_t nval = ids.size() >= 3 ? std::max<std::size_t>(1, ids.size() / 5) : 0;
  std::vector<char> is_val(ids.size(), 0);
  for (std::size_t k = 0; k < nval; ++k) is_val[static_cast<std::size_t>(order[k])] = 1;
  Split split;
  for (std::size_t i = 0; i < series.size(); ++i)
    (is_val[static_cast<std::size_t>(group[i])] ? split.val : split.train).push_back(series[i].features);
  for (std::size_t g = 0; g < ids.size(); ++g)
    if (is_val[g]) split.val_ids.push_back(ids[g]);
  return split;
}

// Min-max per channel; with `uniform_scale`, one span (the largest) for all.
features::Normalizer fit_normalizer(const std::vector<Clip>& train, bool uniform_scale) {
  features::Normalizer norm;
  std::vector<const Clip*> ptrs;
  for (const Clip& c : train) ptrs.push_back(&c);
  norm.fit(ptrs);
  if (uniform_scale) {
    float span = 0;
    for (std::size_t k = 0; k < norm.min.size(); ++k) span = std::max(span, norm.max[k] - norm.min[k]);
    if (span > 1e-6f)
      for (std::size_t k = 0; k < norm.min.size(); ++k) norm.max[k] = norm.min[k] + span;
  }
  return norm;
}

struct Windows {
  std::vector<std::vector<float>> series;  // normalised features, frames x features
  std::vector<int> frames;
  std::vector<std::pair<int, int>> starts;  // (series, start)
};

Windows cut_windows(const std::vector<Clip>& feats, const features::Normalizer& norm, const Settings& s) {
  Windows w;
  const int need = s.model_window() + s.rollout;
  for (const Clip& f : feats) {
    Clip n = f;
    norm.apply(n);
    if (n.frames() < need) continue;
    const int idx = static_cast<int>(w.series.size());
    w.series.push_back(n.data());
    w.frames.push_back(n.frames());
    for (int st = 0; st + need <= n.frames(); st += s.window_stride) w.starts.emplace_back(idx, st);
  }
  return w;
}

// Batch [windows, model window + rollout, features] of the given windows.
torch::Tensor batch_tensor(const Windows& w, const std::vector<int>& pick, int len, int feature_count) {
  torch::Tensor t = torch::empty({static_cast<long>(pick.size()), len, feature_count});
  float* p = t.data_ptr<float>();
  for (std::size_t b = 0; b < pick.size(); ++b) {
    const auto [series, start] = w.starts[static_cast<std::size_t>(pick[b])];
    const float* src = w.series[static_cast<std::size_t>(series)].data() +
                       static_cast<std::size_t>(start) * static_cast<std::size_t>(feature_count);
    std::copy(src, src + static_cast<std::size_t>(len) * static_cast<std::size_t>(feature_count),
              p + b * static_cast<std::size_t>(len) * static_cast<std::size_t>(feature_count));
  }
  return t;
}

// The loss between predicted and true frames [B, R, F] (Settings::loss).
torch::Tensor frames_loss(const torch::Tensor& pred, const torch::Tensor& truth, Loss loss) {
  if (loss == Loss::mse) return torch::mse_loss(pred, truth);
  // (the small constant keeps the gradient of the norm finite at zero error)
  return ((pred - truth).pow(2).sum(-1) + 1e-12).sqrt().mean();
}

// Loss of one batch: one-step (paper) or rollout of R steps fed back; Arch::dct, its block.
torch::Tensor batch_loss(Net& net, const torch::Tensor& seq, const Settings& s) {
  const int window_frames = s.model_window();
  torch::Tensor x = seq.slice(1, 0, window_frames);
  torch::Tensor y = seq.slice(1, window_frames, window_frames + s.rollout);
  if (s.arch == Arch::dct) return frames_loss(net->forward_block(x), y, s.loss);  // shift-invariant: no mean
  if (s.relative_to_seed_mean) {
    const torch::Tensor mean = x.mean(1, true);
    x = x - mean;
    y = y - mean;
  }
  auto [pred, h] = net->forward(x, torch::Tensor());
  std::vector<torch::Tensor> preds{pred};
  for (int r = 1; r < s.rollout; ++r) {
    auto next = net->forward(pred.unsqueeze(1), h);
    pred = next.first;
    h = next.second;
    preds.push_back(pred);
  }
  return frames_loss(torch::stack(preds, 1), y, s.loss);
}

// A fresh module (torch's generator draws its initial weights).
Net make_net(int features, const Settings& s) {
  Net net(features, s);
  // (with the paper's ReLU output it would never learn)
  if (s.zero_init_output && s.arch != Arch::paper) zero_output_layer(net);
  return net;
}

// Optimiser steps and their wall time.
struct StepClock {
  long steps = 0;
  double seconds = 0;
};

// One pass over the training windows in a new shuffled order; the mean batch
// loss. Stops after the batch at which `out_of_time` first says so (*batches:
// those run; *stopped: it said so). With a process group, each step is a
// global batch of ranks x batch windows, of which this rank runs its slice;
// the gradients are averaged over all of them before clipping, and the
// budget's word is the group's (any rank out of time stops every rank).
double train_epoch(Net& net, torch::optim::Adam& opt, const Windows& tw, int features, const Settings& s,
                   Checkpoint& state, const std::function<bool()>& out_of_time, ProcessGroup* group, StepClock* clock,
                   int* batches_run, bool* stopped) {
  using Clock = std::chrono::steady_clock;
  const int len = s.model_window() + s.rollout;
  std::vector<int>& idx = state.order;
  net->train();
  std::shuffle(idx.begin(), idx.end(), state.rng);
  const std::vector<torch::Tensor> params = net->parameters();
  const std::size_t batch = static_cast<std::size_t>(s.batch);
  const std::size_t ranks = group ? static_cast<std::size_t>(group->size()) : 1;
  const std::size_t rank = group ? static_cast<std::size_t>(group->rank()) : 0;
  double sum = 0;
  int batches = 0;
  *stopped = false;
  for (std::size_t b = 0; b < idx.size(); b += batch * ranks) {
    const auto t0 = Clock::now();
    const std::size_t lo = std::min(idx.size(), b + rank * batch), hi = std::min(idx.size(), lo + batch);
    const std::vector<int> pick(idx.begin() + static_cast<std::ptrdiff_t>(lo),
                                idx.begin() + static_cast<std::ptrdiff_t>(hi));
    opt.zero_grad();
    double loss = 0;
    if (!pick.empty()) {
      torch::Tensor l = batch_loss(net, batch_tensor(tw, pick, len, features), s);
      l.backward();
      loss = l.item<double>();
    }
    bool stop = false;
    if (group) {
      const ProcessGroup::StepTotals t =
          group->average_gradients(params, static_cast<long>(pick.size()), loss, out_of_time());
      loss = t.loss_sum / static_cast<double>(std::max(1L, t.windows));
      stop = t.stop;
    }
    if (s.clip_grad > 0) torch::nn::utils::clip_grad_norm_(params, s.clip_grad);
    opt.step();
    state.average.update(net);
    sum += loss;
    ++batches;
    if (!group) stop = out_of_time();
    ++clock->steps;
    clock->seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    if (stop) {
      *stopped = true;
      break;
    }
  }
  *batches_run = batches;
  return sum / std::max(1, batches);
}

// The mean batch loss over the validation windows (eval mode); `fallback` when there are none.
double validation_loss(Net& net, const Windows& vw, int features, const Settings& s, double fallback) {
  torch::NoGradGuard ng;
  net->eval();
  const int len = s.model_window() + s.rollout;
  double vs = 0;
  int vb = 0;
  std::vector<int> all(vw.starts.size());
  std::iota(all.begin(), all.end(), 0);
  for (std::size_t b = 0; b < all.size(); b += 256) {
    const std::vector<int> pick(all.begin() + static_cast<std::ptrdiff_t>(b),
                                all.begin() + static_cast<std::ptrdiff_t>(std::min(all.size(), b + 256)));
    vs += batch_loss(net, batch_tensor(vw, pick, len, features), s).item<double>();
    ++vb;
  }
  return vb ? vs / vb : fallback;
}

// Records the epoch; keeps the module's weights when they are the best so far.
void record_epoch(Checkpoint& state, const EpochReport& er, Net& net) {
  state.epochs.push_back(er);
  state.epoch = er.epoch;
  if (er.val_loss < state.best_loss) {
    state.best_loss = er.val_loss;
    state.best_epoch = er.epoch;
    state.best.clear();
    for (const auto& p : net->parameters()) state.best.push_back(p.detach().clone());
  }
}

void set_weights(Net& net, const std::vector<torch::Tensor>& weights) {
  torch::NoGradGuard ng;
  auto params = net->parameters();
  for (std::size_t i = 0; i < params.size(); ++i) params[i].copy_(weights[i]);
}

// A frozen copy of the model being trained, with `weights` (a snapshot).
Model snapshot_of(const Model::Impl& m, const std::vector<torch::Tensor>& weights) {
  Model snap;
  Model::Impl& c = *snap.impl();
  c.settings = m.settings;
  c.style = m.style;
  c.fps = m.fps;
  c.names = m.names;
  c.norm = m.norm;
  c.net = Net(static_cast<int>(m.names.size()), m.settings);
  set_weights(c.net, weights);
  c.freeze();
  return snap;
}

}  // namespace

int resolve_rollout(const Settings& s, const std::vector<TrainingClip>& clips) {
  if (s.rollout != Settings::kAutoRollout) return s.rollout;
  if (s.arch == Arch::paper) return Settings::paper().rollout;
  if (clips.empty()) throw Error("no training clips to resolve the rollout from");
  std::vector<int> room;
  for (const TrainingClip& c : clips) room.push_back(c.clip.frames() / s.rate_step - s.model_window());
  return rollout_for_room(room);
}

Model train(const std::vector<TrainingClip>& clips, const std::string& style, const Settings& settings,
            TrainReport* report, const Progress& progress, const std::string& resume) {
  settings.validate();
  if (clips.empty()) throw Error("no training clips for style '" + style + "'");
  Settings s = settings;
  s.rollout = resolve_rollout(settings, clips);
  std::vector<TrainingSeries> world;  // RootFrame::heading: the world-frame features of the same copies
  const std::vector<TrainingSeries> series = clip_series(clips, s, &world);
  TrainReport local;
  if (!report) report = &local;
  Model model = train_series(series, style, s, report, progress, resume);
  model.impl()->fps = clips[0].clip.fps();
  if (clips[0].clip.skeleton() && clips[0].clip.skeleton()->convention() == Convention::acclaim)
    model.impl()->skeleton = clips[0].clip.skeleton();  // what other rigs are retargeted onto
  if (s.root != RootFrame::world) set_reference_ranges(*model.impl(), world, report->val_clips);
  return model;
}

Model train_series(const std::vector<TrainingSeries>& series, const std::string& style, const Settings& settings,
                   TrainReport* report, const Progress& progress, const std::string& resume,
                   const Snapshots& snapshots) {
  settings.validate();
  if (series.empty()) throw Error("no training clips for style '" + style + "'");
  Settings s = settings;
  s.rollout = resolve_series_rollout(settings, series);
  torch::manual_seed(s.seed);
  torch::set_num_threads(s.threads);
  Model model;
  Model::Impl& m = *model.impl();
  m.settings = s;
  m.style = style;
  m.fps = series[0].features.fps() * s.rate_step;
  Checkpoint state;
  state.style = style;
  state.rng.seed(s.seed);
  const Split split = split_by_id(series, state.rng);
  m.names = split.train[0].channel_names();
  m.norm = fit_normalizer(split.train, s.uniform_scale);
  const Windows tw = cut_windows(split.train, m.norm, s), vw = cut_windows(split.val, m.norm, s);
  if (tw.starts.empty())
    throw Error("no training clip of style '" + style + "' is long enough for a window of " + std::to_string(s.window) +
                " frames plus " + std::to_string(s.rollout * s.rate_step) + " to predict");
  const int feature_count = static_cast<int>(m.names.size());
  m.net = make_net(feature_count, s);
  torch::optim::Adam opt(m.net->parameters(), torch::optim::AdamOptions(s.lr).weight_decay(s.weight_decay));
  state.average.decay = s.ema;
  state.average.start(m.net);
  const auto t0 = std::chrono::steady_clock::now();
  state.windows = static_cast<int>(tw.starts.size());
  state.order.resize(tw.starts.size());
  std::iota(state.order.begin(), state.order.end(), 0);
  // Joined after the data is ready (ranks prepare it at their own pace).
  const std::unique_ptr<ProcessGroup> group =
      s.distributed.active() ? std::make_unique<ProcessGroup>(s.distributed) : nullptr;
  const bool lead = !group || group->rank() == 0;  // validates, checkpoints, snapshots
  if (!resume.empty()) read_checkpoint(resume, group.get(), state, m.net, opt);
  if (group) group->broadcast(m.net->parameters());  // one start, whatever each rank drew
  const int resumed_epoch = state.epoch;
  bool stopped_by_budget = false;
  const auto out_of_time = [&] {
    return s.max_minutes > 0 &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > s.max_minutes * 60;
  };
  const std::size_t global_batch = static_cast<std::size_t>(s.batch) * (group ? group->size() : 1);
  const int batches_per_epoch = static_cast<int>((tw.starts.size() + global_batch - 1) / global_batch);
  StepClock clock;
  int last_epoch_batches = 0;
  std::size_t next_snapshot = 0;
  for (int epoch = state.epoch + 1; epoch <= s.epochs; ++epoch) {
    EpochReport er;
    er.epoch = epoch;
    bool budget_spent = false;
    er.train_loss = train_epoch(m.net, opt, tw, feature_count, s, state, out_of_time, group.get(), &clock,
                                &last_epoch_batches, &budget_spent);
    state.average.swap_in(m.net);  // validated, and kept as the best, instead of the raw weights
    er.val_loss = lead ? validation_loss(m.net, vw, feature_count, s, er.train_loss) : er.train_loss;
    er.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    record_epoch(state, er, m.net);
    state.average.swap_out(m.net);
    if (!s.checkpoint.empty() && lead) write_checkpoint(s.checkpoint, state, m.net, opt);
    if (progress) progress(er, s.epochs);
    while (lead && next_snapshot < snapshots.minutes.size() && er.seconds >= snapshots.minutes[next_snapshot] * 60) {
      if (snapshots.take) snapshots.take(snapshot_of(m, state.best), snapshots.minutes[next_snapshot], er);
      ++next_snapshot;
    }
    budget_spent = budget_spent || out_of_time();
    if (group) budget_spent = group->any(budget_spent);  // every rank ends at the same epoch
    if (budget_spent) {
      stopped_by_budget = true;
      break;
    }
  }
  set_weights(m.net, state.best);
  m.freeze();
  if (report) {
    TrainReport rep;
    rep.epochs = state.epochs;
    rep.best_epoch = state.best_epoch;
    rep.train_windows = static_cast<int>(tw.starts.size());
    rep.val_windows = static_cast<int>(vw.starts.size());
    rep.val_clips = split.val_ids;
    rep.stopped_by_budget = stopped_by_budget;
    rep.batches_per_epoch = batches_per_epoch;
    rep.last_epoch_batches = last_epoch_batches;
    rep.rollout = s.rollout;
    rep.resumed_epoch = resumed_epoch;
    rep.world_size = group ? group->size() : 1;
    rep.global_batch = static_cast<int>(global_batch);
    rep.steps = clock.steps;
    rep.step_seconds = clock.seconds;
    rep.allreduce_seconds = group ? group->allreduce_seconds() : 0;
    for (const std::vector<Clip>* part : {&split.train, &split.val})
      for (const Clip& c : *part) {
        rep.feature_frames += c.frames();
        rep.feature_bytes += static_cast<double>(c.data().size() * sizeof(float));
      }
    for (const Windows* w : {&tw, &vw})
      for (const std::vector<float>& v : w->series) rep.feature_bytes += static_cast<double>(v.size() * sizeof(float));
    *report = rep;
  }
  return model;
}

}  // namespace motiongen::generator
