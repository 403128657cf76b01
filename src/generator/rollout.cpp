// Generation: the feedback rollout on either inference path, and what the
// Model API builds on it (generate, predict_series, next_frame).
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "generator/features.h"
#include "generator/model_impl.h"
#include "motiongen/mocap/convert.h"
#include "motiongen/mocap/error.h"

namespace motiongen::generator {

namespace {

// `steps` next frames (normalised, kept inside the training range [0, 1]
// widened by `margin` on both sides and, with `widen_to_context`, to the
// context's own values: a new performer's pose may sit outside the training
// range, and clamping it into the range would pull it away from where the
// seed is) after a normalised context of context_frames x features, predictions fed back in.
// The libtorch reference.
std::vector<float> rollout_libtorch(const Model::Impl& m, const float* context, int context_frames, int steps,
                                    float margin, bool widen_to_context) {
  const int feature_count = static_cast<int>(m.names.size());
  torch::NoGradGuard ng;
  torch::Tensor x =
      torch::from_blob(const_cast<float*>(context), {1, context_frames, feature_count}, torch::kFloat).clone();
  torch::Tensor mean = m.settings.relative_to_seed_mean ? x.mean(1, true) : torch::zeros({1, 1, feature_count});
  std::vector<float> out(static_cast<std::size_t>(steps) * static_cast<std::size_t>(feature_count));
  torch::Tensor lo, hi;
  if (widen_to_context) {
    lo = std::get<0>(x.min(1)).clamp_max(-margin);
    hi = std::get<0>(x.max(1)).clamp_min(1.0 + margin);
  }
  auto [y, h] = m.net->forward(x - mean, torch::Tensor());
  for (int k = 0; k < steps; ++k) {
    // Back to absolute normalised values, kept inside the allowed range.
    torch::Tensor abs = y + mean.squeeze(1);
    if (widen_to_context)
      abs = torch::max(torch::min(abs, hi), lo);
    else if (std::isfinite(margin))
      abs = abs.clamp(-margin, 1.0 + margin);
    abs = abs.contiguous();
    std::copy(abs.data_ptr<float>(), abs.data_ptr<float>() + feature_count,
              out.begin() + static_cast<std::ptrdiff_t>(k) * feature_count);
    if (k + 1 == steps) break;
    auto next = m.net->forward((abs - mean.squeeze(1)).unsqueeze(1), h);
    y = next.first;
    h = next.second;
  }
  return out;
}

// The allowed range of each normalised feature (see rollout_libtorch): the
// training range [0, 1] widened by `margin`, and with `widen_to_context` to
// the context's own values; none for an infinite margin without widening.
struct Bounds {
  bool on = false;
  std::vector<float> lo, hi;
  Bounds(const float* context, int frames, std::size_t features, float margin, bool widen_to_context)
      : on(widen_to_context || std::isfinite(margin)), lo(features, -margin), hi(features, 1.0f + margin) {
    if (!widen_to_context) return;
    for (std::size_t c = 0; c < features; ++c)
      for (int t = 0; t < frames; ++t) {
        const float v = context[static_cast<std::size_t>(t) * features + c];
        lo[c] = std::min(lo[c], v);
        hi[c] = std::max(hi[c], v);
      }
  }
  void apply(float* row) const {
    if (!on) return;
    for (std::size_t c = 0; c < lo.size(); ++c) row[c] = std::max(std::min(row[c], hi[c]), lo[c]);
  }
};

// The same on the hand-written batch-1 step: every buffer is sized before the
// loop over frames, which allocates nothing.
std::vector<float> rollout_fast(const Model::Impl& m, const float* context, int context_frames, int steps, float margin,
                                bool widen_to_context) {
  const FastNet& net = m.fast;
  const std::size_t feature_count = m.names.size();
  const auto row = [&](int t) { return context + static_cast<std::size_t>(t) * feature_count; };
  std::vector<float> mean(feature_count, 0.0f), in(feature_count), y(feature_count);
  if (m.settings.relative_to_seed_mean)
    for (std::size_t c = 0; c < feature_count; ++c) {
      double sum = 0;
      for (int t = 0; t < context_frames; ++t) sum += row(t)[c];
      mean[c] = static_cast<float>(sum / context_frames);
    }
  const Bounds bounds(context, context_frames, feature_count, margin, widen_to_context);
  FastNet::State st = net.make_state();
  for (int t = 0; t < context_frames; ++t) {
    for (std::size_t c = 0; c < feature_count; ++c) in[c] = row(t)[c] - mean[c];
    net.step(in.data(), st, t + 1 == context_frames ? y.data() : nullptr);
  }
  std::vector<float> out(static_cast<std::size_t>(steps) * feature_count);
  for (int k = 0; k < steps; ++k) {
    // Back to absolute normalised values, kept inside the allowed range.
    float* abs = out.data() + static_cast<std::size_t>(k) * feature_count;
    for (std::size_t c = 0; c < feature_count; ++c) abs[c] = y[c] + mean[c];
    bounds.apply(abs);
    if (k + 1 == steps) break;
    for (std::size_t c = 0; c < feature_count; ++c) in[c] = abs[c] - mean[c];
    net.step(in.data(), st, y.data());
  }
  return out;
}

// Arch::dct: `steps` frames in blocks of the model's horizon, each predicted
// from the last `observed` frames of the context and the frames predicted so
// far (front-padded with the context's first frame while they are fewer),
// each frame kept inside the allowed range before it is fed back.
// `predict(window, block)` maps observed x F frames to horizon x F. Every
// buffer is sized before the loop.
template <typename PredictBlock>
std::vector<float> rollout_blocks(const Model::Impl& m, const float* context, int context_frames, int steps,
                                  float margin, bool widen_to_context, PredictBlock&& predict) {
  const std::size_t f = m.names.size();
  const int observed = m.settings.model_window(), horizon = m.settings.rollout;
  const int pad = std::max(0, observed - context_frames);
  const Bounds bounds(context, context_frames, f, margin, widen_to_context);
  // The padded context, then the predictions.
  std::vector<float> hist(static_cast<std::size_t>(pad + context_frames + steps + horizon) * f);
  for (int t = 0; t < pad; ++t) std::copy(context, context + f, hist.begin() + static_cast<std::ptrdiff_t>(t * f));
  std::copy(context, context + static_cast<std::size_t>(context_frames) * f,
            hist.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(pad) * f));
  std::vector<float> block(static_cast<std::size_t>(horizon) * f);
  int have = pad + context_frames;
  for (int done = 0; done < steps; done += horizon) {
    predict(hist.data() + static_cast<std::size_t>(have - observed) * f, block.data());
    for (int r = 0; r < horizon; ++r) {
      float* row = hist.data() + static_cast<std::size_t>(have + r) * f;
      std::copy(block.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(r) * f),
                block.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(r + 1) * f), row);
      bounds.apply(row);
    }
    have += horizon;
  }
  const auto first = hist.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(pad + context_frames) * f);
  return std::vector<float>(first, first + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(steps) * f));
}

// Arch::dct's block on the libtorch module (the reference).
std::vector<float> dct_block_libtorch(const Model::Impl& m, const float* window) {
  torch::NoGradGuard ng;
  const long f = static_cast<long>(m.names.size());
  const torch::Tensor x =
      torch::from_blob(const_cast<float*>(window), {1, m.settings.model_window(), f}, torch::kFloat);
  const torch::Tensor y = m.net->forward_block(x).contiguous();
  return std::vector<float>(y.data_ptr<float>(), y.data_ptr<float>() + y.numel());
}

// `steps` next frames on the model's inference path (see rollout_libtorch).
std::vector<float> rollout(const Model::Impl& m, const float* context, int context_frames, int steps,
                           float margin = 0.0f, bool widen_to_context = false) {
  if (m.settings.arch == Arch::dct) {
    if (m.inference == Inference::libtorch || m.fast_dct.empty())
      return rollout_blocks(m, context, context_frames, steps, margin, widen_to_context,
                            [&m](const float* window, float* block) {
                              const std::vector<float> y = dct_block_libtorch(m, window);
                              std::copy(y.begin(), y.end(), block);
                            });
    FastDct::State st = m.fast_dct.make_state();
    return rollout_blocks(m, context, context_frames, steps, margin, widen_to_context,
                          [&m, &st](const float* window, float* block) { m.fast_dct.predict(window, st, block); });
  }
  if (m.inference == Inference::libtorch || m.fast.empty())
    return rollout_libtorch(m, context, context_frames, steps, margin, widen_to_context);
  return rollout_fast(m, context, context_frames, steps, margin, widen_to_context);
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
  const int context_frames = std::min(s.model_window(), last / step + 1);
  const bool heading = s.root == RootFrame::heading;
  if (!seed.has_full_layout()) throw Error("the seed clip needs its skeleton's full channel layout");
  // The heading's running mean needs the seed's past: heading features are
  // made over the last 10 time constants of it (the first frame's weight is
  // then e^-10), at least the context_frames that feed the model; a long seed or a
  // style sequence does not recompute its whole history at every call.
  const int history =
      heading ? std::max(context_frames, static_cast<int>(std::ceil(10.0 * s.heading_seconds * m.fps / step)))
              : context_frames;
  Clip ctx = subsample(seed, step, last - (std::min(history, last / step + 1) - 1) * step);
  std::vector<double> mean_before;
  double mean_after = 0;
  Clip feats = features_of(ctx, s.root, s.heading_seconds, &mean_before, &mean_after);
  if (feats.channel_names() != m.names) throw Error("the seed clip's channels do not match the model's features");
  m.norm.apply(feats);
  const int feature_count = feats.channels();
  const int first = feats.frames() - context_frames;
  const int steps = (frames + step - 1) / step;
  std::vector<float> out(feats.row(first + context_frames - 1), feats.row(first + context_frames - 1) + feature_count);
  const std::vector<float> pred = rollout(m, feats.row(first), context_frames, steps, 0.0f, true);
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
  for (int c = 0; c < result.channels(); ++c)
    map[static_cast<std::size_t>(c)] = gen.find_channel(result.channel_names()[static_cast<std::size_t>(c)]);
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
    if (heading)
      split->compose({gen.at(g, offset) * unit, gen.at(g, pitch) * unit, gen.at(g, roll) * unit}, row,
                     seed.angle_unit());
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
  const int feature_count = static_cast<int>(m.names.size());
  const int context_frames = std::min(m.settings.model_window(), frames);
  const float* first = window + static_cast<std::ptrdiff_t>(frames - context_frames) * feature_count;
  Clip ctx(nullptr, m.names, m.fps / m.settings.rate_step,
           std::vector<float>(first, first + static_cast<std::ptrdiff_t>(context_frames) * feature_count));
  m.norm.apply(ctx);
  Clip pred(nullptr, m.names, ctx.fps(), rollout(m, ctx.data().data(), context_frames, steps, clamp_margin));
  m.norm.invert(pred);
  return pred.data();
}

std::vector<float> Model::next_frame(const std::vector<float>& window, int frames) const {
  const int feature_count = static_cast<int>(impl_->names.size());
  if (static_cast<int>(window.size()) != frames * feature_count)
    throw Error("next_frame: input size does not match the features");
  if (impl_->settings.arch == Arch::dct) {
    if (frames != impl_->settings.model_window())
      throw Error("next_frame: the DCT predictor takes exactly its window of " +
                  std::to_string(impl_->settings.model_window()) + " frames");
    if (impl_->inference == Inference::libtorch || impl_->fast_dct.empty())
      return dct_block_libtorch(*impl_, window.data());
    FastDct::State st = impl_->fast_dct.make_state();
    std::vector<float> y(static_cast<std::size_t>(impl_->settings.rollout) * static_cast<std::size_t>(feature_count));
    impl_->fast_dct.predict(window.data(), st, y.data());
    return y;
  }
  if (impl_->inference == Inference::fast && !impl_->fast.empty()) {
    const FastNet& net = impl_->fast;
    FastNet::State st = net.make_state();
    std::vector<float> y(static_cast<std::size_t>(feature_count));
    for (int t = 0; t < frames; ++t)
      net.step(window.data() + static_cast<std::ptrdiff_t>(t) * feature_count, st,
               t + 1 == frames ? y.data() : nullptr);
    return y;
  }
  torch::NoGradGuard ng;
  torch::Tensor x =
      torch::from_blob(const_cast<float*>(window.data()), {1, frames, feature_count}, torch::kFloat).clone();
  const torch::Tensor y = impl_->net->forward(x, torch::Tensor()).first.contiguous();
  return std::vector<float>(y.data_ptr<float>(), y.data_ptr<float>() + feature_count);
}

}  // namespace motiongen::generator
