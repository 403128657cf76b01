// Settings: validation, the names of their choices and the named recipes
// (presets).
#include "motiongen/generator/generator.h"
#include "motiongen/mocap/error.h"

namespace motiongen::generator {

std::string arch_name(Arch a) { return a == Arch::paper ? "paper" : a == Arch::residual ? "residual" : "dct"; }
Arch arch_from_name(const std::string& s) {
  if (s == "paper") return Arch::paper;
  if (s == "residual") return Arch::residual;
  if (s == "dct") return Arch::dct;
  throw Error("unknown architecture '" + s + "' (paper, residual or dct)");
}

std::string root_frame_name(RootFrame r) { return r == RootFrame::world ? "world" : "heading"; }
RootFrame root_frame_from_name(const std::string& s) {
  if (s == "world") return RootFrame::world;
  if (s == "heading") return RootFrame::heading;
  throw Error("unknown root frame '" + s + "' (world or heading)");
}

std::string loss_name(Loss l) { return l == Loss::mse ? "mse" : "l2"; }
Loss loss_from_name(const std::string& s) {
  if (s == "mse") return Loss::mse;
  if (s == "l2") return Loss::frame_l2;
  throw Error("unknown loss '" + s + "' (mse or l2)");
}

std::string preset_name(Preset p) { return p == Preset::paper ? "paper" : p == Preset::residual ? "residual" : "dct"; }
Preset preset_from_name(const std::string& s) {
  if (s == "paper") return Preset::paper;
  if (s == "residual") return Preset::residual;
  if (s == "dct") return Preset::dct;
  throw Error("unknown preset '" + s + "' (paper, residual or dct)");
}

void Settings::validate() const {
  if (layers < 1 || hidden < 1) throw Error("layers and hidden units must be positive");
  if (arch == Arch::dct) {
    if (layers > kMaxBlocks) throw Error("at most " + std::to_string(kMaxBlocks) + " DCT blocks");
    if (window > kMaxWindow || model_window() + std::max(rollout, kMaxAutoRollout) > kMaxDctFrames)
      throw Error("the DCT predictor's window plus horizon must be at most " + std::to_string(kMaxDctFrames) +
                  " model frames");
  } else if (layers > kMaxLayers || hidden > kMaxHidden || window > kMaxWindow)
    throw Error("at most " + std::to_string(kMaxLayers) + " layers, " + std::to_string(kMaxHidden) +
                " hidden units and a window of " + std::to_string(kMaxWindow) + " frames");
  if (!(dropout >= 0 && dropout < 1)) throw Error("dropout must be in [0, 1)");
  if (window < 1 || rate_step < 1 || (rollout < 1 && rollout != kAutoRollout))
    throw Error("window, rate step and rollout must be positive");
  if (epochs < 1 || batch < 1) throw Error("epochs and batch must be positive");
  if (!(lr > 0) || weight_decay < 0) throw Error("learning rate must be positive and weight decay >= 0");
  if (threads < 1) throw Error("threads must be >= 1");
  if (window_stride < 1) throw Error("window stride must be >= 1");
  if (!(heading_seconds > 0 && heading_seconds <= 60)) throw Error("heading time constant must be in (0, 60] seconds");
  if (!(ema >= 0 && ema < 1)) throw Error("weight-average decay must be in [0, 1)");
  if (!(velocity_loss >= 0 && velocity_loss <= 1e6)) throw Error("velocity loss weight must be in [0, 1e6]");
  if (!(short_context >= 0 && short_context <= 1)) throw Error("short-context probability must be in [0, 1]");
  // (the GRU kinds run a short seed as it is, unpadded)
  if (arch != Arch::dct && (dct_absolute || short_context > 0))
    throw Error("absolute DCT inputs and short-context training are for the DCT predictor (arch dct) only");
  if (tempo.empty()) throw Error("at least one training tempo is needed (1 = as recorded)");
  if (tempo.size() > static_cast<std::size_t>(kMaxTempos))
    throw Error("at most " + std::to_string(kMaxTempos) + " training tempos");
  for (double t : tempo)
    if (!(t >= 0.25 && t <= 4)) throw Error("training tempo must be in [0.25, 4]");
  for (std::size_t i = 0; i < tempo.size(); ++i)
    for (std::size_t k = i + 1; k < tempo.size(); ++k)
      if (tempo[i] == tempo[k]) throw Error("training tempo " + std::to_string(tempo[i]) + " given twice");
  distributed.validate();
}

void Distributed::validate() const {
  if (world_size < 1 || world_size > 4096) throw Error("world size must be in [1, 4096]");
  if (rank < 0 || rank >= world_size)
    throw Error("rank " + std::to_string(rank) + " is not in [0, " + std::to_string(world_size - 1) + "]");
  if (world_size == 1) return;
  if (rendezvous.rfind("tcp://", 0) != 0 && rendezvous.rfind("file://", 0) != 0)
    throw Error("rendezvous must be tcp://HOST:PORT or file://PATH, not '" + rendezvous + "'");
  if (rendezvous.rfind("file://", 0) == 0 && rendezvous.size() == 7) throw Error("file:// rendezvous without a path");
  if (!(timeout_seconds > 0 && timeout_seconds <= 86400)) throw Error("timeout must be in (0, 86400] seconds");
  if (bucket_mib < 1 || bucket_mib > 4096) throw Error("all-reduce bucket must be in [1, 4096] MiB");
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

Settings Settings::dct() {
  Settings s;
  s.arch = Arch::dct;
  s.layers = 8;
  s.dropout = 0;
  s.zero_init_output = true;  // the untrained predictor is zero-velocity
  return s;
}

Settings Settings::preset(Preset p) { return p == Preset::paper ? paper() : p == Preset::dct ? dct() : Settings{}; }

}  // namespace motiongen::generator
