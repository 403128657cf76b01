// `motiongen eval discriminator`: the evaluation protocol in one run.
#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "cli/discriminator_options.h"
#include "cli/distributed_args.h"
#include "cli/experiment_args.h"
#include "cli/torch_args.h"
#include "motiongen/eval/cmu_mocap.h"
#include "motiongen/eval/discriminator_protocol.h"
#include "motiongen/eval/protocols.h"
#include "motiongen/mocap/manifest.h"

namespace motiongen::cli {
namespace {

// `eval discriminator`: the protocol's settings, and the options that are parsed into them.
struct EvalArgs {
  std::string manifest, dataset, out, method = "paper", features = "euler", short_crop = "auto",
                                      crucial_by = "training";
  eval::DiscriminatorProtocolSettings protocol;
  bool auto_given = false, grid_flag_given = false;
};

int run_eval(EvalArgs& a) {
  discriminator::Settings& s = a.protocol.discriminator;
  s.short_crop = discriminator::parse_short_crop(a.short_crop, "--short-crop");  // before any data is read
  const Manifest m = load_manifest(a.manifest);
  a.protocol.dataset = eval::dataset_from_name(a.dataset);
  s.method = enum_from_name(template_methods(), a.method);
  s.features = features::kind_from_name(a.features);
  s.crucial_by = enum_from_name(crucial_rankings(), a.crucial_by);
  if (a.grid_flag_given && !a.auto_given) a.protocol.auto_grid = "off";  // explicit settings fix them
  auto log = [](const std::string& msg) { std::fprintf(stderr, "%s\n", msg.c_str()); };
  const eval::DiscriminatorProtocolResult result = eval::run_discriminator_protocol(m, a.protocol, log);
  const bool figures = eval::write_discriminator_protocol(result, a.out);
  std::printf("wrote %s\n", (a.out + "/summary.json").c_str());
  if (!figures)
    std::fprintf(stderr, "motiongen: warning: gnuplot missing or failed; figure data and scripts are in %s\n",
                 a.out.c_str());
  return 0;
}

// The CMU-Mocap protocol with zero-velocity only (no torch needed); the
// default path trains a model in the torch module.
int run_benchmark_zero_velocity(const CmuBenchmarkArgs& a) {
  const eval::BenchmarkTable t = eval::run_benchmark(a.data);
  if (a.json)
    std::printf("%s\n", eval::benchmark_json(t).c_str());
  else
    std::printf("%s", eval::benchmark_text(t).c_str());
  return 0;
}

// The generator experiments: each runs in the torch module.
void add_experiment_commands(CLI::App& group, Registry& registry) {
  auto r = std::make_shared<ReconArgs>();
  CLI::App* er =
      group.add_subcommand("reconstruction", "One-step reconstruction error and R^2 of a generator (Table 5)");
  er->add_option("MODEL", r->model, "generator model")->required();
  er->add_option("--manifest", r->manifest, "MANIFEST.tsv")->required();
  er->add_option("--style", r->style, "style of the clips")->required();
  er->add_option("--trials", r->trials, "only these trials (e.g. 35_01,02_01)");
  er->add_option("--context", r->context,
                 "true frames before the first predicted one (default " + number_text(r->context) + ")")
      ->check(CLI::PositiveNumber);
  er->add_option("--stride", r->stride, "predict every N-th frame (default " + number_text(r->stride) + ")")
      ->check(CLI::PositiveNumber);
  er->add_option("--ahead", r->ahead,
                 "predict N frames ahead of the true past (default " + number_text(r->ahead) + " = 1/30 s at 120 fps)")
      ->check(CLI::PositiveNumber);
  er->add_option("--curve", r->curve, "channel whose predicted and actual values go into the JSON (e.g. rradius.rx)");
  er->add_flag("--json", r->json, "one JSON object");
  registry.commands.emplace_back(er, [r] { return run_torch_command("eval_reconstruction", *r); });
  auto p = std::make_shared<RepairEvalArgs>();
  CLI::App* ep = group.add_subcommand("repair", "Joint repair error next to linear and cubic interpolation");
  ep->add_option("MODEL", p->model, "generator model")->required();
  ep->add_option("--manifest", p->manifest, "MANIFEST.tsv")->required();
  ep->add_option("--style", p->style, "style of the clips")->required();
  ep->add_option("--trials", p->trials, "only these trials");
  ep->add_option("--gaps", p->gaps, "masked frames per case, comma-separated (default " + p->gaps + ")");
  ep->add_option("--joints", p->joints, "masked bones per case, comma-separated (default " + p->joints + ")");
  ep->add_option("--cases", p->cases,
                 "random cases per gap, joint count and clip (default " + number_text(p->cases) + ")")
      ->check(CLI::PositiveNumber);
  ep->add_option("--seed", p->seed, "seed of the random cases (default " + number_text(p->seed) + ")");
  ep->add_flag("--json", p->json, "one JSON object");
  registry.commands.emplace_back(ep, [p] { return run_torch_command("eval_repair", *p); });
  auto t = std::make_shared<TransitionArgs>();
  CLI::App* et =
      group.add_subcommand("transitions", "Seam velocity of style transitions against real clips and a naive cut");
  et->add_option("--bank", t->bank, "folder of generator models")->required();
  et->add_option("--manifest", t->manifest, "MANIFEST.tsv")->required();
  et->add_option("--styles", t->styles, "styles in order, comma-separated (e.g. walk,run)")->required();
  et->add_option("--trials", t->trials, "seed clips: these trials of the first style (default: all)");
  et->add_option("--frames", t->frames, "new frames per style (default " + number_text(t->frames) + ")")
      ->check(CLI::PositiveNumber);
  et->add_option("--seed-frames", t->seed_frames,
                 "frames of each seed clip (default " + number_text(t->seed_frames) + ")")
      ->check(CLI::PositiveNumber);
  et->add_flag("--json", t->json, "one JSON object");
  registry.commands.emplace_back(et, [t] { return run_torch_command("eval_transitions", *t); });
}

}  // namespace

void add_eval(CLI::App& app, Registry& registry) {
  CLI::App* group = app.add_subcommand("eval", "Evaluation protocols");
  group->require_subcommand(1);
  auto a = std::make_shared<EvalArgs>();
  CLI::App* ed =
      group->add_subcommand("discriminator", "Discriminator accuracy, rejection and baselines on CMU or HDM05");
  ed->add_option("--manifest", a->manifest, "MANIFEST.tsv")->required();
  ed->add_option("--dataset", a->dataset, "cmu or hdm05")->required()->check(CLI::IsMember(eval::dataset_names()));
  ed->add_option("--out", a->out, "output folder")->required();
  eval::DiscriminatorProtocolSettings& protocol = a->protocol;
  discriminator::Settings& disc = protocol.discriminator;
  ed->add_option("--auto", protocol.auto_grid,
                 "full (default) or quick: choose every setting and the method inside each training split (nested); "
                 "off: evaluate the settings given (implied by --template/--features/--templates/--window/--stride/"
                 "--band/--root-motion/--short-crop)")
      ->check(CLI::IsMember({"full", "quick", "off"}))
      ->each([a](const std::string&) { a->auto_given = true; });
  ed->add_option("--seed", protocol.seed, "seed of the random splits (default " + number_text(protocol.seed) + ")");
  ed->add_option("--repeats", protocol.repeats,
                 "random splits for CMU (default " + number_text(protocol.repeats) + ")");
  ed->add_option("--template", a->method, "paper or dba")->check(CLI::IsMember({"paper", "dba"}));
  ed->add_option("--features", a->features, "euler or expmap")->check(CLI::IsMember({"euler", "expmap"}));
  ed->add_option("--templates", disc.templates_per_style, "template sets per style (1 = the paper's one)")
      ->check(CLI::PositiveNumber);
  ed->add_option("--crucial-by", a->crucial_by, "rank DOF for Alg. 2 on the training windows or held-out ones")
      ->check(CLI::IsMember({"training", "out-of-fold"}));
  ed->add_flag("--center", disc.center, "subtract each clip's mean pose per DOF before normalising");
  ed->add_flag(
      "--root-motion", disc.root_motion,
      "add the root's horizontal speed and vertical velocity (leg lengths per second) as two more DOF (not centred)");
  ed->add_option("--window", disc.window, "window frames");
  ed->add_option("--stride", disc.stride, "stride frames");
  ed->add_option("--band", disc.band_radius, "DTW band radius (default " + number_text(disc.band_radius) + ")");
  ed->add_option(
      "--short-crop", a->short_crop,
      "clips shorter than a window: templates from crops of N frames, compared at every shift; 0: whole clips "
      "along the diagonal; auto (default): both, the one better out of fold");
  ed->add_option("--crucial-threshold", disc.crucial_threshold,
                 "Alg. 2 threshold (default " + number_text(disc.crucial_threshold) + ")");
  ed->add_option(
      "--min-crucial", disc.min_crucial_joints,
      "joints taken when too few reach the threshold (default " + number_text(disc.min_crucial_joints) + ")");
  ed->add_option("--threads", disc.threads, "threads (default: all cores)");
  registry.commands.emplace_back(ed, [a, ed] {
    for (const char* fixed :
         {"--template", "--features", "--templates", "--window", "--stride", "--band", "--root-motion", "--short-crop"})
      if (ed->count(fixed) > 0) a->grid_flag_given = true;
    return run_eval(*a);
  });
  auto g = std::make_shared<GenEvalArgs>();
  CLI::App* eg = group->add_subcommand("generator", "Rollout error of a generator model next to four baselines");
  eg->add_option("MODEL", g->model, "generator model")->required();
  eg->add_option("--manifest", g->manifest, "MANIFEST.tsv")->required();
  eg->add_option("--style", g->style, "style of the clips to evaluate")->required();
  eg->add_option("--trials", g->trials, "only these trials (e.g. 91_10,91_27); default: every clip of the style");
  eg->add_option("--database-trials", g->database,
                 "trials the nearest-neighbour baseline searches (default: the style's clips not in --trials, i.e. the "
                 "training side; without --trials every other clip)");
  eg->add_option("--seed-frames", g->seed_frames, "seed frames (default " + number_text(g->seed_frames) + ")")
      ->check(CLI::PositiveNumber);
  eg->add_option("--horizons", g->horizons, "frame counts, comma-separated (default " + g->horizons + ")");
  eg->add_flag("--json", g->json, "one JSON object");
  registry.commands.emplace_back(eg, [g] { return run_torch_command("eval_generator", *g); });
  add_experiment_commands(*group, registry);
  CLI::App* eb = group->add_subcommand("benchmark", "Standard benchmarks");
  eb->require_subcommand(1);
  auto b = std::make_shared<CmuBenchmarkArgs>();
  CLI::App* cm = eb->add_subcommand("cmu-mocap",
                                    "The CMU-Mocap prediction benchmark (Li et al. 2018 / Mao et al. 2019 protocol): "
                                    "trains the generator on the train split, scores the test split");
  cm->add_option("--data", b->data,
                 "folder with train/ and test/<action>/<action>_N.txt (e.g. ../shared/mocap/prediction/cmu_mocap)")
      ->required();
  cm->add_option("--arch", b->arch,
                 "dct (default: the DCT-domain predictor, chosen with --select), residual (the GRU recipe) or paper")
      ->check(CLI::IsMember(preset_names()));
  cm->add_option("--seed", b->seed, "training seed (default " + number_text(b->seed) + ")");
  cm->add_option("--out", b->out, "folder: the trained model is saved there as cmu_mocap.gen and reused on a re-run");
  cm->add_option("--model", b->model, "evaluate this model file (no training)");
  cm->add_option("--max-minutes", b->max_minutes,
                 "training time budget in minutes (default " + number_text(b->max_minutes) + ")");
  cm->add_option("--threads", b->threads, "torch threads (default " + number_text(b->threads) + ")")
      ->check(CLI::PositiveNumber);
  const generator::Settings& dct = CmuBenchmarkArgs::recipe().generator;
  const generator::Settings gru = eval::benchmark_model_settings(generator::Settings{}).generator;
  cm->add_option("--layers", b->layers,
                 "the DCT predictor's blocks, or GRU layers (default " + number_text(dct.layers) + ", GRU " +
                     number_text(gru.layers) + ")")
      ->check(CLI::PositiveNumber);
  cm->add_option("--hidden", b->hidden, "GRU units (default " + number_text(gru.hidden) + "; unused by dct)")
      ->check(CLI::PositiveNumber);
  cm->add_option("--window", b->window, "observed frames the model sees (default " + number_text(dct.window) + ")")
      ->check(CLI::PositiveNumber);
  cm->add_option("--epochs", b->epochs,
                 "maximum epochs (default " + number_text(b->epochs) + "; the time budget usually ends training)")
      ->check(CLI::PositiveNumber);
  cm->add_option("--batch", b->batch, "batch size (default " + number_text(b->batch) + ")")->check(CLI::PositiveNumber);
  cm->add_option("--lr", b->lr, "Adam learning rate (default " + number_text(b->lr) + ")");
  cm->add_option("--dropout", b->dropout,
                 "dropout in each DCT block or on the GRU output (default " + number_text(dct.dropout) + ", GRU " +
                     number_text(gru.dropout) + ")");
  cm->add_option("--loss", b->loss,
                 "mse (default: mean squared error) or l2 (mean over the predicted frames of each frame's error "
                 "norm, the metric's form)")
      ->check(CLI::IsMember({"mse", "l2"}));
  cm->add_option("--velocity-loss", b->velocity_loss,
                 "weight of the squared error of the predicted frame-to-frame changes added to the loss (default " +
                     number_text(b->velocity_loss) + ")")
      ->check(CLI::Range(0.0, 1e6));
  cm->add_option("--dct-input", b->dct_input,
                 std::string("dct: relative (the window relative to its last frame) or absolute (the window as it "
                             "is); default ") +
                     (dct.dct_absolute ? "absolute" : "relative"))
      ->check(CLI::IsMember({"relative", "absolute"}));
  cm->add_option("--short-context", b->short_context,
                 "probability that a training window's observed part is cut to a random length and front-padded, as "
                 "the 3D protocol's 10 observed frames are (default " +
                     number_text(dct.short_context) + ")")
      ->check(CLI::Range(0.0, 1.0));
  cm->add_option("--norm", b->norm, "uniform (default: one scale for all values) or minmax (per value, to [0, 1])")
      ->check(CLI::IsMember({"minmax", "uniform"}));
  cm->add_option("--window-stride", b->window_stride,
                 "frames between training windows (default " + number_text(b->window_stride) + ")")
      ->check(CLI::PositiveNumber);
  cm->add_option("--max-train-files", b->max_train_files, "use only the first N train files of each action (0: all)");
  cm->add_flag("--zero-init,!--no-zero-init", b->zero_init,
               "start from a zero output layer, the untrained model being zero-velocity (default on)");
  cm->add_flag("--velocity-inputs,!--no-velocity-inputs", b->velocity_inputs,
               "per-frame changes of the values as extra model features (default on)");
  cm->add_option("--clamp-margin", b->clamp_margin,
                 "predictions are clamped to the training range widened by this much (normalised units; default " +
                     number_text(b->clamp_margin) + ")");
  cm->add_flag("--no-clamp", b->no_clamp, "do not clamp predictions at all");
  CLI::Option* select =
      cm->add_flag("--select", b->select,
                   "choose the model on validation files carved from the train split (architecture, size, window, "
                   "learning rate, clamp margin; each candidate trained for --candidate-minutes), then train the "
                   "chosen one for --max-minutes on the whole train split and score the test split once");
  for (const char* chosen :
       {"--arch", "--layers", "--hidden", "--window", "--lr", "--dropout", "--loss", "--velocity-loss", "--dct-input",
        "--short-context", "--clamp-margin", "--no-clamp", "--model"})
    select->excludes(cm->get_option(chosen));
  cm->add_option("--candidate-minutes", b->candidate_minutes,
                 "with --select: training budget of each candidate (default " + number_text(b->candidate_minutes) + ")")
      ->check(CLI::PositiveNumber);
  cm->add_option("--val-stride", b->val_stride,
                 "with --select: frames between the starts of the validation windows (default " +
                     number_text(b->val_stride) + ")")
      ->check(CLI::PositiveNumber);
  cm->add_option("--curve", b->curve,
                 "minutes, comma-separated (e.g. 1,5,15,30,60): the learning curve of the recipe the other options "
                 "give, from one run on the train split less the carved validation files, scored on those at each "
                 "time; the test split is not read")
      ->excludes(select);
  cm->add_flag("--no-model", b->no_model, "zero-velocity and the LTD row only (no torch, no training)")
      ->excludes(select);
  cm->add_flag("--log", b->log, "one line per training epoch on stderr");
  add_distributed_options(cm, &b->distributed);
  cm->add_flag("--json", b->json, "one JSON object");
  registry.commands.emplace_back(
      cm, [b] { return b->no_model ? run_benchmark_zero_velocity(*b) : run_torch_command("benchmark_cmu_mocap", *b); });
}

}  // namespace motiongen::cli
