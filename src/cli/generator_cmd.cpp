// `motiongen generator train`, `generate`, `repair`: options parsed here,
// run in the torch module (see torch_args.h).
#include <memory>

#include "cli/commands.h"
#include "cli/distributed_args.h"
#include "cli/rig_args.h"
#include "cli/torch_args.h"

namespace motiongen::cli {

void add_generator(CLI::App& app, Registry& registry) {
  CLI::App* group = app.add_subcommand("generator", "Train the per-style motion generator");
  group->require_subcommand(1);
  auto t = std::make_shared<TrainArgs>();
  const generator::Settings residual;  // the default preset; the paper's differences are named in the texts
  CLI::App* train = group->add_subcommand("train", "Train one style's model from a manifest");
  train->add_option("--manifest", t->manifest, "MANIFEST.tsv")->required();
  train->add_option("--style", t->style, "the style (exact `style` column value)")->required();
  train->add_option("-o,--output", t->out, "model file to write")->required();
  train->add_option("--root", t->root, "folder the manifest paths are relative to (default: the manifest's)");
  train->add_option("--subjects", t->subjects, "only these subjects");
  train->add_option("--exclude-subjects", t->exclude, "leave these subjects out");
  train->add_option("--trials", t->trials, "only these trials (e.g. 91_10,91_27)");
  const generator::Settings dct = generator::Settings::dct();
  train->add_option("--arch", t->arch, "residual (default), paper or dct (the DCT-domain predictor)")
      ->check(CLI::IsMember(preset_names()));
  train
      ->add_option("--layers", t->layers,
                   "GRU layers, or the DCT predictor's blocks (default " + number_text(residual.layers) + ", dct " +
                       number_text(dct.layers) + ")")
      ->check(CLI::PositiveNumber);
  train->add_option("--hidden", t->hidden, "GRU units (default " + number_text(residual.hidden) + "; unused by dct)")
      ->check(CLI::PositiveNumber);
  train->add_option("--dropout", t->dropout,
                    "dropout on the GRU outputs or the DCT blocks (default " + number_text(residual.dropout) +
                        ", dct " + number_text(dct.dropout) + ")");
  train->add_option(
      "--window", t->window,
      "input frames at the clip's rate (default: " + number_text(residual.window) + " residual, 240 paper)");
  train
      ->add_option(
          "--rollout", t->rollout,
          "model steps of the rollout loss (dct: the predicted horizon); 0 (default): auto, residual and dct: " +
              number_text(generator::kMaxAutoRollout) + ", fewer when a quarter of the clips are too short; paper: 1")
      ->check(CLI::NonNegativeNumber);
  train
      ->add_option(
          "--rate-step", t->rate_step,
          "model runs at the clip's fps / N (default: " + number_text(residual.rate_step) + " residual, 1 paper)")
      ->check(CLI::PositiveNumber);
  train
      ->add_option("--relative-mean", t->relative_mean,
                   "1: inputs relative to the window's mean pose (residual), 0: absolute (paper)")
      ->check(CLI::IsMember({0, 1}));
  train
      ->add_option("--root-frame", t->root_frame,
                   "root features: heading (default: pitch, roll, heading offset from its running mean, velocity in "
                   "that heading's axes) or world (AMC root angles, world velocity; paper)")
      ->check(CLI::IsMember({"world", "heading"}));
  train->add_option("--tempo", t->tempo,
                    "training copies of each clip played at these speeds, e.g. 0.8,1,1.25 (default: 1)");
  train
      ->add_option("--heading-seconds", t->heading_seconds,
                   "with --root-frame heading: time constant of the running mean heading (default " +
                       number_text(residual.heading_seconds) + ")")
      ->check(CLI::PositiveNumber);
  train
      ->add_option(
          "--mirror", t->mirror,
          "1: also train on every clip mirrored left for right, 0: not (default: " + number_text(residual.mirror) + ")")
      ->check(CLI::IsMember({0, 1}));
  train
      ->add_option("--loss", t->loss,
                   "mse (default: mean squared error) or l2 (mean over the predicted frames of each frame's error "
                   "norm)")
      ->check(CLI::IsMember({"mse", "l2"}));
  train
      ->add_option("--velocity-loss", t->velocity_loss,
                   "weight of the squared error of the predicted frame-to-frame changes added to the loss (default " +
                       number_text(residual.velocity_loss) + ": off)")
      ->check(CLI::Range(0.0, 1e6));
  train
      ->add_option("--dct-input", t->dct_input,
                   "dct: relative (default: the window relative to its last frame) or absolute (the window as it is)")
      ->check(CLI::IsMember({"relative", "absolute"}));
  train
      ->add_option("--short-context", t->short_context,
                   "probability that a training window's observed part is cut to a random length and front-padded, "
                   "as a short seed is (default " +
                       number_text(residual.short_context) + ": off)")
      ->check(CLI::Range(0.0, 1.0));
  train
      ->add_option("--ema", t->ema,
                   "decay per step of the weight average that is validated and kept, 0 = off (default " +
                       number_text(residual.ema) + ")")
      ->check(CLI::Range(0.0, 0.99999));
  train
      ->add_option(
          "--clip-grad", t->clip_grad,
          "gradient-norm clipping, 0 = off (default: " + number_text(residual.clip_grad) + " residual, 0 paper)")
      ->check(CLI::NonNegativeNumber);
  train->add_option("--epochs", t->epochs, "epochs (default " + number_text(residual.epochs) + ")")
      ->check(CLI::PositiveNumber);
  train->add_option("--batch", t->batch, "batch size (default " + number_text(residual.batch) + ")")
      ->check(CLI::PositiveNumber);
  train->add_option("--lr", t->lr, "Adam learning rate (default " + number_text(residual.lr) + ")");
  train->add_option("--weight-decay", t->weight_decay,
                    "weight decay (default " + number_text(residual.weight_decay) + ")");
  train->add_option("--seed", t->seed, "random seed (default " + number_text(residual.seed) + ")");
  train->add_option("--threads", t->threads, "torch threads (default " + number_text(residual.threads) + ")")
      ->check(CLI::PositiveNumber);
  train->add_option("--max-minutes", t->max_minutes,
                    "time budget, checked after every batch (the epoch it cuts short is validated and counts)");
  train->add_option("--resume", t->resume,
                    "continue from a checkpoint (OUT.ckpt is written after every epoch; in a data-parallel run, by "
                    "rank 0, which gives it to the others)");
  train
      ->add_option("--max-memory", t->max_memory,
                   "GB of training windows to hold at most: the clips are read from their files a chunk at a time, "
                   "every epoch (reading a chunk briefly adds its clips; default: every clip held)")
      ->check(CLI::PositiveNumber);
  add_distributed_options(train, &t->distributed);
  registry.commands.emplace_back(train, [t] { return run_torch_command("generator_train", *t); });

  auto gen = std::make_shared<GenerateArgs>();
  CLI::App* generate =
      app.add_subcommand("generate", "Continue a clip in a style for any length, or splice styles from a bank");
  generate->add_option("MODEL", gen->model, "generator model (or --bank)");
  generate->add_option("--bank", gen->bank, "folder of generator models (each file's style is read from it)");
  generate->add_option("--styles", gen->styles, "with --bank: STYLE:N,... new frames per style, in order");
  generate->add_option("--seed-clip", gen->seed, "clip to continue: an AMC, or a BVH of any mapped rig")->required();
  generate->add_option("--asf", gen->asf,
                       "skeleton of an AMC seed (then no ASF is written beside an AMC output); for a rig, the ASF to "
                       "retarget onto (default: the model's)");
  add_clip_options(generate, &gen->input);
  generate->add_flag("--json", gen->json, "print one JSON object");
  generate->add_option("--seed-frames", gen->seed_frames, "use the first N frames of the seed clip (default: all)");
  generate->add_option("--frames", gen->frames, "frames to generate, at the clip's rate (with MODEL)")
      ->check(CLI::PositiveNumber);
  generate
      ->add_option("-o,--output", gen->out,
                   "OUT.amc or OUT.bvh: the seed frames followed by the new ones (a rig's seed: OUT.bvh in its rig)")
      ->required();
  registry.commands.emplace_back(generate, [gen] { return run_torch_command("generate", *gen); });

  auto r = std::make_shared<RepairArgs>();
  CLI::App* rp = app.add_subcommand("repair", "Fill missing joint data in a clip (AMC, or a BVH of any mapped rig)");
  rp->add_option("MODEL", r->model, "generator model of the clip's style")->required();
  rp->add_option("IN", r->in, "the clip")->required();
  rp->add_option("--asf", r->asf, "skeleton of an AMC; for a rig, the ASF to retarget onto (default: the model's)");
  add_clip_options(rp, &r->input);
  rp->add_option("--missing", r->missing, "bones (model bones or rig joints) whose data is missing, comma-separated")
      ->required();
  rp->add_option("--frames", r->frames, "A-B: AMC frame numbers (1-based, inclusive) of the gap")->required();
  rp->add_option("--method", r->method, "model (default), or the linear / cubic interpolation baselines")
      ->check(CLI::IsMember({"model", "linear", "cubic"}));
  rp->add_option("-o,--output", r->out, "OUT.amc or OUT.bvh")->required();
  registry.commands.emplace_back(rp, [r] { return run_torch_command("repair", *r); });

  auto ra = std::make_shared<RunArgs>();
  CLI::App* run =
      app.add_subcommand("run", "Recognise a clip's style, then continue it in that style (the paper's Fig. 1)");
  run->add_option("CLIP", ra->clip, "the clip: an AMC, or a BVH of any mapped rig")->required();
  run->add_option("--asf", ra->asf,
                  "skeleton of an AMC (then no ASF is written beside an AMC output); for a rig, the ASF to retarget "
                  "onto (default: the discriminator's)");
  add_clip_options(run, &ra->input);
  run->add_option("--discriminator", ra->discriminator, "discriminator model or recognizer")->required();
  run->add_option("--bank", ra->bank, "folder of generator models")->required();
  run->add_option("--frames", ra->frames, "frames to generate")->required()->check(CLI::PositiveNumber);
  run->add_option("-o,--output", ra->out,
                  "OUT.amc or OUT.bvh: the clip followed by the new frames (and OUT.json); a rig's clip: OUT.bvh in "
                  "its own rig")
      ->required();
  run->add_option("--style", ra->style, "generate in this style even when the clip is not in the database");
  run->add_option("--rule", ra->rule,
                  "a discriminator model's rule: " + ra->rule + " (default) or paper (a recognizer has its own limits)")
      ->check(CLI::IsMember({"paper", "calibrated"}))
      ->each([ra](const std::string&) { ra->rule_given = true; });
  run->add_flag("--json", ra->json, "print one JSON object");
  registry.commands.emplace_back(run, [ra] { return run_torch_command("run", *ra); });
}

}  // namespace motiongen::cli
