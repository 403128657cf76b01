// The experiments of the paper that the data allows, as motiongen command
// lines: discriminator evaluations, generator trainings and their evaluations.
#include "reproduce/plan.h"

#include <algorithm>
#include <utility>

#include "motiongen/eval/protocols.h"
#include "motiongen/generator/generator.h"
#include "reproduce/format.h"
#include "reproduce/job_names.h"

namespace motiongen::reproduce {

Layout::Layout(const std::string& out)
    : dir(out),
      results(out + "/results/"),
      models(out + "/models/"),
      bank(out + "/bank/"),
      data(out + "/data"),
      data_manifest(out + "/data/MANIFEST.tsv"),
      discriminator_model(out + "/discriminator.disc") {}

std::vector<Job> Plan::jobs() const {
  std::vector<Job> jobs;
  for (const Experiment& e : experiments) jobs.push_back(e.job);
  return jobs;
}

void Plan::record(const std::vector<Job>& run) {
  for (std::size_t i = 0; i < experiments.size() && i < run.size(); ++i) experiments[i].job = run[i];
}

namespace {

using namespace job_names;
using Args = std::vector<std::string>;

// Extra arguments of the discriminator evaluation per configuration.
Args discriminator_args(eval::Dataset dataset, DiscriminatorVariant variant) {
  switch (variant) {
    case DiscriminatorVariant::paper:
      return {"--window", "120", "--stride", "60", "--templates", "1"};
    case DiscriminatorVariant::ours:
      return {};
    case DiscriminatorVariant::expmap_dba:
      return {"--features", "expmap", "--template", "dba", "--templates", "1"};
    case DiscriminatorVariant::expmap_dba_w300:
      return {"--features", "expmap", "--template", "dba", "--templates", "1",
              "--window",   "300",    "--stride",   "150", "--band",      "5"};
    case DiscriminatorVariant::root_motion:
      if (dataset == eval::Dataset::cmu) return {"--root-motion"};
      return {"--features", "expmap", "--template", "dba", "--templates",  "1", "--window", "300",
              "--stride",   "150",    "--band",     "5",   "--root-motion"};
  }
  return {};
}

// Which configurations run on a database with the settings given: the
// paper's always; ours, the flip-free features with DBA (on HDM05 also with
// 2.5-s windows and band 5) and root motion when the preset asks for them
// (their settings were compared on these splits; the nested evaluation
// stands for them).
bool variant_planned(const ReproduceConfig& config, eval::Dataset dataset, DiscriminatorVariant variant) {
  switch (variant) {
    case DiscriminatorVariant::paper:
      return true;
    case DiscriminatorVariant::ours:
    case DiscriminatorVariant::expmap_dba:
    case DiscriminatorVariant::root_motion:
      return config.disc_variants;
    case DiscriminatorVariant::expmap_dba_w300:
      return config.disc_variants && dataset == eval::Dataset::hdm05;
  }
  return false;
}

// Styles with few takes (slow walk: 3 takes of 2 subjects; uneven terrain: 2)
// also train on copies played at other tempi and mirrored left for right.
const Args kTempoCopies = {"--tempo", "0.8,1,1.25"}, kMirrorCopies = {"--mirror", "1"};
// A slow gait cycle is longer: slow walks see 1 s of input instead of 0.5 s,
// and learn at a lower rate.
const Args kSlowRecipe = {"--window", "120", "--lr", "3e-4"};

Args walk_ablation_args(WalkAblation ablation) {
  switch (ablation) {
    case WalkAblation::no_rollout:
      return {"--rollout", "1"};
    case WalkAblation::full_rate:
      return {"--rate-step", "1"};
    case WalkAblation::absolute:
      return {"--relative-mean", "0"};
    case WalkAblation::no_clipping:
      return {"--clip-grad", "0"};
    case WalkAblation::world_root:
      return {"--root-frame", "world"};
  }
  return {};
}

std::vector<Args> slow_walk_ablation_args(SlowWalkAblation ablation) {
  switch (ablation) {
    case SlowWalkAblation::world_root:
      return {{"--root-frame", "world"}, kTempoCopies, kMirrorCopies, kSlowRecipe};
    case SlowWalkAblation::no_tempo:
      return {kMirrorCopies, kSlowRecipe};
    case SlowWalkAblation::no_mirror:
      return {kTempoCopies, kSlowRecipe};
    case SlowWalkAblation::short_window:
      return {kTempoCopies, kMirrorCopies};
  }
  return {};
}

// Appends the experiments in the plan's order, with the shapes of command
// line they share.
class Builder {
 public:
  Builder(const ReproduceConfig& config, const Layout& layout, const PlanInputs& inputs, Plan& plan)
      : config_(config), layout_(layout), inputs_(inputs), plan_(plan) {}

  // The trials of `wanted` that the manifest holds (a note when some are not).
  Args present(const Args& wanted, const std::string& what) {
    Args out;
    for (const auto& trial : wanted)
      if (inputs_.trials.count(trial)) out.push_back(trial);
    if (out.size() < wanted.size())
      plan_.notes.push_back(what + ": " + std::to_string(wanted.size() - out.size()) +
                            " of its trials are not in the manifest (" + join(wanted, ",") + ")");
    return out;
  }

  // "91_10-train" for each take of `style` that was split in time.
  Args parts_of(const std::string& style, const std::string& part) const {
    Args out;
    for (const auto& take : eval::table4_takes())
      if (take.style == style &&
          std::find(inputs_.split_trials.begin(), inputs_.split_trials.end(), take.trial) != inputs_.split_trials.end())
        out.push_back(take.trial + "-" + part);
    return out;
  }

  void add(Job job, std::string measures) { plan_.experiments.push_back({std::move(job), std::move(measures)}); }
  // Appends arguments to the last experiment's command line.
  void with(const Args& extra) {
    Args& args = plan_.experiments.back().job.args;
    args.insert(args.end(), extra.begin(), extra.end());
  }

  void train(const std::string& name, const std::string& title, const std::string& manifest, const std::string& style,
             const Args& trials, const std::string& out, const std::string& arch, const std::string& seed,
             double minutes, int layers, int hidden, int window, const std::string& measures) {
    Job job{name,
            title,
            {"generator",
             "train",
             "--manifest",
             manifest,
             "--style",
             style,
             "--trials",
             join(trials, ","),
             "-o",
             out,
             "--arch",
             arch,
             "--seed",
             seed,
             "--threads",
             "1",
             "--max-minutes",
             format_g(minutes),
             "--epochs",
             std::to_string(config_.epochs),
             "--layers",
             std::to_string(layers),
             "--hidden",
             std::to_string(hidden)},
            "",
            out,
            {},
            true,
            ""};
    if (window > 0) job.args.insert(job.args.end(), {"--window", std::to_string(window)});
    // A model of an older default recipe is retrained, not reused.
    job.reuse_key = "generator recipe " + std::to_string(generator::kRecipeVersion) + "\n";
    add(std::move(job), measures);
  }

  // A job whose stdout (JSON) is its result, DIR/results/NAME.json.
  void json_job(const std::string& name, const std::string& title, Args args, Args after, const std::string& measures) {
    const std::string out = layout_.results + name + ".json";
    add({name, title, std::move(args), out, out, std::move(after), false, ""}, measures);
  }

  void generator_eval(const std::string& name, const std::string& title, const std::string& model,
                      const std::string& manifest, const std::string& style, const Args& trials, int seed_frames,
                      const std::string& horizons, const std::string& after, const std::string& measures) {
    json_job(name, title,
             {"eval", "generator", model, "--manifest", manifest, "--style", style, "--trials", join(trials, ","),
              "--seed-frames", std::to_string(seed_frames), "--horizons", horizons, "--json"},
             {after}, measures);
  }

  void reconstruction(const std::string& name, const std::string& title, const std::string& model,
                      const std::string& style, const Args& trials, const std::string& curve, const std::string& after,
                      int stride, const std::string& measures) {
    json_job(name, title,
             {"eval", "reconstruction", model, "--manifest", inputs_.manifest, "--style", style, "--trials",
              join(trials, ","), "--stride", std::to_string(stride), "--curve", curve, "--json"},
             {after}, measures);
  }

 private:
  const ReproduceConfig& config_;
  const Layout& layout_;
  const PlanInputs& inputs_;
  Plan& plan_;
};

const char* const kRolloutMeasures =
    "rollout error (RMSE deg, normalised MSE) per horizon next to zero-velocity, constant velocity, seed mean and "
    "nearest "
    "neighbour";

void plan_discriminator(Builder& b, const ReproduceConfig& c, const Layout& layout, const PlanInputs& in) {
  // Section 2, nested: every setting and the method chosen inside each outer
  // training split (the headline figures).
  for (const eval::Dataset ds : {eval::Dataset::cmu, eval::Dataset::hdm05}) {
    if (ds == eval::Dataset::hdm05 && !c.disc_nested_hdm05) continue;
    const std::string name = discriminator_nested_eval(ds), out = layout.dir + "/" + name;
    b.add({name,
           std::string("discriminator evaluation, ") + eval::dataset_name(ds) + " (nested, grid " + c.disc_grid + ")",
           {"eval", "discriminator", "--manifest", in.manifest, "--dataset", eval::dataset_name(ds), "--out", out,
            "--seed", std::to_string(in.seed), "--repeats", std::to_string(c.disc_repeats), "--threads", "1", "--auto",
            c.disc_grid},
           "",
           out + "/summary.json",
           {},
           false,
           ""},
          "recognition of new trials and performers, every setting and the method (the paper's voter, k-NN DTW, "
          "MiniRocket, an ensemble) chosen by inner cross-validation on the training side, next to the RBF-SVM");
  }
  // Section 2 with settings given (not nested): CMU random splits +
  // leave-one-subject-out, HDM05 leave-one-actor-out + open set.
  for (const eval::Dataset ds : {eval::Dataset::cmu, eval::Dataset::hdm05})
    for (const DiscriminatorVariant v : discriminator_variants()) {
      if (!variant_planned(c, ds, v)) continue;
      const std::string name = discriminator_eval(ds, v), out = layout.dir + "/" + name;
      b.add({name,
             std::string("discriminator evaluation, ") + eval::dataset_name(ds) + " (" + variant_name(v) + ")",
             {"eval", "discriminator", "--manifest", in.manifest, "--dataset", eval::dataset_name(ds), "--out", out,
              "--seed", std::to_string(in.seed), "--repeats", std::to_string(c.disc_repeats), "--threads", "1",
              "--auto", "off"},
             "",
             out + "/summary.json",
             {},
             false,
             ""},
            "recognition accuracy of the discriminator (paper rule, calibrated, closed set) next to 1-NN-DTW and an "
            "RBF-SVM, "
            "and the rejection of unknown styles");
      b.with(discriminator_args(ds, v));
    }
  b.add({kDiscriminatorModel,
         "discriminator model for `run` (" + join(eval::pipeline_styles(), ", ") + ")",
         {"discriminator", "train", "--manifest", in.manifest, "--styles", join(eval::pipeline_styles(), ","), "-o",
          layout.discriminator_model, "--threads", "1", "--auto", "off"},
         "",
         layout.discriminator_model,
         {},
         true,
         ""},
        "the discriminator `run` recognises with (no figure)");
}

}  // namespace

Plan build_plan(const ReproduceConfig& c, const Layout& layout, const PlanInputs& in) {
  Plan plan;
  Builder b(c, layout, in, plan);
  const auto walk_train = b.present(eval::walk_trials().train, "walk training set");
  const auto walk_test = b.present(eval::walk_trials().test, "held-out walks");
  const auto run_train = b.present(eval::run_trials().train, "run training set");
  const auto run_test = b.present(eval::run_trials().test, "held-out runs");
  const auto slow_test = b.present(eval::slow_walk_test_trials(), "held-out slow walks");
  const auto leap = b.present(eval::leap_trials(), "run -> leap clip (Fig. 9)");
  if (in.split_trials.size() < eval::table4_takes().size())
    plan.notes.push_back("Table 4: only " + std::to_string(in.split_trials.size()) + " of the " +
                         std::to_string(eval::table4_takes().size()) + " long takes are in the manifest");
  const std::string S = std::to_string(in.seed), S2 = std::to_string(in.seed + 1);
  const std::string& M = layout.models;
  const std::string& B = layout.bank;
  const std::string& DM = layout.data_manifest;
  const std::string& manifest = in.manifest;

  plan_discriminator(b, c, layout, in);

  // Generator models: the bank (residual, seed S) and the comparisons.
  const double bm = c.model_minutes;
  const int H = c.hidden;
  const char* const model = "a generator model (no figure of its own)";
  if (!walk_train.empty()) {
    b.train(kGenWalkResidual, "generator walk (residual, seed " + S + ")", manifest, "walk", walk_train, B + "walk.gen",
            "residual", S, bm, 2, H, 0, model);
    b.train(kGenWalkResidualSeed2, "generator walk (residual, seed " + S2 + ")", manifest, "walk", walk_train,
            M + "walk-residual-seed2.gen", "residual", S2, bm, 2, H, 0, model);
    b.train(kGenWalkPaper, "generator walk (paper)", manifest, "walk", walk_train, M + "walk-paper.gen", "paper", S, bm,
            2, H, 0, model);
  }
  if (!run_train.empty()) {
    b.train(kGenRunResidual, "generator run (residual)", manifest, "run", run_train, B + "run.gen", "residual", S, bm,
            2, H, 0, model);
    // The paper's 240-frame window is longer than every CMU run (128-152 frames): 100 frames here.
    b.train(kGenRunPaper, "generator run (paper, window 100)", manifest, "run", run_train, M + "run-paper.gen", "paper",
            S, bm, 2, H, 100, model);
  }
  const std::string slow = "slow walk", uneven = "walk (uneven terrain)";
  const auto slow_parts = b.parts_of(slow, "train"), uneven_parts = b.parts_of(uneven, "train");
  if (!slow_parts.empty()) {
    b.train(kGenSlowResidual, "generator slow walk (residual, 70 % of the long takes)", DM, slow, slow_parts,
            B + "slow-walk.gen", "residual", S, bm, 2, H, 0, model);
    for (const Args& extra : {kTempoCopies, kMirrorCopies, kSlowRecipe}) b.with(extra);
    b.train(kGenSlowResidualSeed2, "generator slow walk (residual, seed " + S2 + ")", DM, slow, slow_parts,
            M + "slow-walk-residual-seed2.gen", "residual", S2, bm, 2, H, 0, model);
    for (const Args& extra : {kTempoCopies, kMirrorCopies, kSlowRecipe}) b.with(extra);
    b.train(kGenSlowPaper, "generator slow walk (paper)", DM, slow, slow_parts, M + "slow-walk-paper.gen", "paper", S,
            bm, 2, H, 0, model);
  }
  if (!uneven_parts.empty()) {
    b.train(kGenUnevenResidual, "generator uneven-terrain walk (residual)", DM, uneven, uneven_parts,
            M + "uneven-residual.gen", "residual", S, bm, 2, H, 0, model);
    for (const Args& extra : {kTempoCopies, kMirrorCopies}) b.with(extra);
    b.train(kGenUnevenPaper, "generator uneven-terrain walk (paper)", DM, uneven, uneven_parts, M + "uneven-paper.gen",
            "paper", S, bm, 2, H, 0, model);
  }
  // Table 1: capacity at equal time budget (residual recipe, walk).
  if (!walk_train.empty())
    for (int L : c.grid_layers)
      for (int U : c.grid_units) {
        const std::string tag = std::to_string(L) + "x" + std::to_string(U), grid = grid_model(L, U),
                          file = M + grid + ".gen";
        b.train(grid, "Table 1 model " + tag, manifest, "walk", walk_train, file, "residual", S, c.grid_minutes, L, U,
                0, model);
        const Args rec = {"eval",       "reconstruction", file,
                          "--manifest", manifest,         "--style",
                          "walk",       "--stride",       std::to_string(c.recon_stride * 2),
                          "--json",     "--trials"};
        auto tr = rec, te = rec;
        tr.push_back(join(walk_train, ","));
        te.push_back(join(walk_test, ","));
        const std::string r2 = "R² and MSE of the prediction 1/30 s ahead of the true past, ";
        b.json_job(table1_eval(L, U, false), "Table 1 " + tag + " R^2 (training clips)", tr, {grid},
                   r2 + "training walks");
        if (!walk_test.empty())
          b.json_job(table1_eval(L, U, true), "Table 1 " + tag + " R^2 (held-out clips)", te, {grid},
                     r2 + "held-out walks");
      }
  // Goal runs: held-out walks and slow walks, rollout error next to the four baselines.
  const std::string goal_horizons = "50,100,200";
  if (!walk_train.empty() && !walk_test.empty()) {
    b.generator_eval(kGoalWalkResidual, "goal: held-out walks, residual seed " + S, B + "walk.gen", manifest, "walk",
                     walk_test, 120, goal_horizons, kGenWalkResidual, kRolloutMeasures);
    b.generator_eval(kGoalWalkResidualSeed2, "goal: held-out walks, residual seed " + S2, M + "walk-residual-seed2.gen",
                     manifest, "walk", walk_test, 120, goal_horizons, kGenWalkResidualSeed2, kRolloutMeasures);
    b.generator_eval(kGoalWalkPaper, "goal: held-out walks, paper", M + "walk-paper.gen", manifest, "walk", walk_test,
                     120, goal_horizons, kGenWalkPaper, kRolloutMeasures);
  }
  if (!slow_parts.empty() && !slow_test.empty()) {
    b.generator_eval(kGoalSlowResidual, "goal: slow walks of other subjects, residual seed " + S, B + "slow-walk.gen",
                     manifest, slow, slow_test, 120, goal_horizons, kGenSlowResidual, kRolloutMeasures);
    b.generator_eval(kGoalSlowResidualSeed2, "goal: slow walks of other subjects, residual seed " + S2,
                     M + "slow-walk-residual-seed2.gen", manifest, slow, slow_test, 120, goal_horizons,
                     kGenSlowResidualSeed2, kRolloutMeasures);
    b.generator_eval(kGoalSlowPaper, "goal: slow walks of other subjects, paper", M + "slow-walk-paper.gen", manifest,
                     slow, slow_test, 120, goal_horizons, kGenSlowPaper, kRolloutMeasures);
  }
  // What each ingredient of the residual recipe is worth: the recipe with one switched off.
  if (!walk_train.empty() && !walk_test.empty())
    for (const WalkAblation ablation : walk_ablations()) {
      if (ablation == WalkAblation::world_root && !c.walk_world_root_ablation) continue;
      const std::string tag = ablation_name(ablation), file = M + "walk-" + tag + ".gen";
      b.train(ablation_model(ablation), "ablation: walk residual, " + tag, manifest, "walk", walk_train, file,
              "residual", S, bm, 2, H, 0, model);
      b.with(walk_ablation_args(ablation));
      b.generator_eval(ablation_eval(ablation), "ablation: held-out walks, " + tag, file, manifest, "walk", walk_test,
                       120, goal_horizons, ablation_model(ablation), kRolloutMeasures);
    }
  // The ingredients aimed at new performers, on the slow walks of new subjects:
  // the slow-walk recipe with one switched off.
  if (!slow_parts.empty() && !slow_test.empty() && c.slow_walk_ablations)
    for (const SlowWalkAblation ablation : slow_walk_ablations()) {
      const std::string tag = ablation_name(ablation), file = M + "slow-walk-" + tag + ".gen";
      b.train(ablation_model(ablation), "ablation: slow walk residual, " + tag, DM, slow, slow_parts, file, "residual",
              S, bm, 2, H, 0, model);
      for (const Args& piece : slow_walk_ablation_args(ablation)) b.with(piece);
      b.generator_eval(ablation_eval(ablation), "ablation: slow walks of other subjects, " + tag, file, manifest, slow,
                       slow_test, 120, goal_horizons, ablation_model(ablation), kRolloutMeasures);
    }
  // Table 4: the last 30 % of the long takes.
  const std::string table4_horizons = "100,200,400";
  if (!slow_parts.empty()) {
    const auto tp = b.parts_of(slow, "test");
    b.generator_eval(kTable4SlowResidual, "Table 4 slow walk (residual)", B + "slow-walk.gen", DM, slow, tp, 240,
                     table4_horizons, kGenSlowResidual, kRolloutMeasures);
    b.generator_eval(kTable4SlowPaper, "Table 4 slow walk (paper)", M + "slow-walk-paper.gen", DM, slow, tp, 240,
                     table4_horizons, kGenSlowPaper, kRolloutMeasures);
  }
  if (!uneven_parts.empty()) {
    const auto tp = b.parts_of(uneven, "test");
    b.generator_eval(kTable4UnevenResidual, "Table 4 uneven terrain (residual)", M + "uneven-residual.gen", DM, uneven,
                     tp, 240, table4_horizons, kGenUnevenResidual, kRolloutMeasures);
    b.generator_eval(kTable4UnevenPaper, "Table 4 uneven terrain (paper)", M + "uneven-paper.gen", DM, uneven, tp, 240,
                     table4_horizons, kGenUnevenPaper, kRolloutMeasures);
  }
  // Table 5 and Figs. 8/9: one-step reconstruction of held-out clips.
  const std::string recon =
      "normalised MSE and RMSE deg of the prediction 1/30 s ahead of the true past, with one DOF's curve";
  if (!walk_train.empty() && !walk_test.empty()) {
    b.reconstruction(kTable5WalkResidual, "Table 5 walk (residual)", B + "walk.gen", "walk", walk_test, "rradius.rx",
                     kGenWalkResidual, c.recon_stride, recon);
    b.reconstruction(kTable5WalkPaper, "Table 5 walk (paper)", M + "walk-paper.gen", "walk", walk_test, "rradius.rx",
                     kGenWalkPaper, c.recon_stride, recon);
  }
  if (!run_train.empty() && !run_test.empty()) {
    b.reconstruction(kTable5RunResidual, "Table 5 run (residual)", B + "run.gen", "run", run_test, "rradius.rx",
                     kGenRunResidual, 1, recon);
    b.reconstruction(kTable5RunPaper, "Table 5 run (paper)", M + "run-paper.gen", "run", run_test, "rradius.rx",
                     kGenRunPaper, 1, recon);
  }
  if (!run_train.empty() && !leap.empty())
    b.reconstruction(kFig9RunLeap, "Fig. 9: r-humerus across run -> leap (" + join(leap, ",") + ")", B + "run.gen",
                     "run (mixed with leap)", leap, "rhumerus.rx", kGenRunResidual, 1, recon);
  // Transitions and repair.
  const std::string seams =
      "peak pose speed at the seams against the 99th percentile inside real clips, and naive cuts";
  if (!walk_train.empty() && !run_train.empty()) {
    // A transition job waits for the whole bank (the slow-walk model too, when there is one).
    Args bank_jobs = {kGenWalkResidual, kGenRunResidual};
    if (!slow_parts.empty()) bank_jobs.push_back(kGenSlowResidual);
    if (!walk_test.empty())
      b.json_job(kTransitionsWalkRun, "transitions walk -> run",
                 {"eval", "transitions", "--bank", B, "--manifest", manifest, "--styles", "walk,run", "--trials",
                  join(walk_test, ","), "--frames", "240", "--seed-frames", "120", "--json"},
                 bank_jobs, seams);
    if (!run_test.empty())
      b.json_job(kTransitionsRunWalk, "transitions run -> walk",
                 {"eval", "transitions", "--bank", B, "--manifest", manifest, "--styles", "run,walk", "--trials",
                  join(run_test, ","), "--frames", "240", "--seed-frames", "120", "--json"},
                 bank_jobs, seams);
  }
  if (!walk_train.empty() && !walk_test.empty())
    b.json_job(kRepairWalk, "repair of masked joints (held-out walks)",
               {"eval", "repair", B + "walk.gen", "--manifest", manifest, "--style", "walk", "--trials",
                join(walk_test, ","), "--cases", std::to_string(c.repair_cases), "--seed", S, "--json"},
               {kGenWalkResidual}, "RMSE deg of masked bones over gaps, next to linear and cubic-spline interpolation");
  // The CMU-Mocap prediction benchmark.
  if (!in.benchmark_data.empty()) {
    Args args = {"eval",   "benchmark", "cmu-mocap", "--data", in.benchmark_data, "--out", layout.dir + "/benchmark",
                 "--seed", S,           "--threads", "1",      "--json"};
    if (c.benchmark_minutes > 0)
      args.insert(args.end(), {"--max-minutes", format_g(c.benchmark_minutes)});
    else
      args.insert(args.end(), {"--layers", "1", "--epochs", "1", "--max-train-files", "1"});  // a tiny model
    b.json_job(kBenchmarkCmuMocap, "CMU-Mocap prediction benchmark (model trained on its train split)", args, {},
               "Euler L2 per action at 80-1000 ms, model and zero-velocity");
  } else {
    plan.notes.push_back("CMU-Mocap benchmark: no prediction/cmu_mocap folder beside the manifest");
  }
  return plan;
}

}  // namespace motiongen::reproduce
