// Arguments of the generator experiments (`eval reconstruction`, `eval
// repair`, `eval transitions`), run in the torch module like torch_args.h's.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "cli/defaults.h"
#include "motiongen/eval/generator_experiments.h"

namespace motiongen::cli {

struct ReconArgs {
  std::string model, manifest, style, trials, curve;
  int context = eval::ReconstructionSettings{}.context, stride = eval::ReconstructionSettings{}.stride,
      ahead = eval::ReconstructionSettings{}.ahead;
  bool json = false;
};

struct RepairEvalArgs {
  std::string model, manifest, style, trials, gaps = number_list_text(eval::RepairExperimentSettings{}.gaps),
                                              joints = number_list_text(eval::RepairExperimentSettings{}.joints);
  int cases = eval::RepairExperimentSettings{}.cases;
  unsigned seed = eval::RepairExperimentSettings{}.seed;
  bool json = false;
};

struct TransitionArgs {
  std::string bank, manifest, styles, trials;
  int frames = eval::TransitionSettings{}.frames, seed_frames = eval::TransitionSettings{}.seed_frames;
  bool json = false;
};

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ReconArgs, model, manifest, style, trials, curve, context, stride, ahead, json)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(RepairEvalArgs, model, manifest, style, trials, gaps, joints, cases, seed, json)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(TransitionArgs, bank, manifest, styles, trials, frames, seed_frames, json)

// In the torch module: runs `name` if it is one of the experiments ("eval_reconstruction",
// "eval_repair", "eval_transitions"), setting `rc`; false for other names.
bool run_experiment_command(const std::string& name, const nlohmann::json& args, int& rc);

}  // namespace motiongen::cli
