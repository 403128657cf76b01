// The BOGRU generator (Section 3): GRU layers, dropout on their outputs, a
// dense layer; trained per style; generates any number of frames by feeding
// each output back in. This header is free of torch: everything that touches
// libtorch lives in src/generator/*.cpp.
//
// Architectures:
//  - paper:    GRU(F -> H) x L, dropout 0.5 on the GRU outputs, Dense(H -> F) +
//              ReLU on min-max [0, 1] features, one-step MSE loss + weight
//              decay, Adam, input window T = 240 frames at the clip's rate.
//  - residual: the style generators' recipe: output = last frame + Dense
//              (no ReLU), inputs and targets relative to the mean pose of the
//              input window, a multi-step rollout loss (predictions fed back,
//              backpropagated through), training at a quarter of the clip's rate
//              (every 4th frame, all 4 phase offsets as data) and linear
//              upsampling on output, gradient-norm clipping.
//  - dct:      a DCT-domain predictor (after LTD, Mao et al. 2019, and
//              siMLPe, Guo et al. 2023): the observed window relative to its
//              last frame, padded with that frame over the horizon, becomes
//              DCT coefficients of each feature's trajectory; a dense layer
//              over the features, `layers` blocks (a dense layer over the
//              coefficients, LayerNorm over the features, dropout, residual),
//              a dense layer; the inverse DCT gives the next `rollout` model
//              frames at once, plus the last observed frame. Loss over the
//              whole horizon; longer continuations feed each block back.
//              `hidden` is unused (the coefficient count is window + horizon).
//
// Features: the 59 rotational DOF (median-shifted Euler angles) plus the
// root's horizontal velocity (x, z per model frame) and height, so that a
// generated walk moves forward in the written file. With RootFrame::heading
// (the default) the root's three angles become pitch, the heading's offset
// from its running mean, and roll, and its velocity is taken in the running
// mean heading's axes (see RootFrame).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "motiongen/mocap/clip.h"

namespace motiongen::generator {

// The version of the default training recipe (Settings and the CLI's
// defaults): bumped whenever one changes, so that `reproduce` retrains the
// models an older recipe made. 2: heading root frame, 50-step rollout.
constexpr int kRecipeVersion = 2;

enum class Arch { paper, residual, dct };
std::string arch_name(Arch a);
Arch arch_from_name(const std::string& s);  // throws Error

// How the root enters the features. world: the AMC root angles and the
// horizontal velocity in world axes (the paper's features). heading: the
// root's rotation split as R_y(heading) R_x(pitch) R_z(roll)
// (features::RootHeading): pitch, roll and the heading's offset from its
// exponential running mean (time constant Settings::heading_seconds), with
// the horizontal velocity in the running mean heading's axes, so the model
// never sees which way the performer faces, and a turn does not flip the
// root's tilt angles by 180 degrees as AMC Euler angles do.
enum class RootFrame { world, heading };
std::string root_frame_name(RootFrame r);
RootFrame root_frame_from_name(const std::string& s);  // throws Error

// The training loss over the predicted frames: mse, the mean squared error
// of every value; frame_l2, the mean over frames of each frame's Euclidean
// norm of the error (the form of the benchmark's Euler metric: a large error
// at a far horizon weighs less against the near frames than under mse).
enum class Loss { mse, frame_l2 };
std::string loss_name(Loss l);
Loss loss_from_name(const std::string& s);  // throws Error ("mse" or "l2")

// Named training recipes: paper, the paper's architecture and settings;
// residual, the style generators' recipe (Settings' defaults); dct, the same
// features and rates with the DCT-domain predictor (Settings::dct()).
enum class Preset { paper, residual, dct };
std::string preset_name(Preset p);
Preset preset_from_name(const std::string& s);  // throws Error

// Data-parallel training on torch.distributed (c10d with Gloo): `world_size`
// processes (ranks) train one model. All ranks hold the same windows and
// draw the same shuffled order; each step, rank r runs its slice of a global
// batch of world_size x Settings::batch windows, the gradients are averaged
// over the global batch by an all-reduce (bucketed), clipped, and every rank
// takes the same optimiser step, so N ranks at batch B train the model one
// rank trains at batch N x B (without dropout: each rank draws its own
// masks). Validation is split over the ranks (each scores every N-th batch),
// so every rank keeps the same best epoch; rank 0 writes the checkpoint and
// the model. How a run is spread, so never saved with a model.
struct Distributed {
  int world_size = 1;      // 1: no process group (the other fields unused)
  int rank = 0;            // 0 .. world_size - 1
  std::string rendezvous;  // tcp://HOST:PORT (rank 0 serves it on PORT) or file://PATH (a new file on a shared folder)
  // A rendezvous, collective or peer that takes longer fails the run with an
  // error naming the rank that stopped answering.
  double timeout_seconds = 300;
  // The network interface Gloo uses ("": the environment's GLOO_SOCKET_IFNAME,
  // else loopback for file:// and a loopback host, else the address this
  // machine's hostname resolves to).
  std::string interface;
  int bucket_mib = 25;  // gradients are all-reduced in buckets of at most this size
  bool active() const { return world_size > 1; }
  void validate() const;  // throws Error
};

struct Settings {
  // Settings::rollout == kAutoRollout: train() resolves it from the training
  // clips (resolve_rollout).
  static constexpr int kAutoRollout = 0;
  Arch arch = Arch::residual;
  int layers = 2;
  int hidden = 240;
  double dropout = 0.5;
  int window = 60;             // input frames at the clip's rate (paper: 240)
  int rate_step = 4;           // model runs at clip fps / rate_step (paper: 1)
  int rollout = kAutoRollout;  // model frames of rollout loss (paper: 1)
  bool relative_to_seed_mean = true;
  bool relu_output = false;  // paper: true
  double clip_grad = 1.0;    // <= 0: off
  int epochs = 30;
  int batch = 32;
  double lr = 1e-3;
  double weight_decay = 1e-5;
  unsigned seed = 1;
  int threads = 2;
  double max_minutes = 0;  // <= 0: no time budget
  int window_stride = 2;   // model frames between training windows
  // Normalisation: false, min-max per channel to [0, 1]; true, each channel
  // shifted by its minimum and all divided by one span (the largest range), so
  // the loss weighs every channel in its own units (the benchmark's metric).
  bool uniform_scale = false;
  // Residual and dct (ignored by paper): start training from a zero output layer
  // (the untrained model is zero-velocity; only its deviations are learnt).
  bool zero_init_output = false;
  RootFrame root = RootFrame::heading;  // paper: world
  // RootFrame::heading: time constant (seconds) of the running mean heading
  // the heading offset is taken from.
  double heading_seconds = 1.0;
  // Training copies of every clip played at these speeds (resampled in time;
  // 1 = as recorded), so that a new performer's tempo is within what the model
  // saw. Copies keep their clip's id (the validation split stays by trial).
  std::vector<double> tempo = {1.0};
  // Also train on every clip mirrored left for right (mocap's
  // mirror_left_right), so that a performer's asymmetries and a take's turns
  // to one side do not become the style's.
  bool mirror = false;
  // Decay per optimiser step of an exponential moving average of the weights
  // (Polyak averaging), which validation, the best epoch and the saved model
  // use instead of the last step's weights; 0: off (the raw weights). The
  // decay warms up as (1 + t) / (10 + t) over the first steps t.
  double ema = 0;
  Loss loss = Loss::mse;
  // Weight of a velocity term added to the loss: the mean squared error of
  // the frame-to-frame changes over the predicted frames, the first change
  // taken from the last observed frame (siMLPe); 0: off.
  double velocity_loss = 0;
  // Arch::dct: the blocks see the DCT coefficients of the observed window
  // padded with its last frame as it is (LTD, siMLPe), so the pose itself
  // informs the prediction; false, of the window relative to its last frame
  // (shift-invariant). The output is the last frame plus the inverse DCT of
  // the horizon either way.
  bool dct_absolute = false;
  // Probability that a training window's observed part is cut to a random
  // length (1 .. the model window, uniform) and front-padded with its first
  // kept frame, as a seed shorter than the window is at inference, so that
  // the model also serves short seeds; 0: off.
  double short_context = 0;
  std::string checkpoint;            // written (atomically) after every epoch; "" for none
  Distributed distributed;           // one process unless world_size > 1 (rank 0 writes `checkpoint`)
  void validate() const;             // throws Error
  static Settings paper();           // the paper's architecture and settings
  static Settings dct();             // the DCT-domain predictor on the residual recipe's features
  static Settings preset(Preset p);  // paper: paper(); residual: Settings{}; dct: dct()
  int model_window() const { return std::max(1, window / rate_step); }
  // Upper bounds validate() enforces, far above any useful model, so that
  // settings read from a file cannot ask for an absurd network.
  static constexpr int kMaxLayers = 16;
  static constexpr int kMaxBlocks = 64;          // Arch::dct's layers
  static constexpr int kMaxDctFrames = 1 << 10;  // Arch::dct: model window + horizon
  static constexpr int kMaxHidden = 4096;
  static constexpr int kMaxWindow = 1 << 16;  // frames at the clip's rate
  static constexpr int kMaxTempos = 64;
};

struct TrainingClip {
  std::string id;  // trial id; the validation split never splits one
  Clip clip;       // AMC clip, full skeleton layout
};

// The longest rollout that kAutoRollout resolves to (model steps).
constexpr int kMaxAutoRollout = 50;

// The rollout train() uses for `settings` on `clips`: settings.rollout unless
// it is kAutoRollout; then for Arch::paper, Settings::paper()'s rollout; for
// Arch::residual and Arch::dct, kMaxAutoRollout model steps, fewer where the clips are too
// short for it, so that at least three quarters of the clips (at the model's
// rate, less the model window) give a training window; at least 1.
int resolve_rollout(const Settings& settings, const std::vector<TrainingClip>& clips);  // throws Error

// Process-wide (glibc mallopt): keeps training's large activation buffers in the heap. Call once, before training, in a
// process that does little else.
void keep_training_buffers_resident();

// A generic feature series (frames x F at the model's rate, any channel
// names; no skeleton needed), e.g. the benchmark's expmap rows.
struct TrainingSeries {
  std::string id;  // file or trial: the validation split never splits one id
  Clip features;   // all series share one channel layout and rate
};

// How a model runs at batch 1 when it generates (generate, predict_series,
// next_frame): `fast`, the hand-written GRU step on float arrays copied from
// the trained weights (src/generator/fast_gru.h; the default); `libtorch`,
// the torch module itself, the reference it is tested against.
enum class Inference { fast, libtorch };

struct EpochReport {
  int epoch = 0;
  double train_loss = 0, val_loss = 0;
  double seconds = 0;
};

struct TrainReport {
  std::vector<EpochReport> epochs;
  int best_epoch = 0;
  int train_windows = 0, val_windows = 0;
  std::vector<std::string> val_clips;
  bool stopped_by_budget = false;
  // Batches of a full epoch, and those the last epoch ran (fewer when the
  // time budget ended it: the budget is checked after every batch, and the
  // cut epoch is validated and counts as done).
  int batches_per_epoch = 0, last_epoch_batches = 0;
  int rollout = 0;        // the rollout trained with (kAutoRollout resolved)
  int resumed_epoch = 0;  // epochs the checkpoint resumed from held (0: not resumed)
  // Throughput of this run: ranks, windows per optimiser step over all ranks,
  // optimiser steps, their wall time (batches, backward, all-reduce,
  // clipping, optimiser, averaging) and the part spent in the gradient
  // all-reduce (0 for one rank).
  int world_size = 1, global_batch = 0;
  long steps = 0;
  double step_seconds = 0, allreduce_seconds = 0;
  // Feature frames (all training copies, training and validation, at the
  // model's rate) and the most bytes training held for them at once:
  // train_series, the split's feature series and their normalised windows
  // (the caller's series not counted; train() holds those too);
  // train_streamed, the windows of the chunks held.
  long feature_frames = 0;
  double feature_bytes = 0;
  int chunks = 1;  // train_streamed: chunks of the training part (1: held whole)
};

class Model {
 public:
  Model();
  ~Model();
  Model(Model&&) noexcept;
  Model& operator=(Model&&) noexcept;

  const Settings& settings() const;
  const std::string& style() const;
  double fps() const;  // the clip rate it was trained on
  // The ASF of its training clips, which other rigs are retargeted onto
  // (null for files written before it was saved).
  const std::shared_ptr<const Skeleton>& skeleton() const;
  const std::vector<std::string>& feature_names() const;
  // Training ranges of the features (min-max normalisation).
  const std::vector<float>& feature_min() const;
  const std::vector<float>& feature_max() const;
  // The training range of a clip-side feature by name: a feature of the model
  // ("lfemur.rx", "root.height"), or, for a model whose root features are not
  // the clip's (RootFrame::heading), the range of the world-frame feature
  // ("root.rx") over the same training clips, so that errors normalised by it
  // compare with a world-frame model's. False when unknown.
  bool training_range(const std::string& name, float* min, float* max) const;

  // Which path generation uses (not saved with the model; fast by default).
  void set_inference(Inference inference);
  Inference inference() const;

  // Continues `seed` (AMC, full layout; its last frames are the context) for
  // `frames` new frames at the seed's rate. Returns the new frames only, in the
  // seed's channel layout (root translation continues from the seed's end;
  // each rotation channel is shifted by whole turns to continue the seed's
  // last value without a jump).
  Clip generate(const Clip& seed, int frames) const;

  void save(const std::string& path) const;
  static Model load(const std::string& path);

  // Continues a window of feature rows (`frames` x F, feature units, at the
  // model's rate; the last min(frames, model window) rows are the context) by
  // `steps` rows: the same normalisation, seed-mean shift, feedback and
  // clamping to the training range as generate() (widened by `clamp_margin`
  // on both sides, in normalised units; infinity: no clamping). Returns
  // steps x F.
  std::vector<float> predict_series(const float* window, int frames, int steps, float clamp_margin = 0.0f) const;

  // The network's raw next-frame output for `frames` x F normalised input
  // values (eval mode; no mean shift, no clamping): for golden tests. For
  // Arch::dct, `frames` must be the model window and the result is the
  // predicted block (rollout x F).
  std::vector<float> next_frame(const std::vector<float>& window, int frames) const;
  // A model from given tensors (PyTorch names: gru.weight_ih_l0, ...,
  // dense.weight, dense.bias); feature names and ranges as given.
  static Model from_parameters(const Settings& settings, const std::vector<std::string>& feature_names,
                               const std::vector<std::pair<std::string, std::vector<float>>>& tensors);
  // The network's tensors by those names, in the module's order, each
  // flattened row-major (what from_parameters takes).
  std::vector<std::pair<std::string, std::vector<float>>> parameters() const;

  struct Impl;
  Impl* impl() const { return impl_.get(); }

 private:
  std::unique_ptr<Impl> impl_;
};

// A folder of model files: each file's style is read from the file (no
// naming rule). Files that are not generator models are skipped; two models
// of one style, or a corrupt model file, are errors naming the files.
struct Bank {
  std::vector<Model> models;
  std::vector<std::string> files;
  const Model* find(const std::string& style) const;  // nullptr when absent
  std::string style_list() const;                     // its styles, comma-separated (for messages)
};
Bank load_bank(const std::string& dir);

// Continues `seed` with each (model, frames) in turn: every model starts from
// what came before (its context includes the previous style's last frames).
// At each seam the first `blend_frames` new frames ease from the previous
// motion, carried on at its last velocity, into the model's frames (the seed
// itself is never changed). Returns the seed followed by all new frames.
Clip generate_sequence(const Clip& seed, const std::vector<std::pair<const Model*, int>>& parts, int blend_frames = 24);

// Fills the channels of `bones` in frames [first, last] (0-based, inclusive)
// from the model's continuation of the frames before `first`, with a linear
// correction that meets the true value after the gap. Other channels keep
// their values. Needs at least one frame before the gap.
Clip repair(const Model& model, const Clip& clip, const std::vector<std::string>& bones, int first, int last);

using Progress = std::function<void(const EpochReport&, int total_epochs)>;

// Snapshots of a training run (a learning curve): after the first epoch that
// ends at or past each of `minutes` (elapsed training time, ascending),
// `take` gets the model training would give if it stopped then (the best
// epoch so far by validation loss, frozen as a saved model is) and the epoch
// just finished.
struct Snapshots {
  std::vector<double> minutes;
  std::function<void(const Model& model, double minutes, const EpochReport& last)> take;
};

// `resume`: a checkpoint written by an earlier run with the same clips and
// settings; training continues after its epoch and ends with the same weights
// as an uninterrupted run. settings.rollout == kAutoRollout is resolved by
// resolve_rollout (the model's settings() and report->rollout hold the value).
Model train(const std::vector<TrainingClip>& clips, const std::string& style, const Settings& settings,
            TrainReport* report = nullptr, const Progress& progress = {}, const std::string& resume = {});

// A training clip that train_streamed reads when it needs it: `load` returns
// what a TrainingClip holds (an AMC clip, full layout; every source at one
// frame rate), the same clip every time.
struct ClipSource {
  std::string id;  // trial id; the validation split never splits one
  std::function<Clip()> load;
};

// train() on clips read from their files as needed, so that the training
// windows held stay within `max_memory_gb` (half of it for the training
// part, half for the validation part). A first pass reads every clip once
// (the rollout, the normaliser, the window counts); each part's clips are then
// grouped, in order, into chunks whose windows fit (a clip above it makes a
// chunk alone), and every epoch visits the training chunks in a new shuffled
// order, reading each chunk's clips again, one chunk held at a time. With a
// cap that holds each part whole there is one chunk per part, read once, and
// the model is the one train() makes of the same clips. report->chunks: the
// training part's chunks.
Model train_streamed(const std::vector<ClipSource>& sources, const std::string& style, const Settings& settings,
                     double max_memory_gb, TrainReport* report = nullptr, const Progress& progress = {},
                     const std::string& resume = {});

// The training core: `series` already holds the features (validation split
// by id, about 20 % of the ids when there are 3+; min-max normalisation fit
// on the training part). train() is this on the AMC clips' generator features
// (every rate_step-th frame, all phases). The model's fps() is the series
// rate times rate_step. kAutoRollout resolves as in resolve_rollout, on the
// series' frames.
Model train_series(const std::vector<TrainingSeries>& series, const std::string& style, const Settings& settings,
                   TrainReport* report = nullptr, const Progress& progress = {}, const std::string& resume = {},
                   const Snapshots& snapshots = {});

// Generator features of an AMC clip (frames x (rotational DOF + 3)).
Clip generator_features(const Clip& clip, RootFrame root = RootFrame::world, double heading_seconds = 1.0);

}  // namespace motiongen::generator
