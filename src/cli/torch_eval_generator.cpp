// `motiongen eval generator` (torch module): rollout error of a model next
// to the baselines, as a table or one JSON object.
#include <cmath>
#include <cstdio>

#include "cli/torch_commands.h"
#include "motiongen/eval/generator_eval.h"
#include "motiongen/generator/generator.h"
#include "motiongen/mocap/dataset.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/manifest.h"

namespace motiongen::cli {
namespace {

std::vector<int> parse_horizons(const std::string& text) {
  std::vector<int> horizons;
  for (const std::string& h : split_list(text)) {
    const double v = parse_number(h, "--horizons");
    if (v <= 0 || v != std::floor(v) || v > 1e7) throw Error("--horizons takes positive frame counts, not '" + h + "'");
    horizons.push_back(static_cast<int>(v));
  }
  if (horizons.empty()) throw Error("--horizons needs at least one frame count");
  return horizons;
}

void print_report(const eval::GeneratorReport& rep, const eval::GeneratorEvalSettings& s) {
  std::printf("style %s, seed %d frames; clips per horizon:", rep.style.c_str(), s.seed_frames);
  for (std::size_t i = 0; i < rep.horizons.size(); ++i) std::printf(" %d@%d", rep.clips_used[i], rep.horizons[i]);
  std::printf("\n%-20s", "RMSE (deg) / MSE");
  for (int h : rep.horizons) std::printf("   h=%-14d", h);
  std::printf("\n");
  for (const auto& me : rep.methods) {
    std::printf("%-20s", me.name.c_str());
    for (std::size_t i = 0; i < rep.horizons.size(); ++i) std::printf("   %6.2f / %.4f ", me.rmse_deg[i], me.mse[i]);
    std::printf("\n");
  }
  if (rep.skating_clips > 0)
    std::printf("foot skating (leg lengths/s while on the ground): model %.3f, real %.3f (%d clips)\n",
                rep.skating_model, rep.skating_real, rep.skating_clips);
  else
    std::printf("foot skating: no clip whose generated and real frames both touch the ground\n");
}

}  // namespace

int run_eval_generator(const GenEvalArgs& a) {
  const generator::Model model = generator::Model::load(a.model);
  const Manifest m = load_manifest(a.manifest);
  DatasetFilter f;
  f.styles = {a.style};
  const auto all = load_dataset(m, m.root, f);
  if (all.empty()) throw Error("no AMC clip of style '" + a.style + "'", a.manifest);
  const auto trials = split_list(a.trials);
  const eval::GeneratorEvalClips clips = eval::split_generator_eval_clips(all, trials, split_list(a.database));
  if (clips.test.empty()) throw Error("no clip of style '" + a.style + "' among --trials " + a.trials, a.manifest);
  if (clips.database.empty() || (trials.empty() && clips.database.size() < 2))
    throw Error("no clip of style '" + a.style + "' is left for the nearest-neighbour baseline (use --database-trials)",
                a.manifest);
  eval::GeneratorEvalSettings s;
  s.seed_frames = a.seed_frames;
  s.horizons = parse_horizons(a.horizons);
  eval::GeneratorReport rep = eval::evaluate_generator(model, clips.test, clips.database, s);
  for (const auto& c : clips.database) rep.database.push_back(trial_id(*c.row));
  if (a.json)
    std::printf("%s\n", eval::generator_report_json(rep).c_str());
  else
    print_report(rep, s);
  return 0;
}

}  // namespace motiongen::cli
