// Arguments of the commands that need libtorch. The motiongen executable
// parses them (so --help never loads torch) and hands them as JSON to the
// torch module (libmotiongen_torch_commands.so), loaded only when one runs.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "cli/clip_args.h"
#include "cli/defaults.h"
#include "motiongen/eval/benchmark_model_settings.h"
#include "motiongen/eval/benchmark_selection_settings.h"
#include "motiongen/eval/generator_eval.h"
#include "motiongen/generator/generator.h"
#include "motiongen/pipeline/pipeline.h"

namespace motiongen::cli {

// Data-parallel training (generator::Distributed): one process per rank.
struct DistributedArgs {
  int world_size = 1, rank = 0;
  std::string rendezvous, interface;
  double timeout = generator::Distributed{}.timeout_seconds;
  generator::Distributed settings() const {
    generator::Distributed d;
    d.world_size = world_size;
    d.rank = rank;
    d.rendezvous = rendezvous;
    d.interface = interface;
    d.timeout_seconds = timeout;
    return d;
  }
};

// Defaults: the residual preset's (Settings{}); sentinels where the arch's
// preset decides.
struct TrainArgs {
  std::string manifest, style, out, root, subjects, exclude, trials, arch = "residual", resume;
  // layers, hidden 0 and dropout -1: the arch's preset value.
  int layers = 0, hidden = 0, window = 0, epochs = generator::Settings{}.epochs, batch = generator::Settings{}.batch,
      threads = generator::Settings{}.threads;
  double dropout = -1, lr = generator::Settings{}.lr, weight_decay = generator::Settings{}.weight_decay,
         max_minutes = generator::Settings{}.max_minutes;
  unsigned seed = generator::Settings{}.seed;
  // The residual recipe's ingredients, each switchable (0 / -1: the arch's default).
  int rollout = generator::Settings::kAutoRollout, rate_step = 0, relative_mean = -1;
  double clip_grad = -1;
  std::string root_frame;      // "" : the arch's default
  std::string tempo;           // "0.8,1,1.25"; "" : the default
  int mirror = -1;             // 0 / 1; -1: the default
  double heading_seconds = 0;  // 0: the default
  double ema = -1;             // -1: the default
  std::string loss;            // "" : the default
  double velocity_loss = -1;   // -1: the default
  std::string dct_input;       // "" : the default
  double short_context = -1;   // -1: the default
  double max_memory = 0;       // GB; 0: every clip held (no streaming)
  DistributedArgs distributed;
};

struct GenerateArgs {
  std::string model, seed, asf, out, bank, styles;
  int seed_frames = 0, frames = 0;
  bool json = false;
  ClipArgs input;  // rig and frame-rate options of the seed clip
};

struct RepairArgs {
  std::string model, in, out, asf, missing, frames, method = "model";
  ClipArgs input;  // rig and frame-rate options of the clip
};

struct GenEvalArgs {
  std::string model, manifest, style, trials, database,
      horizons = number_list_text(eval::GeneratorEvalSettings{}.horizons);
  int seed_frames = eval::GeneratorEvalSettings{}.seed_frames;
  bool json = false;
};

// `motiongen eval benchmark cmu-mocap`: train (or load) a generator on the
// train split, score the test split next to zero-velocity. Defaults: the
// benchmark recipe on the dct preset (chosen with --select).
struct CmuBenchmarkArgs {
  static const eval::BenchmarkModelSettings& recipe() {
    static const eval::BenchmarkModelSettings settings = eval::benchmark_model_settings(generator::Settings::dct());
    return settings;
  }
  std::string data, arch = "dct", out, model, norm = recipe().generator.uniform_scale ? "uniform" : "minmax";
  unsigned seed = recipe().generator.seed;
  // layers, hidden, window 0 and dropout -1: the arch's recipe value.
  int threads = recipe().generator.threads, layers = 0, hidden = 0, window = 0, epochs = recipe().generator.epochs,
      batch = recipe().generator.batch, window_stride = recipe().generator.window_stride,
      max_train_files = recipe().max_train_files;
  double dropout = -1, lr = recipe().generator.lr, max_minutes = recipe().generator.max_minutes;
  bool json = false, no_model = false, log = false, zero_init = recipe().generator.zero_init_output,
       velocity_inputs = recipe().velocity_inputs, no_clamp = false;
  double clamp_margin = recipe().clamp_margin;
  // --select: the model chosen on validation files carved from the train split.
  bool select = false;
  std::string loss = generator::loss_name(recipe().generator.loss);
  double velocity_loss = recipe().generator.velocity_loss;
  std::string dct_input;      // "" : the arch's recipe value
  double short_context = -1;  // -1: the arch's recipe value
  double candidate_minutes = eval::BenchmarkSelectionSettings{}.candidate_minutes;
  int val_stride = eval::BenchmarkSelectionSettings{}.window_stride;
  std::string curve;  // --curve: minutes of the learning curve's snapshots ("" : none)
  DistributedArgs distributed;
};

// `motiongen run`: recognise, then continue in the recognised style.
struct RunArgs {
  std::string clip, asf, discriminator, bank, out, style,
      rule = discriminator::rule_name(pipeline::PipelineSettings{}.rule);
  int frames = pipeline::PipelineSettings{}.frames;
  bool json = false, rule_given = false;
  ClipArgs input;  // rig and frame-rate options of the clip
};

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(DistributedArgs, world_size, rank, rendezvous, interface, timeout)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(RunArgs, clip, asf, discriminator, bank, out, style, rule, frames, json, rule_given,
                                   input)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(TrainArgs, manifest, style, out, root, subjects, exclude, trials, arch, resume,
                                   layers, hidden, window, epochs, batch, threads, dropout, lr, weight_decay,
                                   max_minutes, seed, rollout, rate_step, relative_mean, clip_grad, root_frame, tempo,
                                   mirror, heading_seconds, ema, loss, velocity_loss, dct_input, short_context,
                                   max_memory, distributed)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(GenerateArgs, model, seed, asf, out, bank, styles, seed_frames, frames, json, input)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(RepairArgs, model, in, out, asf, missing, frames, method, input)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(CmuBenchmarkArgs, data, arch, out, model, seed, threads, layers, hidden, window,
                                   epochs, batch, window_stride, max_train_files, dropout, lr, max_minutes, json,
                                   no_model, log, norm, zero_init, velocity_inputs, no_clamp, clamp_margin, select,
                                   candidate_minutes, val_stride, loss, velocity_loss, dct_input, short_context, curve,
                                   distributed)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(GenEvalArgs, model, manifest, style, trials, database, horizons, seed_frames, json)

// Runs a torch command ("generator_train", "generate", "repair",
// "eval_generator", "benchmark_cmu_mocap", "run") in the torch module; returns the exit status.
int run_torch_command(const std::string& name, const nlohmann::json& args);

}  // namespace motiongen::cli
