#include "generator/generator.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numeric>
#include <optional>
#include <random>
#include <sstream>

#include <ATen/CPUGeneratorImpl.h>
#include <malloc.h>

#include "features/features.h"
#include "generator/fast_gru.h"
#include "mocap/container.h"
#include "mocap/convert.h"
#include "mocap/error.h"

namespace motiongen::generator {

std::string root_frame_name(RootFrame r) { return r == RootFrame::world ? "world" : "heading"; }
RootFrame root_frame_from_name(const std::string& s) {
  if (s == "world") return RootFrame::world;
  if (s == "heading") return RootFrame::heading;
  throw Error("unknown root frame '" + s + "' (world or heading)");
}

std::string arch_name(Arch a) { return a == Arch::paper ? "paper" : "residual"; }
Arch arch_from_name(const std::string& s) {
  if (s == "paper") return Arch::paper;
  if (s == "residual") return Arch::residual;
  throw Error("unknown architecture '" + s + "' (paper or residual)");
}

void Settings::validate() const {
  if (layers < 1 || hidden < 1) throw Error("layers and hidden units must be positive");
  if (!(dropout >= 0 && dropout < 1)) throw Error("dropout must be in [0, 1)");
  if (window < 1 || rate_step < 1 || rollout < 1) throw Error("window, rate step and rollout must be positive");
  if (epochs < 1 || batch < 1) throw Error("epochs and batch must be positive");
  if (!(lr > 0) || weight_decay < 0) throw Error("learning rate must be positive and weight decay >= 0");
  if (threads < 1) throw Error("threads must be >= 1");
  if (window_stride < 1) throw Error("window stride must be >= 1");
  if (!(heading_seconds > 0 && heading_seconds <= 60)) throw Error("heading time constant must be in (0, 60] seconds");
  if (!(ema >= 0 && ema < 1)) throw Error("weight-average decay must be in [0, 1)");
  if (tempo.empty()) throw Error("at least one training tempo is needed (1 = as recorded)");
  for (double t : tempo)
    if (!(t >= 0.25 && t <= 4)) throw Error("training tempo must be in [0.25, 4]");
  for (std::size_t i = 0; i < tempo.size(); ++i)
    for (std::size_t k = i + 1; k < tempo.size(); ++k)
      if (tempo[i] == tempo[k]) throw Error("training tempo " + std::to_string(tempo[i]) + " given twice");
}

Settings Settings::paper() {
  Settings s;
  s.arch = Arch::paper;
  s.window = 240;
  s.rate_step = 1;
  s.rollout = 1;
  s.relative_to_seed_mean = false;
  s.relu_output = true;
  s.clip_grad = 0;
  s.window_stride = 4;
  s.root = RootFrame::world;
  return s;
}

namespace {

// Training allocates and frees the same large activation buffers every step;
// glibc returns blocks above its mmap threshold to the system each time, and
// the page faults of getting them back cost ~5 % of a step. Keeping them in the
// heap (a higher mmap and trim threshold, process-wide, like the thread count)
// avoids that. Measured by bench/generator_bench.
void keep_training_buffers() {
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

const ContainerKind kKind{"MOTIONGEN-GEN\n\0\0", 1, "generator model"};

struct NetImpl : torch::nn::Module {
  NetImpl(int features, const Settings& s) : residual(s.arch == Arch::residual), relu(s.relu_output) {
    gru = register_module("gru", torch::nn::GRU(torch::nn::GRUOptions(features, s.hidden)
                                                    .num_layers(s.layers)
                                                    .batch_first(true)
                                                    .dropout(s.layers > 1 ? s.dropout : 0.0)));
    drop = register_module("drop", torch::nn::Dropout(s.dropout));
    dense = register_module("dense", torch::nn::Linear(s.hidden, features));
  }
  // x: [B, T, F]; h: [L, B, H] or undefined. Returns the next frame [B, F] and the state.
  std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& x, const torch::Tensor& h) {
    auto res = h.defined() ? gru->forward(x, h) : gru->forward(x);
    const torch::Tensor out = std::get<0>(res);
    torch::Tensor y = dense->forward(drop->forward(out.select(1, out.size(1) - 1)));
    if (residual) y = x.select(1, x.size(1) - 1) + y;
    if (relu) y = torch::relu(y);
    return {y, std::get<1>(res)};
  }
  bool residual, relu;
  torch::nn::GRU gru{nullptr};
  torch::nn::Dropout drop{nullptr};
  torch::nn::Linear dense{nullptr};
};
TORCH_MODULE(Net);

// The batch-1 inference copy of a module's weights (eval mode: no dropout).
FastNet fast_net(Net& net, const Settings& s) {
  torch::NoGradGuard ng;
  auto named = net->named_parameters();
  std::vector<torch::Tensor> keep;  // contiguous copies, alive until FastNet has copied them
  const auto ptr = [&](const std::string& name) {
    const torch::Tensor* t = named.find(name);
    if (!t) throw Error("generator network has no tensor '" + name + "'");
    keep.push_back(t->detach().to(torch::kFloat).contiguous());
    return static_cast<const float*>(keep.back().data_ptr<float>());
  };
  std::vector<FastNet::LayerWeights> layers;
  for (int l = 0; l < s.layers; ++l) {
    const std::string k = std::to_string(l);
    layers.push_back({ptr("gru.weight_ih_l" + k), ptr("gru.weight_hh_l" + k), ptr("gru.bias_ih_l" + k), ptr("gru.bias_hh_l" + k)});
  }
  const float* dw = ptr("dense.weight");
  const float* db = ptr("dense.bias");
  return FastNet(static_cast<int>(net->dense->weight.size(0)), s.hidden, layers, dw, db, net->residual, net->relu);
}

// Every `step`-th frame from `phase`, as a clip at fps / step.
Clip subsample(const Clip& clip, int step, int phase) {
  std::vector<float> d;
  int n = 0;
  for (int f = phase; f < clip.frames(); f += step, ++n) d.insert(d.end(), clip.row(f), clip.row(f) + clip.channels());
  return Clip(clip.skeleton(), clip.channel_names(), clip.fps() / step, std::move(d), clip.angle_unit());
}

}  // namespace

namespace {

// The running mean of the heading (RootFrame::heading): an exponential mean
// with a time constant of `seconds`, at the features' rate.
// A checkpoint's list of tensors as float arrays, and back (shaped like
// `like`; a different count or size is another model's checkpoint).
nlohmann::json tensors_json(const std::vector<torch::Tensor>& ts) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& t : ts) {
    const torch::Tensor c = t.contiguous();
    out.push_back(std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel()));
  }
  return out;
}
std::vector<torch::Tensor> tensors_from_json(const nlohmann::json& j, const std::vector<torch::Tensor>& like,
                                             const std::string& path) {
  if (j.size() != like.size()) throw Error("checkpoint was made with another model size", path);
  std::vector<torch::Tensor> out;
  for (std::size_t i = 0; i < like.size(); ++i) {
    const auto v = j[i].get<std::vector<float>>();
    if (static_cast<long>(v.size()) != like[i].numel()) throw Error("checkpoint was made with another model size", path);
    out.push_back(torch::from_blob(const_cast<float*>(v.data()), like[i].sizes(), torch::kFloat).clone());
  }
  return out;
}

double heading_alpha(double fps, double seconds) { return 1.0 - std::exp(-1.0 / (fps * seconds)); }

// Generator features; for RootFrame::heading also the running mean heading
// before each frame (`mean_before`, degrees) and after the last one
// (`mean_after`), and the world-frame features of the same clip (`world`).
Clip features_of(const Clip& clip, RootFrame root, double heading_seconds, std::vector<double>* mean_before = nullptr,
                 double* mean_after = nullptr, Clip* world = nullptr) {
  const Clip rot = features::extract(clip, features::Kind::euler);
  const int tx = clip.find_channel("root.tx"), ty = clip.find_channel("root.ty"), tz = clip.find_channel("root.tz");
  if (tx < 0 || ty < 0 || tz < 0) throw Error("generator features need the root's tx ty tz channels");
  std::vector<std::string> names = rot.channel_names();
  const bool heading = root == RootFrame::heading;
  names.push_back(heading ? "root.heading_vx" : "root.vx");
  names.push_back(heading ? "root.heading_vz" : "root.vz");
  names.push_back("root.height");
  const std::size_t F = names.size();
  std::vector<float> d(static_cast<std::size_t>(clip.frames()) * F);
  for (int f = 0; f < clip.frames(); ++f) {
    float* out = d.data() + static_cast<std::size_t>(f) * F;
    std::copy(rot.row(f), rot.row(f) + rot.channels(), out);
    // Backward differences (frame 0 repeats frame 1's velocity).
    const int a = f == 0 ? 0 : f - 1, b = f == 0 ? std::min(1, clip.frames() - 1) : f;
    out[F - 3] = clip.at(b, tx) - clip.at(a, tx);
    out[F - 2] = clip.at(b, tz) - clip.at(a, tz);
    out[F - 1] = clip.at(f, ty);
  }
  if (world) {
    std::vector<std::string> world_names = rot.channel_names();
    world_names.insert(world_names.end(), {"root.vx", "root.vz", "root.height"});
    *world = Clip(clip.skeleton(), std::move(world_names), clip.fps(), d, clip.angle_unit());
  }
  if (heading && !clip.has_full_layout()) throw Error("heading-relative features need the clip's full skeleton layout");
  if (heading && clip.frames() > 0) {
    // Pitch and roll; the heading as its offset from its running mean (bounded,
    // and what the model predicts: errors move the mean only by alpha times
    // the offset's error, not by the whole error every frame, as a predicted
    // rate of turn would); the velocity in the running mean heading's axes.
    const features::RootHeading split(*clip.skeleton());
    const int rx = rot.find_channel("root.rx"), ry = rot.find_channel("root.ry"), rz = rot.find_channel("root.rz");
    if (rx < 0 || ry < 0 || rz < 0) throw Error("heading-relative features need the root's rx ry rz channels");
    names[static_cast<std::size_t>(rx)] = "root.pitch";
    names[static_cast<std::size_t>(ry)] = "root.heading_offset";
    names[static_cast<std::size_t>(rz)] = "root.roll";
    const double unit = clip.angle_unit() == AngleUnit::degrees ? 1.0 : deg2rad(1.0);  // split() gives degrees
    const double alpha = heading_alpha(clip.fps(), heading_seconds);
    std::vector<std::array<double, 3>> hpr(static_cast<std::size_t>(clip.frames()));
    for (int f = 0; f < clip.frames(); ++f)
      hpr[static_cast<std::size_t>(f)] = split.split(clip.row(f), clip.angle_unit(), f ? hpr[static_cast<std::size_t>(f - 1)][0] : 0.0);
    if (mean_before) mean_before->resize(static_cast<std::size_t>(clip.frames()));
    double mean = hpr[0][0];
    for (int f = 0; f < clip.frames(); ++f) {
      float* out = d.data() + static_cast<std::size_t>(f) * F;
      const auto& h = hpr[static_cast<std::size_t>(f)];
      if (mean_before) (*mean_before)[static_cast<std::size_t>(f)] = mean;
      out[rx] = static_cast<float>(h[1] * unit);
      out[rz] = static_cast<float>(h[2] * unit);
      const double offset = h[0] - mean;
      out[ry] = static_cast<float>(offset * unit);
      // The velocity in the mean heading's axes: R_y(-mean) v.
      const double c = std::cos(deg2rad(mean)), sn = std::sin(deg2rad(mean));
      const double vx = out[F - 3], vz = out[F - 2];
      out[F - 3] = static_cast<float>(c * vx - sn * vz);
      out[F - 2] = static_cast<float>(sn * vx + c * vz);
      mean += alpha * offset;
    }
    if (mean_after) *mean_after = mean;
  }
  return Clip(clip.skeleton(), names, clip.fps(), std::move(d), clip.angle_unit());
}

}  // namespace

Clip generator_features(const Clip& clip, RootFrame root, double heading_seconds) {
  return features_of(clip, root, heading_seconds);
}

struct Model::Impl {
  Settings settings;
  std::string style;
  double fps = 120;
  std::vector<std::string> names;
  features::Normalizer norm;
  // RootFrame::heading: the world-frame root features' training ranges (see
  // Model::training_range).
  std::vector<std::string> reference_names;
  std::vector<float> reference_min, reference_max;
  mutable Net net{nullptr};  // forward() is not const in libtorch
  FastNet fast;              // net's weights for batch-1 inference, set by freeze()
  Inference inference = Inference::fast;
  // The module is final (trained or loaded): eval mode, the fast copy made.
  void freeze() {
    net->eval();
    fast = fast_net(net, settings);
  }
};

Model::Model() : impl_(std::make_unique<Impl>()) {}
Model::~Model() = default;
Model::Model(Model&&) noexcept = default;
Model& Model::operator=(Model&&) noexcept = default;
const Settings& Model::settings() const { return impl_->settings; }
const std::string& Model::style() const { return impl_->style; }
double Model::fps() const { return impl_->fps; }
const std::vector<std::string>& Model::feature_names() const { return impl_->names; }
const std::vector<float>& Model::feature_min() const { return impl_->norm.min; }
const std::vector<float>& Model::feature_max() const { return impl_->norm.max; }
bool Model::training_range(const std::string& name, float* min, float* max) const {
  const Impl& m = *impl_;
  for (std::size_t k = 0; k < m.names.size(); ++k)
    if (m.names[k] == name) {
      *min = m.norm.min[k];
      *max = m.norm.max[k];
      return true;
    }
  for (std::size_t k = 0; k < m.reference_names.size(); ++k)
    if (m.reference_names[k] == name) {
      *min = m.reference_min[k];
      *max = m.reference_max[k];
      return true;
    }
  return false;
}

void Model::set_inference(Inference inference) { impl_->inference = inference; }
Inference Model::inference() const { return impl_->inference; }

namespace {

struct Windows {
  std::vector<std::vector<float>> series;  // normalised features, frames x F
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

// Batch [B, T + R, F] of the given windows.
torch::Tensor batch_tensor(const Windows& w, const std::vector<int>& pick, int len, int F) {
  torch::Tensor t = torch::empty({static_cast<long>(pick.size()), len, F});
  float* p = t.data_ptr<float>();
  for (std::size_t b = 0; b < pick.size(); ++b) {
    const auto [series, start] = w.starts[static_cast<std::size_t>(pick[b])];
    const float* src = w.series[static_cast<std::size_t>(series)].data() + static_cast<std::size_t>(start) * static_cast<std::size_t>(F);
    std::copy(src, src + static_cast<std::size_t>(len) * static_cast<std::size_t>(F), p + b * static_cast<std::size_t>(len) * static_cast<std::size_t>(F));
  }
  return t;
}

// Loss of one batch: one-step (paper) or rollout of R steps fed back.
torch::Tensor batch_loss(Net& net, const torch::Tensor& seq, const Settings& s) {
  const int T = s.model_window();
  torch::Tensor x = seq.slice(1, 0, T);
  torch::Tensor y = seq.slice(1, T, T + s.rollout);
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
  return torch::mse_loss(torch::stack(preds, 1), y);
}

}  // namespace

namespace {

const ContainerKind kCheckpoint{"MOTIONGEN-GCKP\n\0", 1, "generator checkpoint"};

std::string module_bytes(Net& net) {
  std::ostringstream os;
  torch::save(net, os);
  return os.str();
}

std::string optimizer_bytes(torch::optim::Adam& opt) {
  torch::serialize::OutputArchive ar;
  opt.save(ar);
  std::ostringstream os;
  ar.save_to(os);
  return os.str();
}

std::vector<std::uint8_t> as_bytes(const std::string& s) { return std::vector<std::uint8_t>(s.begin(), s.end()); }

}  // namespace

Model train(const std::vector<TrainingClip>& clips, const std::string& style, const Settings& s, TrainReport* report,
            const Progress& progress, const std::string& resume) {
  s.validate();
  if (clips.empty()) throw Error("no training clips for style '" + style + "'");
  const double fps = clips[0].clip.fps();
  std::vector<TrainingSeries> series;
  std::vector<TrainingSeries> world;  // RootFrame::heading: the world-frame features of the same copies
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
                                         : resample(Clip(source->skeleton(), source->channel_names(), fps * tempo, source->data(),
                                                         source->angle_unit()),
                                                    fps);
        for (int phase = 0; phase < s.rate_step; ++phase) {
          const Clip part = subsample(played, s.rate_step, phase);
          Clip world_part;
          series.push_back({c.id, features_of(part, s.root, s.heading_seconds, nullptr, nullptr,
                                              s.root != RootFrame::world ? &world_part : nullptr)});
          if (s.root != RootFrame::world) world.push_back({c.id, std::move(world_part)});
        }
      }
    }
  }
  TrainReport local;
  if (!report) report = &local;
  Model model = train_series(series, style, s, report, progress, resume);
  Model::Impl& m = *model.impl();
  m.fps = fps;
  if (s.root != RootFrame::world) {
    // The world-frame root features' ranges over the same training part (and
    // copies), for errors normalised like a world-frame model's.
    std::vector<const Clip*> ptrs;
    for (const TrainingSeries& w : world)
      if (std::find(report->val_clips.begin(), report->val_clips.end(), w.id) == report->val_clips.end()) ptrs.push_back(&w.features);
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
  return model;
}

Model train_series(const std::vector<TrainingSeries>& series, const std::string& style, const Settings& s,
                   TrainReport* report, const Progress& progress, const std::string& resume) {
  s.validate();
  if (series.empty()) throw Error("no training clips for style '" + style + "'");
  torch::manual_seed(s.seed);
  torch::set_num_threads(s.threads);
  keep_training_buffers();
  Model model;
  Model::Impl& m = *model.impl();
  m.settings = s;
  m.style = style;
  m.fps = series[0].features.fps() * s.rate_step;
  // Validation split by id (about 20 %, at least one id, when there are 3+),
  // ids in order of first appearance.
  std::vector<std::string> ids;
  std::vector<int> group(series.size());
  for (std::size_t i = 0; i < series.size(); ++i) {
    const auto it = std::find(ids.begin(), ids.end(), series[i].id);
    group[i] = static_cast<int>(it - ids.begin());
    if (it == ids.end()) ids.push_back(series[i].id);
    if (series[i].features.channel_names() != series[0].features.channel_names())
      throw Error("training series with different feature layouts");
    if (std::abs(series[i].features.fps() - series[0].features.fps()) > 1e-6) throw Error("training series at different frame rates");
  }
  std::vector<int> order(ids.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 rng(s.seed);
  std::shuffle(order.begin(), order.end(), rng);
  const std::size_t nval = ids.size() >= 3 ? std::max<std::size_t>(1, ids.size() / 5) : 0;
  std::vector<char> is_val(ids.size(), 0);
  for (std::size_t k = 0; k < nval; ++k) is_val[static_cast<std::size_t>(order[k])] = 1;
  std::vector<Clip> train_feats, val_feats;
  for (std::size_t i = 0; i < series.size(); ++i)
    (is_val[static_cast<std::size_t>(group[i])] ? val_feats : train_feats).push_back(series[i].features);
  if (report) {
    report->val_clips.clear();
    for (std::size_t g = 0; g < ids.size(); ++g)
      if (is_val[g]) report->val_clips.push_back(ids[g]);
  }
  m.names = train_feats[0].channel_names();
  std::vector<const Clip*> ptrs;
  for (const Clip& c : train_feats) ptrs.push_back(&c);
  m.norm.fit(ptrs);
  if (s.uniform_scale) {
    float span = 0;
    for (std::size_t k = 0; k < m.norm.min.size(); ++k) span = std::max(span, m.norm.max[k] - m.norm.min[k]);
    if (span > 1e-6f)
      for (std::size_t k = 0; k < m.norm.min.size(); ++k) m.norm.max[k] = m.norm.min[k] + span;
  }
  const Windows tw = cut_windows(train_feats, m.norm, s), vw = cut_windows(val_feats, m.norm, s);
  if (tw.starts.empty())
    throw Error("no training clip of style '" + style + "' is long enough for a window of " + std::to_string(s.window) +
                " frames plus " + std::to_string(s.rollout * s.rate_step) + " to predict");
  const int F = static_cast<int>(m.names.size());
  const int len = s.model_window() + s.rollout;
  m.net = Net(F, s);
  if (s.zero_init_output && s.arch == Arch::residual) {  // (with the paper's ReLU output it would never learn)
    torch::NoGradGuard ng;
    m.net->dense->weight.zero_();
    m.net->dense->bias.zero_();
  }
  torch::optim::Adam opt(m.net->parameters(), torch::optim::AdamOptions(s.lr).weight_decay(s.weight_decay));
  std::vector<torch::Tensor> best, average;  // best epoch's weights; the running average (s.ema > 0)
  long long average_steps = 0;                // optimiser steps averaged so far
  if (s.ema > 0)
    for (const auto& p : m.net->parameters()) average.push_back(p.detach().clone());
  double best_loss = std::numeric_limits<double>::infinity();
  const auto t0 = std::chrono::steady_clock::now();
  TrainReport rep;
  rep.train_windows = static_cast<int>(tw.starts.size());
  rep.val_windows = static_cast<int>(vw.starts.size());
  std::vector<int> idx(tw.starts.size());
  std::iota(idx.begin(), idx.end(), 0);
  int first_epoch = 1;
  if (!resume.empty()) {
    // Everything an uninterrupted run would have in memory after that epoch.
    const std::string payload = read_container(resume, kCheckpoint);
    try {
      const nlohmann::json j = nlohmann::json::from_cbor(payload);
      if (j.at("style").get<std::string>() != style || j.at("windows").get<int>() != static_cast<int>(tw.starts.size()))
        throw Error("checkpoint was made with other clips or settings", resume);
      first_epoch = j.at("epoch").get<int>() + 1;
      best_loss = j.at("best_loss").get<double>();
      rep.best_epoch = j.at("best_epoch").get<int>();
      for (const auto& e : j.at("epochs")) {
        EpochReport er;
        er.epoch = e.at(0).get<int>();
        er.train_loss = e.at(1).get<double>();
        er.val_loss = e.at(2).get<double>();
        er.seconds = e.at(3).get<double>();
        rep.epochs.push_back(er);
      }
      {
        const auto b = j.at("model").get_binary();
        std::istringstream is(std::string(b.begin(), b.end()));
        torch::load(m.net, is);
      }
      {
        const auto b = j.at("optimizer").get_binary();
        std::istringstream is(std::string(b.begin(), b.end()));
        torch::serialize::InputArchive ar;
        ar.load_from(is);
        opt.load(ar);
      }
      {
        std::istringstream is(j.at("rng").get<std::string>());
        is >> rng;
        const auto b = j.at("torch_rng").get_binary();
        torch::Tensor st = torch::empty({static_cast<long>(b.size())}, torch::kUInt8);
        std::copy(b.begin(), b.end(), st.data_ptr<std::uint8_t>());
        at::Generator gen = at::detail::getDefaultCPUGenerator();  // a handle on the default generator
        gen.set_state(st);
      }
      std::iota(idx.begin(), idx.end(), 0);
      const auto order_saved = j.at("order").get<std::vector<int>>();
      if (order_saved.size() == idx.size()) idx = order_saved;
      const auto params = m.net->parameters();
      best.clear();
      if (!j.at("best").empty()) best = tensors_from_json(j.at("best"), params, resume);
      if (j.value("ema", 0.0) != s.ema)
        throw Error("checkpoint was made with weight-average decay " + std::to_string(j.value("ema", 0.0)) +
                        ", not " + std::to_string(s.ema),
                    resume);
      if (s.ema > 0) {
        average_steps = j.at("average_steps").get<long long>();
        average = tensors_from_json(j.at("average"), params, resume);
      }
    } catch (const nlohmann::json::exception& e) {
      throw Error(std::string("corrupt generator checkpoint: ") + e.what(), resume);
    }
  }
  for (int epoch = first_epoch; epoch <= s.epochs; ++epoch) {
    m.net->train();
    std::shuffle(idx.begin(), idx.end(), rng);
    double sum = 0;
    int batches = 0;
    for (std::size_t b = 0; b < idx.size(); b += static_cast<std::size_t>(s.batch)) {
      const std::vector<int> pick(idx.begin() + static_cast<std::ptrdiff_t>(b),
                                  idx.begin() + static_cast<std::ptrdiff_t>(std::min(idx.size(), b + static_cast<std::size_t>(s.batch))));
      opt.zero_grad();
      torch::Tensor loss = batch_loss(m.net, batch_tensor(tw, pick, len, F), s);
      loss.backward();
      if (s.clip_grad > 0) torch::nn::utils::clip_grad_norm_(m.net->parameters(), s.clip_grad);
      opt.step();
      if (s.ema > 0) {
        torch::NoGradGuard ng;
        auto params = m.net->parameters();
        // Warm-up: early steps weigh more (decay (1 + t) / (10 + t) until it
        // reaches s.ema), so the average does not stay near the initial
        // weights when the best epoch comes early.
        ++average_steps;
        const double decay = std::min(s.ema, (1.0 + static_cast<double>(average_steps)) / (10.0 + static_cast<double>(average_steps)));
        for (std::size_t i = 0; i < params.size(); ++i) average[i].mul_(decay).add_(params[i].detach(), 1.0 - decay);
      }
      sum += loss.item<double>();
      ++batches;
    }
    EpochReport er;
    er.epoch = epoch;
    er.train_loss = sum / std::max(1, batches);
    std::vector<torch::Tensor> raw;  // the optimiser's weights while the average is validated
    if (s.ema > 0) {
      torch::NoGradGuard ng;
      auto params = m.net->parameters();
      for (std::size_t i = 0; i < params.size(); ++i) {
        raw.push_back(params[i].detach().clone());
        params[i].copy_(average[i]);
      }
    }
    {
      torch::NoGradGuard ng;
      m.net->eval();
      double vs = 0;
      int vb = 0;
      std::vector<int> all(vw.starts.size());
      std::iota(all.begin(), all.end(), 0);
      for (std::size_t b = 0; b < all.size(); b += 256) {
        const std::vector<int> pick(all.begin() + static_cast<std::ptrdiff_t>(b),
                                    all.begin() + static_cast<std::ptrdiff_t>(std::min(all.size(), b + 256)));
        vs += batch_loss(m.net, batch_tensor(vw, pick, len, F), s).item<double>();
        ++vb;
      }
      er.val_loss = vb ? vs / vb : er.train_loss;
    }
    er.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rep.epochs.push_back(er);
    if (er.val_loss < best_loss) {
      best_loss = er.val_loss;
      rep.best_epoch = epoch;
      best.clear();
      for (const auto& p : m.net->parameters()) best.push_back(p.detach().clone());
    }
    if (!raw.empty()) {
      torch::NoGradGuard ng;
      auto params = m.net->parameters();
      for (std::size_t i = 0; i < params.size(); ++i) params[i].copy_(raw[i]);
    }
    if (!s.checkpoint.empty()) {
      nlohmann::json j;
      j["style"] = style;
      j["windows"] = static_cast<int>(tw.starts.size());
      j["epoch"] = epoch;
      j["best_loss"] = best_loss;
      j["best_epoch"] = rep.best_epoch;
      nlohmann::json eps = nlohmann::json::array();
      for (const auto& e : rep.epochs) eps.push_back({e.epoch, e.train_loss, e.val_loss, e.seconds});
      j["epochs"] = eps;
      j["model"] = nlohmann::json::binary(as_bytes(module_bytes(m.net)));
      j["optimizer"] = nlohmann::json::binary(as_bytes(optimizer_bytes(opt)));
      std::ostringstream rs;
      rs << rng;
      j["rng"] = rs.str();
      const torch::Tensor st = at::detail::getDefaultCPUGenerator().get_state();
      j["torch_rng"] = nlohmann::json::binary(std::vector<std::uint8_t>(st.data_ptr<std::uint8_t>(), st.data_ptr<std::uint8_t>() + st.numel()));
      j["order"] = idx;
      j["best"] = tensors_json(best);
      j["ema"] = s.ema;
      if (s.ema > 0) {
        j["average"] = tensors_json(average);
        j["average_steps"] = average_steps;
      }
      const auto cbor = nlohmann::json::to_cbor(j);
      write_container(s.checkpoint, kCheckpoint, std::string(cbor.begin(), cbor.end()));
    }
    if (progress) progress(er, s.epochs);
    if (s.max_minutes > 0 && er.seconds > s.max_minutes * 60) {
      rep.stopped_by_budget = true;
      break;
    }
  }
  {
    torch::NoGradGuard ng;
    auto params = m.net->parameters();
    for (std::size_t i = 0; i < params.size(); ++i) params[i].copy_(best[i]);
  }
  m.freeze();
  if (report) {
    rep.val_clips = report->val_clips;
    *report = rep;
  }
  return model;
}

namespace {

// `steps` next frames (normalised, kept inside the training range [0, 1]
// widened by `margin` on both sides and, with `widen_to_context`, to the
// context's own values: a new performer's pose may sit outside the training
// range, and clamping it into the range would pull it away from where the
// seed is) after a normalised context of T x F, predictions fed back in.
// The libtorch reference.
std::vector<float> rollout_libtorch(const Model::Impl& m, const float* context, int T, int steps, float margin,
                                    bool widen_to_context) {
  const int F = static_cast<int>(m.names.size());
  torch::NoGradGuard ng;
  torch::Tensor x = torch::from_blob(const_cast<float*>(context), {1, T, F}, torch::kFloat).clone();
  torch::Tensor mean = m.settings.relative_to_seed_mean ? x.mean(1, true) : torch::zeros({1, 1, F});
  std::vector<float> out(static_cast<std::size_t>(steps) * static_cast<std::size_t>(F));
  torch::Tensor lo, hi;
  if (widen_to_context) {
    lo = std::get<0>(x.min(1)).clamp_max(-margin);
    hi = std::get<0>(x.max(1)).clamp_min(1.0 + margin);
  }
  auto [y, h] = m.net->forward(x - mean, torch::Tensor());
  for (int k = 0; k < steps; ++k) {
    // Back to absolute normalised values, kept inside the allowed range.
    torch::Tensor abs = y + mean.squeeze(1);
    if (widen_to_context) abs = torch::max(torch::min(abs, hi), lo);
    else if (std::isfinite(margin)) abs = abs.clamp(-margin, 1.0 + margin);
    abs = abs.contiguous();
    std::copy(abs.data_ptr<float>(), abs.data_ptr<float>() + F, out.begin() + static_cast<std::ptrdiff_t>(k) * F);
    if (k + 1 == steps) break;
    auto next = m.net->forward((abs - mean.squeeze(1)).unsqueeze(1), h);
    y = next.first;
    h = next.second;
  }
  return out;
}

// The same on the hand-written batch-1 step: every buffer is sized before the
// loop over frames, which allocates nothing.
std::vector<float> rollout_fast(const Model::Impl& m, const float* context, int T, int steps, float margin,
                                bool widen_to_context) {
  const FastNet& net = m.fast;
  const std::size_t F = m.names.size();
  const auto row = [&](int t) { return context + static_cast<std::size_t>(t) * F; };
  std::vector<float> mean(F, 0.0f), lo(F), hi(F), in(F), y(F);
  if (m.settings.relative_to_seed_mean)
    for (std::size_t c = 0; c < F; ++c) {
      double sum = 0;
      for (int t = 0; t < T; ++t) sum += row(t)[c];
      mean[c] = static_cast<float>(sum / T);
    }
  const float low = -margin, high = static_cast<float>(1.0 + margin);
  if (widen_to_context)
    for (std::size_t c = 0; c < F; ++c) {
      float a = row(0)[c], b = a;
      for (int t = 1; t < T; ++t) a = std::min(a, row(t)[c]), b = std::max(b, row(t)[c]);
      lo[c] = std::min(a, low);
      hi[c] = std::max(b, high);
    }
  const bool clamp = !widen_to_context && std::isfinite(margin);
  FastNet::State st = net.make_state();
  for (int t = 0; t < T; ++t) {
    for (std::size_t c = 0; c < F; ++c) in[c] = row(t)[c] - mean[c];
    net.step(in.data(), st, t + 1 == T ? y.data() : nullptr);
  }
  std::vector<float> out(static_cast<std::size_t>(steps) * F);
  for (int k = 0; k < steps; ++k) {
    // Back to absolute normalised values, kept inside the allowed range.
    float* abs = out.data() + static_cast<std::size_t>(k) * F;
    for (std::size_t c = 0; c < F; ++c) {
      float v = y[c] + mean[c];
      if (widen_to_context) v = std::max(std::min(v, hi[c]), lo[c]);
      else if (clamp) v = std::min(std::max(v, low), high);
      abs[c] = v;
    }
    if (k + 1 == steps) break;
    for (std::size_t c = 0; c < F; ++c) in[c] = abs[c] - mean[c];
    net.step(in.data(), st, y.data());
  }
  return out;
}

// `steps` next frames on the model's inference path (see rollout_libtorch).
std::vector<float> rollout(const Model::Impl& m, const float* context, int T, int steps, float margin = 0.0f,
                           bool widen_to_context = false) {
  if (m.inference == Inference::libtorch || m.fast.empty()) return rollout_libtorch(m, context, T, steps, margin, widen_to_context);
  return rollout_fast(m, context, T, steps, margin, widen_to_context);
}

}  // namespace

Clip Model::generate(const Clip& seed, int frames) const {
  const Impl& m = *impl_;
  const Settings& s = m.settings;
  if (frames < 1) throw Error("number of frames to generate must be positive");
  if (seed.frames() < 1) throw Error("the seed clip has no frames");
  if (std::abs(seed.fps() - m.fps) > 1e-6)
    throw Error("the seed clip runs at " + std::to_string(seed.fps()) + " fps, the model at " + std::to_string(m.fps) +
                " fps; resample it with `motiongen convert --fps`");
  const int step = s.rate_step;
  // Context: model-rate frames ending at the seed's last frame.
  const int last = seed.frames() - 1;
  const int T = std::min(s.model_window(), last / step + 1);
  const bool heading = s.root == RootFrame::heading;
  if (!seed.has_full_layout()) throw Error("the seed clip needs its skeleton's full channel layout");
  // The heading's running mean needs the seed's past: heading features are
  // made over the last 10 time constants of it (the first frame's weight is
  // then e^-10), at least the T frames that feed the model; a long seed or a
  // style sequence does not recompute its whole history at every call.
  const int history = heading ? std::max(T, static_cast<int>(std::ceil(10.0 * s.heading_seconds * m.fps / step))) : T;
  Clip ctx = subsample(seed, step, last - (std::min(history, last / step + 1) - 1) * step);
  std::vector<double> mean_before;
  double mean_after = 0;
  Clip feats = features_of(ctx, s.root, s.heading_seconds, &mean_before, &mean_after);
  if (feats.channel_names() != m.names) throw Error("the seed clip's channels do not match the model's features");
  m.norm.apply(feats);
  const int F = feats.channels();
  const int first = feats.frames() - T;
  const int steps = (frames + step - 1) / step;
  std::vector<float> out(feats.row(first + T - 1), feats.row(first + T - 1) + F);
  const std::vector<float> pred = rollout(m, feats.row(first), T, steps, 0.0f, true);
  out.insert(out.end(), pred.begin(), pred.end());
  Clip gen(seed.skeleton(), m.names, seed.fps() / step, std::move(out), seed.angle_unit());
  m.norm.invert(gen);
  const int vx = gen.find_channel(heading ? "root.heading_vx" : "root.vx");
  const int vz = gen.find_channel(heading ? "root.heading_vz" : "root.vz"), hy = gen.find_channel("root.height");
  const int offset = heading ? gen.find_channel("root.heading_offset") : -1;
  const double unit = seed.angle_unit() == AngleUnit::degrees ? 1.0 : rad2deg(1.0);  // to degrees
  if (heading) {
    // At the model's rate, as in training: the heading from its running mean
    // and offset, the velocity back to world axes. Row 0 is the seed's last
    // model frame. (The channels then hold the heading and world velocity.)
    const double alpha = heading_alpha(gen.fps(), s.heading_seconds);
    double mean = mean_before.back();
    for (int k = 0; k < gen.frames(); ++k) {
      if (k == 1) mean = mean_after;
      const double o = gen.at(k, offset) * unit;
      const double c = std::cos(deg2rad(mean)), sn = std::sin(deg2rad(mean));
      const double hx = gen.at(k, vx), hz = gen.at(k, vz);
      gen.at(k, offset) = static_cast<float>((mean + o) / unit);
      gen.at(k, vx) = static_cast<float>(c * hx + sn * hz);
      gen.at(k, vz) = static_cast<float>(-sn * hx + c * hz);
      if (k >= 1) mean += alpha * o;
    }
  }
  if (step > 1) gen = resample(gen, seed.fps());
  // Features back to the seed's channels: rotations by name, the root
  // integrated from the seed's last position (velocities per model frame).
  Clip result = Clip::zeros(seed.skeleton(), seed.fps(), frames);
  const int tx = seed.find_channel("root.tx"), ty = seed.find_channel("root.ty"), tz = seed.find_channel("root.tz");
  std::vector<int> map(static_cast<std::size_t>(result.channels()), -1);
  for (int c = 0; c < result.channels(); ++c) map[static_cast<std::size_t>(c)] = gen.find_channel(result.channel_names()[static_cast<std::size_t>(c)]);
  double px = seed.at(last, tx), pz = seed.at(last, tz);
  // Heading: the root's angles composed from heading, pitch and roll, the
  // Euler solution nearest the previous frame's.
  std::optional<features::RootHeading> split;
  int pitch = -1, roll = -1;
  std::vector<float> previous(seed.row(last), seed.row(last) + seed.channels());
  if (heading) {
    split.emplace(*seed.skeleton());
    pitch = gen.find_channel("root.pitch");
    roll = gen.find_channel("root.roll");
  }
  for (int f = 0; f < frames; ++f) {
    const int g = std::min(gen.frames() - 1, f + 1);
    float* row = result.row(f);
    if (heading) std::copy(previous.begin(), previous.end(), row);  // the root's angles continue the previous frame's
    for (int c = 0; c < result.channels(); ++c)
      if (map[static_cast<std::size_t>(c)] >= 0) row[c] = gen.at(g, map[static_cast<std::size_t>(c)]);
    if (heading) split->compose({gen.at(g, offset) * unit, gen.at(g, pitch) * unit, gen.at(g, roll) * unit}, row, seed.angle_unit());
    px += gen.at(g, vx) / step;
    pz += gen.at(g, vz) / step;
    row[tx] = static_cast<float>(px);
    row[tz] = static_cast<float>(pz);
    row[ty] = gen.at(g, hy);
    previous.assign(row, row + result.channels());
  }
  // Whole-turn shifts so each rotation continues the seed's last value.
  const double turn = full_turn(seed);
  for (int c = 0; c < result.channels(); ++c) {
    if (!is_rotation_channel(result.channel_names()[static_cast<std::size_t>(c)])) continue;
    const double k = std::round((seed.at(last, c) - result.at(0, c)) / turn);
    if (k == 0) continue;
    for (int f = 0; f < frames; ++f) result.at(f, c) += static_cast<float>(k * turn);
  }
  return result;
}

std::vector<float> Model::predict_series(const float* window, int frames, int steps, float clamp_margin) const {
  const Impl& m = *impl_;
  if (frames < 1 || steps < 1) throw Error("predict_series needs at least one context frame and one step");
  const int F = static_cast<int>(m.names.size());
  const int T = std::min(m.settings.model_window(), frames);
  const float* first = window + static_cast<std::ptrdiff_t>(frames - T) * F;
  Clip ctx(nullptr, m.names, m.fps / m.settings.rate_step, std::vector<float>(first, first + static_cast<std::ptrdiff_t>(T) * F));
  m.norm.apply(ctx);
  Clip pred(nullptr, m.names, ctx.fps(), rollout(m, ctx.data().data(), T, steps, clamp_margin));
  m.norm.invert(pred);
  return pred.data();
}

void Model::save(const std::string& path) const {
  const Impl& m = *impl_;
  const Settings& s = m.settings;
  nlohmann::json j;
  j["settings"] = {{"arch", arch_name(s.arch)}, {"layers", s.layers}, {"hidden", s.hidden}, {"dropout", s.dropout},
                   {"window", s.window}, {"rate_step", s.rate_step}, {"rollout", s.rollout},
                   {"relative_to_seed_mean", s.relative_to_seed_mean}, {"relu_output", s.relu_output},
                   {"clip_grad", s.clip_grad}, {"epochs", s.epochs}, {"batch", s.batch}, {"lr", s.lr},
                   {"weight_decay", s.weight_decay}, {"seed", s.seed}, {"window_stride", s.window_stride},
                   {"uniform_scale", s.uniform_scale}, {"zero_init_output", s.zero_init_output},
                   {"root", root_frame_name(s.root)}, {"tempo", s.tempo}, {"mirror", s.mirror},
                   {"heading_seconds", s.heading_seconds}, {"ema", s.ema}};
  j["style"] = m.style;
  j["fps"] = m.fps;
  j["features"] = m.names;
  j["norm_min"] = m.norm.min;
  j["norm_max"] = m.norm.max;
  if (!m.reference_names.empty())
    j["reference_ranges"] = {{"names", m.reference_names}, {"min", m.reference_min}, {"max", m.reference_max}};
  nlohmann::json params = nlohmann::json::array();
  for (const auto& p : m.net->named_parameters()) {
    const torch::Tensor t = p.value().detach().contiguous();
    params.push_back({{"name", p.key()},
                      {"shape", t.sizes().vec()},
                      {"data", std::vector<float>(t.data_ptr<float>(), t.data_ptr<float>() + t.numel())}});
  }
  j["parameters"] = params;
  const auto cbor = nlohmann::json::to_cbor(j);
  write_container(path, kKind, std::string(cbor.begin(), cbor.end()));
}

Model Model::load(const std::string& path) {
  const std::string payload = read_container(path, kKind);
  Model model;
  Impl& m = *model.impl();
  try {
    const nlohmann::json j = nlohmann::json::from_cbor(payload);
    const auto& js = j.at("settings");
    Settings& s = m.settings;
    s.arch = arch_from_name(js.at("arch").get<std::string>());
    s.layers = js.at("layers").get<int>();
    s.hidden = js.at("hidden").get<int>();
    s.dropout = js.at("dropout").get<double>();
    s.window = js.at("window").get<int>();
    s.rate_step = js.at("rate_step").get<int>();
    s.rollout = js.at("rollout").get<int>();
    s.relative_to_seed_mean = js.at("relative_to_seed_mean").get<bool>();
    s.relu_output = js.at("relu_output").get<bool>();
    s.clip_grad = js.at("clip_grad").get<double>();
    s.epochs = js.at("epochs").get<int>();
    s.batch = js.at("batch").get<int>();
    s.lr = js.at("lr").get<double>();
    s.weight_decay = js.at("weight_decay").get<double>();
    s.seed = js.at("seed").get<unsigned>();
    s.window_stride = js.at("window_stride").get<int>();
    s.uniform_scale = js.value("uniform_scale", false);  // absent in older files
    s.zero_init_output = js.value("zero_init_output", false);
    s.root = root_frame_from_name(js.value("root", std::string("world")));
    s.tempo = js.value("tempo", std::vector<double>{1.0});
    s.mirror = js.value("mirror", false);
    s.heading_seconds = js.value("heading_seconds", 1.0);
    s.ema = js.value("ema", 0.0);
    s.validate();
    m.style = j.at("style").get<std::string>();
    m.fps = j.at("fps").get<double>();
    m.names = j.at("features").get<std::vector<std::string>>();
    m.norm.min = j.at("norm_min").get<std::vector<float>>();
    m.norm.max = j.at("norm_max").get<std::vector<float>>();
    if (m.norm.min.size() != m.names.size() || m.norm.max.size() != m.names.size())
      throw Error("generator model's normalisation does not match its features", path);
    if (j.contains("reference_ranges")) {
      const auto& r = j.at("reference_ranges");
      m.reference_names = r.at("names").get<std::vector<std::string>>();
      m.reference_min = r.at("min").get<std::vector<float>>();
      m.reference_max = r.at("max").get<std::vector<float>>();
      if (m.reference_min.size() != m.reference_names.size() || m.reference_max.size() != m.reference_names.size())
        throw Error("generator model's reference ranges do not match their names", path);
    }
    m.net = Net(static_cast<int>(m.names.size()), s);
    auto named = m.net->named_parameters();
    const auto& params = j.at("parameters");
    if (params.size() != named.size()) throw Error("generator model has " + std::to_string(params.size()) + " tensors, expected " +
                                                   std::to_string(named.size()), path);
    torch::NoGradGuard ng;
    for (const auto& p : params) {
      const std::string name = p.at("name").get<std::string>();
      torch::Tensor* t = named.find(name);
      if (!t) throw Error("generator model has an unknown tensor '" + name + "'", path);
      const auto data = p.at("data").get<std::vector<float>>();
      if (static_cast<long>(data.size()) != t->numel()) throw Error("generator model tensor '" + name + "' has the wrong size", path);
      t->copy_(torch::from_blob(const_cast<float*>(data.data()), t->sizes(), torch::kFloat));
    }
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("corrupt generator model: ") + e.what(), path);
  }
  m.freeze();
  return model;
}

std::vector<float> Model::next_frame(const std::vector<float>& window, int frames) const {
  const int F = static_cast<int>(impl_->names.size());
  if (static_cast<int>(window.size()) != frames * F) throw Error("next_frame: input size does not match the features");
  if (impl_->inference == Inference::fast && !impl_->fast.empty()) {
    const FastNet& net = impl_->fast;
    FastNet::State st = net.make_state();
    std::vector<float> y(static_cast<std::size_t>(F));
    for (int t = 0; t < frames; ++t)
      net.step(window.data() + static_cast<std::ptrdiff_t>(t) * F, st, t + 1 == frames ? y.data() : nullptr);
    return y;
  }
  torch::NoGradGuard ng;
  torch::Tensor x = torch::from_blob(const_cast<float*>(window.data()), {1, frames, F}, torch::kFloat).clone();
  const torch::Tensor y = impl_->net->forward(x, torch::Tensor()).first.contiguous();
  return std::vector<float>(y.data_ptr<float>(), y.data_ptr<float>() + F);
}

Model Model::from_parameters(const Settings& settings, const std::vector<std::string>& feature_names,
                             const std::vector<std::pair<std::string, std::vector<float>>>& tensors) {
  settings.validate();
  Model model;
  Impl& m = *model.impl();
  m.settings = settings;
  m.names = feature_names;
  m.norm.min.assign(feature_names.size(), 0.0f);
  m.norm.max.assign(feature_names.size(), 1.0f);
  m.net = Net(static_cast<int>(feature_names.size()), settings);
  auto named = m.net->named_parameters();
  torch::NoGradGuard ng;
  for (const auto& [name, data] : tensors) {
    torch::Tensor* t = named.find(name);
    if (!t) throw Error("unknown tensor '" + name + "'");
    if (static_cast<long>(data.size()) != t->numel()) throw Error("tensor '" + name + "' has the wrong size");
    t->copy_(torch::from_blob(const_cast<float*>(data.data()), t->sizes(), torch::kFloat));
  }
  m.freeze();
  return model;
}

double time_training_step(const Settings& settings, int features, int batch, int frames, int reps) {
  torch::manual_seed(1);
  torch::set_num_threads(settings.threads);
  keep_training_buffers();
  Net net(features, settings);
  net->train();
  torch::optim::Adam opt(net->parameters(), torch::optim::AdamOptions(settings.lr).weight_decay(settings.weight_decay));
  const torch::Tensor x = torch::rand({batch, frames, features});
  const torch::Tensor y = torch::rand({batch, features});
  double best = 1e30;
  for (int r = 0; r < reps + 1; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    opt.zero_grad();
    torch::Tensor loss = torch::mse_loss(net->forward(x, torch::Tensor()).first, y);
    loss.backward();
    opt.step();
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (r > 0) best = std::min(best, t);  // the first step warms up
  }
  return best;
}

double generation_frames_per_second(const Settings& settings, int features, int frames, Inference inference) {
  torch::manual_seed(1);
  torch::set_num_threads(settings.threads);
  Net net(features, settings);
  net->eval();
  if (inference == Inference::fast) {
    const FastNet fast = fast_net(net, settings);
    FastNet::State st = fast.make_state();
    std::vector<float> x(static_cast<std::size_t>(features)), y(x.size());
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (float& v : x) v = u(rng);
    fast.step(x.data(), st, y.data());
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < frames; ++k) {
      std::swap(x, y);  // the output fed back in (swapping the buffers allocates nothing)
      fast.step(x.data(), st, y.data());
    }
    return frames / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  torch::NoGradGuard ng;
  torch::Tensor x = torch::rand({1, 1, features});
  auto [y, h] = net->forward(x, torch::Tensor());
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < frames; ++k) {
    auto next = net->forward(y.unsqueeze(1), h);
    y = next.first;
    h = next.second;
  }
  return frames / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace motiongen::generator
