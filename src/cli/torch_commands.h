// Inside the torch module: the commands it runs, and what they share.
#pragma once

#include <string>
#include <vector>

#include "cli/torch_args.h"
#include "motiongen/mocap/clip.h"

namespace motiongen::cli {

int run_generator_train(const TrainArgs& args);
int run_generate(const GenerateArgs& args);
int run_repair(const RepairArgs& args);
int run_eval_generator(const GenEvalArgs& args);
int run_benchmark_cmu_mocap(const CmuBenchmarkArgs& args);
int run_pipeline_command(const RunArgs& args);

// A whole number or decimal given to `option` (throws Error for "10x", "").
double parse_number(const std::string& text, const std::string& option);

// Throws Error unless `path` ends in .amc or .bvh.
void check_motion_output(const std::string& path);

// Writes a clip as AMC (with its ASF beside it unless `asf_given`) or BVH;
// returns the files written.
std::vector<std::string> write_motion(const Clip& clip, const std::string& path, bool asf_given);

}  // namespace motiongen::cli
