// The torch module: the commands that need libtorch, loaded by the motiongen
// executable with dlopen only when one of them runs (libtorch takes most of a
// second to load, which every other command is spared).
#include "cli/torch_commands.h"

#include <cmath>

#include "cli/experiment_args.h"
#include "cli/output.h"
#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/bvh.h"
#include "motiongen/mocap/convert.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/motion_file.h"
#include "motiongen/scene/scene.h"

namespace motiongen::cli {

double parse_number(const std::string& text, const std::string& option) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v)) throw Error(option + " takes numbers, not '" + text + "'");
  return v;
}

void check_motion_output(const std::string& path) {
  const std::string ext = extension_of(path);
  if (ext != "amc" && ext != "bvh") throw Error("output must end in .amc or .bvh", path);
}

std::vector<std::string> write_motion(const Clip& clip, const std::string& path, bool asf_given) {
  SaveOptions options;
  options.asf = !asf_given;
  return save_motion(clip, path, options);
}

}  // namespace motiongen::cli

extern "C" int motiongen_torch_command(const char* name, const char* json) {
  using namespace motiongen::cli;
  try {
    motiongen::scene::register_scene_readers();  // this module's own copy of the readers' registry
    const nlohmann::json j = nlohmann::json::parse(json);
    const std::string n = name;
    if (n == "generator_train") return run_generator_train(j.get<TrainArgs>());
    if (n == "generate") return run_generate(j.get<GenerateArgs>());
    if (n == "repair") return run_repair(j.get<RepairArgs>());
    if (n == "eval_generator") return run_eval_generator(j.get<GenEvalArgs>());
    if (n == "run") return run_pipeline_command(j.get<RunArgs>());
    if (n == "benchmark_cmu_mocap") return run_benchmark_cmu_mocap(j.get<CmuBenchmarkArgs>());
    if (int rc = 0; run_experiment_command(n, j, rc)) return rc;
    print_error("unknown torch command '" + n + "'");
  } catch (const std::exception& e) {
    print_error(e.what());
  }
  return 2;
}
