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
#include "generator/training_data.h"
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

int resolve_series_rollout(const Settings& s, const std::vector<TrainingSeries>& series) {
  if (s.rollout != Settings::kAutoRollout) return s.rollout;
  if (s.arch == Arch::paper) return Settings::paper().rollout;
  std::vector<int> room;
  for (const TrainingSeries& t : series) room.push_back(t.features.frames() - s.model_window());
  return rollout_for_room(room);
}

// Batch [windows, model window + rollout, features] of the given windows.
// `cut` (optional, one per window): observed frames to drop from the front,
// each replaced by the first kept frame (Settings::short_context).
torch::Tensor batch_tensor(const Windows& w, const std::vector<int>& pick, int len, int feature_count,
                           const int* cut = nullptr) {
  torch::Tensor t = torch::empty({static_cast<long>(pick.size()), len, feature_count});
  float* p = t.data_ptr<float>();
  const std::size_t f = static_cast<std::size_t>(feature_count);
  for (std::size_t b = 0; b < pick.size(); ++b) {
    const auto [series, start] = w.starts[static_cast<std::size_t>(pick[b])];
    const float* src = w.series[static_cast<std::size_t>(series)].data() + static_cast<std::size_t>(start) * f;
    float* dst = p + b * static_cast<std::size_t>(len) * f;
    std::copy(src, src + static_cast<std::size_t>(len) * f, dst);
    const std::size_t drop = cut ? static_cast<std::size_t>(cut[b]) : 0;
    for (std::size_t r = 0; r < drop; ++r) std::copy(dst + drop * f, dst + (drop + 1) * f, dst + r * f);
  }
  return t;
}

// Settings::short_context: the frames each window of a global batch of
// `count` drops from its front (0: kept whole; empty when the setting is
// off), drawn from `rng` (every rank draws the same, so a rank's slice is
// the global batch's).
std::vector<int> context_cuts(std::size_t count, const Settings& s, std::mt19937& rng) {
  const int window = s.model_window();
  if (s.short_context <= 0 || window < 2) return {};  // none cut (no allocation per step)
  std::vector<int> cuts(count, 0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> kept(1, window);
  for (int& c : cuts)
    if (u(rng) < s.short_context) c = window - kept(rng);
  return cuts;
}

// The loss between predicted and true frames [B, R, F] (Settings::loss),
// plus Settings::velocity_loss times the squared error of their changes from
// `last` [B, 1, F], the last observed frame, on.
torch::Tensor frames_loss(const torch::Tensor& pred, const torch::Tensor& truth, const torch::Tensor& last,
                          const Settings& s) {
  torch::Tensor l = s.loss == Loss::mse ? torch::mse_loss(pred, truth)
                                        // (the small constant keeps the gradient of the norm finite at zero error)
                                        : ((pred - truth).pow(2).sum(-1) + 1e-12).sqrt().mean();
  if (s.velocity_loss > 0) {
    const auto changes = [&last](const torch::Tensor& frames) {
      return torch::diff(torch::cat({last, frames}, 1), 1, 1);
    };
    l = l + s.velocity_loss * torch::mse_loss(changes(pred), changes(truth));
  }
  return l;
}

// Loss of one batch: one-step (paper) or rollout of R steps fed back; Arch::dct, its block.
torch::Tensor batch_loss(Net& net, const torch::Tensor& seq, const Settings& s) {
  const int window_frames = s.model_window();
  torch::Tensor x = seq.slice(1, 0, window_frames);
  torch::Tensor y = seq.slice(1, window_frames, window_frames + s.rollout);
  // shift-invariant: no mean
  if (s.arch == Arch::dct) return frames_loss(net->forward_block(x), y, x.slice(1, window_frames - 1), s);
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
  return frames_loss(torch::stack(preds, 1), y, x.slice(1, window_frames - 1), s);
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
double train_epoch(Net& net, torch::optim::Adam& opt, WindowChunks& chunks, int features, const Settings& s,
                   Checkpoint& state, const std::function<bool()>& out_of_time, ProcessGroup* group, StepClock* clock,
                   int* batches_run, bool* stopped) {
  using Clock = std::chrono::steady_clock;
  const int len = s.model_window() + s.rollout;
  net->train();
  const std::vector<torch::Tensor> params = net->parameters();
  const std::size_t batch = static_cast<std::size_t>(s.batch);
  const std::size_t ranks = group ? static_cast<std::size_t>(group->size()) : 1;
  const std::size_t rank = group ? static_cast<std::size_t>(group->rank()) : 0;
  // Chunks in a new order every epoch (a streamed run reads one at a time);
  // state.order holds each chunk's windows in turn, shuffled on every visit.
  std::vector<int> visit(static_cast<std::size_t>(chunks.chunks()));
  std::iota(visit.begin(), visit.end(), 0);
  if (visit.size() > 1) std::shuffle(visit.begin(), visit.end(), state.rng);
  std::vector<std::size_t> offset(visit.size() + 1, 0);
  for (std::size_t k = 0; k < visit.size(); ++k) offset[k + 1] = offset[k] + chunks.windows(static_cast<int>(k));
  double sum = 0;
  int batches = 0;
  *stopped = false;
  for (const int k : visit) {
    const Windows& tw = chunks.load(k);
    const auto first = state.order.begin() + static_cast<std::ptrdiff_t>(offset[static_cast<std::size_t>(k)]);
    const std::size_t n = chunks.windows(k);
    std::shuffle(first, first + static_cast<std::ptrdiff_t>(n), state.rng);
    for (std::size_t b = 0; b < n && !*stopped; b += batch * ranks) {
      const auto t0 = Clock::now();
      const std::size_t lo = std::min(n, b + rank * batch), hi = std::min(n, lo + batch);
      const std::vector<int> pick(first + static_cast<std::ptrdiff_t>(lo), first + static_cast<std::ptrdiff_t>(hi));
      const std::vector<int> cuts = context_cuts(std::min(n, b + batch * ranks) - b, s, state.rng);
      opt.zero_grad();
      double loss = 0;
      if (!pick.empty()) {
        torch::Tensor l =
            batch_loss(net, batch_tensor(tw, pick, len, features, cuts.empty() ? nullptr : cuts.data() + (lo - b)), s);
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
      *stopped = stop;
    }
    if (*stopped) break;
  }
  *batches_run = batches;
  return sum / std::max(1, batches);
}

// The mean batch loss over the validation windows (eval mode); `fallback` when there are none.
// In a process group each rank scores every size-th batch and the sums are
// all-reduced, so every rank gets the same loss.
double validation_loss(Net& net, WindowChunks& chunks, int features, const Settings& s, double fallback,
                       ProcessGroup* group) {
  torch::NoGradGuard ng;
  net->eval();
  const int len = s.model_window() + s.rollout;
  double vs = 0, vb = 0;
  long batch = 0;
  const long ranks = group ? group->size() : 1, rank = group ? group->rank() : 0;
  for (int k = 0; k < chunks.chunks(); ++k) {
    const Windows& vw = chunks.load(k);
    std::vector<int> all(vw.starts.size());
    std::iota(all.begin(), all.end(), 0);
    for (std::size_t b = 0; b < all.size(); b += 256) {
      if (batch++ % ranks != rank) continue;
      const std::vector<int> pick(all.begin() + static_cast<std::ptrdiff_t>(b),
                                  all.begin() + static_cast<std::ptrdiff_t>(std::min(all.size(), b + 256)));
      vs += batch_loss(net, batch_tensor(vw, pick, len, features), s).item<double>();
      ++vb;
    }
  }
  if (group) {
    const std::vector<double> sums = group->sum({vs, vb});
    vs = sums[0];
    vb = sums[1];
  }
  return vb > 0 ? vs / vb : fallback;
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

// What every rank of a run must agree on: the windows per chunk, the
// network's size and the settings that shape the steps.
std::string run_fingerprint(WindowChunks& tw, Net& net, const Settings& s) {
  std::string fp = "chunks " + std::to_string(tw.chunks()) + ":";
  for (int k = 0; k < tw.chunks(); ++k) fp += " " + std::to_string(tw.windows(k));
  long params = 0;
  for (const torch::Tensor& p : net->parameters()) params += p.numel();
  fp += "; parameters " + std::to_string(params) + "; arch " + arch_name(s.arch) + " batch " + std::to_string(s.batch) +
        " rollout " + std::to_string(s.rollout) + " window " + std::to_string(s.window) + " epochs " +
        std::to_string(s.epochs) + " seed " + std::to_string(s.seed) + " loss " + loss_name(s.loss) + " velocity " +
        std::to_string(s.velocity_loss) + " short context " + std::to_string(s.short_context) +
        (s.dct_absolute ? " absolute" : "");
  return fp;
}

// Fails on every rank when some rank's fingerprint is not rank 0's (their
// steps would not pair up).
void check_same_run(ProcessGroup& group, const std::string& mine) {
  const std::string lead = group.share("run", mine);
  if (group.any(lead != mine))
    throw Error("rank " + std::to_string(group.rank()) + " of " + std::to_string(group.size()) +
                ": the ranks do not train on the same data and settings" +
                (lead != mine ? " (rank 0: " + lead + "; this rank: " + mine + ")" : std::string(" as rank 0")));
}

// A checkpoint's window order is kept when it is, chunk by chunk, an order of
// that chunk's windows (another --max-memory cuts other chunks); else every
// chunk starts from its own order again.
void keep_order_in_chunks(std::vector<int>& order, WindowChunks& tw) {
  std::size_t at = 0;
  bool ok = order.size() == tw.total();
  for (int k = 0; k < tw.chunks() && ok; ++k) {
    const std::size_t n = tw.windows(k);
    std::vector<char> seen(n, 0);
    for (std::size_t i = at; i < at + n && ok; ++i) {
      ok = order[i] >= 0 && static_cast<std::size_t>(order[i]) < n && !seen[static_cast<std::size_t>(order[i])];
      if (ok) seen[static_cast<std::size_t>(order[i])] = 1;
    }
    at += n;
  }
  if (ok) return;
  order.clear();
  for (int k = 0; k < tw.chunks(); ++k)
    for (std::size_t i = 0; i < tw.windows(k); ++i) order.push_back(static_cast<int>(i));
}

}  // namespace

int resolve_rollout(const Settings& s, const std::vector<TrainingClip>& clips) {
  std::vector<int> frames;
  for (const TrainingClip& c : clips) frames.push_back(c.clip.frames());
  return resolve_rollout_for_frames(s, frames);
}

int resolve_rollout_for_frames(const Settings& s, const std::vector<int>& clip_frames) {
  if (s.rollout != Settings::kAutoRollout) return s.rollout;
  if (s.arch == Arch::paper) return Settings::paper().rollout;
  if (clip_frames.empty()) throw Error("no training clips to resolve the rollout from");
  std::vector<int> room;
  for (int f : clip_frames) room.push_back(f / s.rate_step - s.model_window());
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
  if (s.root != RootFrame::world) {
    features::Normalizer ref;
    for (const TrainingSeries& w : world)
      if (std::find(report->val_clips.begin(), report->val_clips.end(), w.id) == report->val_clips.end())
        widen(ref, w.features);
    set_reference_ranges(*model.impl(), ref, world.front().features.channel_names());
  }
  return model;
}

Model train_series(const std::vector<TrainingSeries>& series, const std::string& style, const Settings& settings,
                   TrainReport* report, const Progress& progress, const std::string& resume,
                   const Snapshots& snapshots) {
  settings.validate();
  if (series.empty()) throw Error("no training clips for style '" + style + "'");
  Settings s = settings;
  s.rollout = resolve_series_rollout(settings, series);
  std::mt19937 rng(s.seed);
  const Split split = split_by_id(series, rng);
  RunData data;
  data.names = split.train[0].channel_names();
  for (const Clip& c : split.train) widen(data.norm, c);
  finish(data.norm, s.uniform_scale);
  data.series_fps = series[0].features.fps();
  data.val_ids = split.val_ids;
  HeldWindows tw(cut_windows(split.train, data.norm, s)), vw(cut_windows(split.val, data.norm, s));
  data.train = &tw;
  data.val = &vw;
  Model model = train_core(data, style, s, rng, report, progress, resume, snapshots);
  if (report)
    for (const std::vector<Clip>* part : {&split.train, &split.val})
      for (const Clip& c : *part) {  // the split's series, held beside the windows
        report->feature_frames += c.frames();
        report->feature_bytes += static_cast<double>(c.data().size() * sizeof(float));
      }
  return model;
}

Model train_core(const RunData& data, const std::string& style, const Settings& s, const std::mt19937& rng,
                 TrainReport* report, const Progress& progress, const std::string& resume, const Snapshots& snapshots) {
  WindowChunks& tw = *data.train;
  WindowChunks& vw = *data.val;
  if (tw.total() == 0)
    throw Error("no training clip of style '" + style + "' is long enough for a window of " + std::to_string(s.window) +
                " frames plus " + std::to_string(s.rollout * s.rate_step) + " to predict");
  torch::manual_seed(s.seed);
  torch::set_num_threads(s.threads);
  Model model;
  Model::Impl& m = *model.impl();
  m.settings = s;
  m.style = style;
  m.fps = data.series_fps * s.rate_step;
  m.names = data.names;
  m.norm = data.norm;
  Checkpoint state;
  state.style = style;
  state.rng = rng;
  const int feature_count = static_cast<int>(m.names.size());
  m.net = make_net(feature_count, s);
  torch::optim::Adam opt(m.net->parameters(), torch::optim::AdamOptions(s.lr).weight_decay(s.weight_decay));
  state.average.decay = s.ema;
  state.windows = static_cast<int>(tw.total());
  for (int k = 0; k < tw.chunks(); ++k)  // each chunk's windows by their index in the chunk
    for (std::size_t i = 0; i < tw.windows(k); ++i) state.order.push_back(static_cast<int>(i));
  // Joined after the data is ready (ranks prepare it at their own pace).
  const std::unique_ptr<ProcessGroup> group =
      s.distributed.active() ? std::make_unique<ProcessGroup>(s.distributed) : nullptr;
  if (group) {
    check_same_run(*group, run_fingerprint(tw, m.net, s));
    group->broadcast(m.net->parameters());  // one start, whatever each rank drew
  }
  state.average.start(m.net);
  const auto t0 = std::chrono::steady_clock::now();
  const bool lead = !group || group->rank() == 0;  // checkpoints, snapshots
  if (!resume.empty()) {
    read_checkpoint(resume, group.get(), state, m.net, opt);
    keep_order_in_chunks(state.order, tw);
  }
  const int resumed_epoch = state.epoch;
  bool stopped_by_budget = false;
  const auto out_of_time = [&] {
    return s.max_minutes > 0 &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > s.max_minutes * 60;
  };
  const std::size_t global_batch = static_cast<std::size_t>(s.batch) * (group ? group->size() : 1);
  int batches_per_epoch = 0;
  for (int k = 0; k < tw.chunks(); ++k)
    batches_per_epoch += static_cast<int>((tw.windows(k) + global_batch - 1) / global_batch);
  StepClock clock;
  int last_epoch_batches = 0;
  std::size_t next_snapshot = 0;
  for (int epoch = state.epoch + 1; epoch <= s.epochs; ++epoch) {
    EpochReport er;
    er.epoch = epoch;
    bool budget_spent = false;
    // Rank 0 draws dropout masks from the run's generator (checkpointed); the
    // others from one of their own per epoch, so that no two ranks share masks.
    if (group && group->rank() > 0) torch::manual_seed(s.seed + 7919ull * static_cast<unsigned>(group->rank()) + epoch);
    er.train_loss = train_epoch(m.net, opt, tw, feature_count, s, state, out_of_time, group.get(), &clock,
                                &last_epoch_batches, &budget_spent);
    state.average.swap_in(m.net);  // validated, and kept as the best, instead of the raw weights
    er.val_loss = validation_loss(m.net, vw, feature_count, s, er.train_loss, group.get());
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
    rep.train_windows = static_cast<int>(tw.total());
    rep.val_windows = static_cast<int>(vw.total());
    rep.val_clips = data.val_ids;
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
    rep.feature_bytes = tw.held_bytes() + vw.held_bytes();
    *report = rep;
  }
  return model;
}

}  // namespace motiongen::generator
