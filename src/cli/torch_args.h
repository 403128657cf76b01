// Arguments of the commands that need libtorch. The motiongen executable
// parses them (so --help never loads torch) and hands them as JSON to the
// torch module (libmotiongen_torch_commands.so), loaded only when one runs.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace motiongen::cli {

struct TrainArgs {
  std::string manifest, style, out, root, subjects, exclude, trials, arch = "residual", resume;
  int layers = 2, hidden = 240, window = 0, epochs = 30, batch = 32, threads = 2;
  double dropout = 0.5, lr = 1e-3, weight_decay = 1e-5, max_minutes = 0;
  unsigned seed = 1;
  // The residual recipe's ingredients, each switchable (0 / -1: the arch's default).
  int rollout = 0, rate_step = 0, relative_mean = -1;
  double clip_grad = -1;
  std::string root_frame;  // "" : the arch's default
  std::string tempo;       // "0.8,1,1.25"; "" : the default
  int mirror = -1;         // 0 / 1; -1: the default
  double heading_seconds = 0;  // 0: the default
  double ema = -1;             // -1: the default
};

struct GenerateArgs {
  std::string model, seed, asf, out, bank, styles;
  int seed_frames = 0, frames = 0;
};

struct RepairArgs {
  std::string model, in, out, asf, missing, frames, method = "model";
};

struct GenEvalArgs {
  std::string model, manifest, style, trials, database, horizons = "100,200,400";
  int seed_frames = 240;
  bool json = false;
};

// `motiongen eval benchmark cmu-mocap`: train (or load) a generator on the
// train split, score the test split next to zero-velocity.
struct CmuBenchmarkArgs {
  std::string data, arch = "residual", out, model, norm = "uniform";
  unsigned seed = 1;
  int threads = 1, layers = 1, hidden = 256, epochs = 200, batch = 32, window_stride = 2, max_train_files = 0;
  double dropout = 0.1, lr = 1e-3, max_minutes = 12, clip_grad = 1.0;
  bool json = false, no_model = false, log = false, zero_init = true, velocity_inputs = true, no_clamp = false;
  double clamp_margin = 0.25;
};

// `motiongen run`: recognise, then continue in the recognised style.
struct RunArgs {
  std::string clip, asf, discriminator, bank, out, style, rule = "calibrated";
  int frames = 0;
  bool json = false;
};

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(RunArgs, clip, asf, discriminator, bank, out, style, rule, frames, json)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(TrainArgs, manifest, style, out, root, subjects, exclude, trials, arch, resume, layers,
                                   hidden, window, epochs, batch, threads, dropout, lr, weight_decay, max_minutes, seed,
                                   rollout, rate_step, relative_mean, clip_grad, root_frame, tempo, mirror, heading_seconds, ema)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(GenerateArgs, model, seed, asf, out, bank, styles, seed_frames, frames)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(RepairArgs, model, in, out, asf, missing, frames, method)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(CmuBenchmarkArgs, data, arch, out, model, seed, threads, layers, hidden, epochs, batch,
                                   window_stride, max_train_files, dropout, lr, max_minutes, clip_grad, json, no_model, log, norm, zero_init, velocity_inputs, no_clamp,
                                   clamp_margin)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(GenEvalArgs, model, manifest, style, trials, database, horizons, seed_frames, json)

// Runs a torch command ("generator_train", "generate", "repair",
// "eval_generator", "benchmark_cmu_mocap", "run") in the torch module; returns the exit status.
int run_torch_command(const std::string& name, const nlohmann::json& args);

}  // namespace motiongen::cli
