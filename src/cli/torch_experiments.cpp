// The generator experiments as commands (torch module): one-step
// reconstruction, joint repair against interpolation, style transitions.
#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "cli/experiment_args.h"
#include "motiongen/eval/generator_experiments.h"
#include "motiongen/generator/generator.h"
#include "motiongen/mocap/dataset.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/manifest.h"

namespace motiongen::cli {
namespace {

// Clips of `styles` in the manifest, then only `trials` (if given).
std::vector<DatasetClip> clips_of(const Manifest& m, const std::vector<std::string>& styles, const std::string& trials,
                                  const std::string& manifest_path) {
  DatasetFilter f;
  f.styles = styles;
  f.trials = split_list(trials);
  auto out = load_dataset(m, m.root, f);
  if (out.empty()) throw Error("no AMC clip of the style(s) and trials asked for", manifest_path);
  return out;
}

std::vector<int> int_list(const std::string& s, const char* what) {
  std::vector<int> v;
  for (const std::string& p : split_list(s)) {
    char* end = nullptr;
    const long x = std::strtol(p.c_str(), &end, 10);
    if (!end || *end || x <= 0) throw Error(std::string(what) + " takes positive whole numbers, not '" + p + "'");
    v.push_back(static_cast<int>(x));
  }
  if (v.empty()) throw Error(std::string(what) + " needs at least one number");
  return v;
}

int run_reconstruction(const ReconArgs& a) {
  const generator::Model model = generator::Model::load(a.model);
  const Manifest m = load_manifest(a.manifest);
  const auto clips = clips_of(m, {a.style}, a.trials, a.manifest);
  eval::ReconstructionSettings s;
  s.context = a.context;
  s.stride = a.stride;
  s.ahead = a.ahead;
  s.curve_channel = a.curve;
  const eval::ReconstructionReport r = eval::reconstruct(model, clips, s);
  if (a.json) {
    std::printf("%s\n", eval::reconstruction_json(r).c_str());
    return 0;
  }
  std::printf("style %s: one-step reconstruction over %zu clips (context %d frames, %d frame(s) ahead)\n",
              r.style.c_str(), r.clips.size(), s.context, s.ahead);
  for (const auto& c : r.clips)
    std::printf("  %-28s %5d frames  MSE %.5f  RMSE %6.2f deg\n", c.clip.c_str(), c.frames, c.mse, c.rmse_deg);
  std::printf("MSE %.5f +- %.5f, RMSE %.2f +- %.2f deg, R^2 %.4f\n", r.mse_mean, r.mse_sd, r.rmse_mean, r.rmse_sd,
              r.r2);
  return 0;
}

int run_repair_eval(const RepairEvalArgs& a) {
  const generator::Model model = generator::Model::load(a.model);
  const Manifest m = load_manifest(a.manifest);
  const auto clips = clips_of(m, {a.style}, a.trials, a.manifest);
  eval::RepairExperimentSettings s;
  s.gaps = int_list(a.gaps, "--gaps");
  s.joints = int_list(a.joints, "--joints");
  s.cases = a.cases;
  s.seed = a.seed;
  const eval::RepairReport r = eval::repair_experiment(model, clips, s);
  if (a.json) {
    std::printf("%s\n", eval::repair_json(r).c_str());
    return 0;
  }
  std::printf("style %s: repair RMSE (deg) over the masked values, %zu clips\n", r.style.c_str(), clips.size());
  std::printf("%5s %6s %6s %8s %8s %8s\n", "gap", "joints", "cases", "model", "linear", "cubic");
  for (const auto& c : r.cells)
    std::printf("%5d %6d %6d %8.2f %8.2f %8.2f\n", c.gap, c.joints, c.cases, c.model, c.linear, c.cubic);
  return 0;
}

int run_transitions(const TransitionArgs& a) {
  const generator::Bank bank = generator::load_bank(a.bank);
  const Manifest m = load_manifest(a.manifest);
  eval::TransitionSettings s;
  s.styles = split_list(a.styles);
  s.frames = a.frames;
  s.seed_frames = a.seed_frames;
  s.validate();
  // Every clip of the styles is read once; the seeds are those of the first style (and trials).
  const auto real = clips_of(m, s.styles, "", a.manifest);
  const auto keep = split_list(a.trials);
  std::vector<DatasetClip> seeds;
  for (const auto& c : real)
    if (c.row->style == s.styles.front() &&
        (keep.empty() || std::find(keep.begin(), keep.end(), trial_id(*c.row)) != keep.end()))
      seeds.push_back(c);
  if (seeds.empty()) throw Error("no AMC clip of the style(s) and trials asked for", a.manifest);
  const eval::TransitionReport r = eval::transition_experiment(bank, seeds, real, s);
  if (a.json) {
    std::printf("%s\n", eval::transition_json(r).c_str());
    return 0;
  }
  std::printf("transitions %s: real clips' 99th percentile pose speed %.2f deg/frame\n", a.styles.c_str(), r.real_p99);
  for (const auto& c : r.cases) {
    std::printf("  %-28s seams", c.seed_clip.c_str());
    for (double p : c.seam_peaks) std::printf(" %7.2f", p);
    std::printf("   naive cut %7.2f\n", c.naive_peak);
  }
  std::printf("seams within the real range: %.0f %%, naive cuts: %.0f %%\n", 100 * r.seams_within,
              100 * r.naive_within);
  return 0;
}

}  // namespace

bool run_experiment_command(const std::string& name, const nlohmann::json& args, int& rc) {
  if (name == "eval_reconstruction")
    rc = run_reconstruction(args.get<ReconArgs>());
  else if (name == "eval_repair")
    rc = run_repair_eval(args.get<RepairEvalArgs>());
  else if (name == "eval_transitions")
    rc = run_transitions(args.get<TransitionArgs>());
  else
    return false;
  return true;
}

}  // namespace motiongen::cli
