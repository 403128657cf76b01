// `motiongen generator train` and `motiongen generate`.
#include <algorithm>
#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "generator/generator.h"
#include "mocap/amc.h"
#include "mocap/asf.h"
#include "mocap/bvh.h"
#include "mocap/convert.h"
#include "mocap/dataset.h"
#include "mocap/error.h"
#include "mocap/io.h"
#include "mocap/manifest.h"
#include "mocap/motion_file.h"

namespace motiongen::cli {
namespace {

namespace g = generator;

struct TrainArgs {
  std::string manifest, style, out, root, subjects, exclude, trials, arch = "residual";
  int layers = 2, hidden = 240, window = 0, epochs = 30, batch = 32, threads = 2;
  double dropout = 0.5, lr = 1e-3, weight_decay = 1e-5, max_minutes = 0;
  unsigned seed = 1;
};

int run_train(const TrainArgs& a) {
  const Manifest m = load_manifest(a.manifest);
  DatasetFilter f;
  f.styles = {a.style};
  f.subjects = split_list(a.subjects);
  f.exclude_subjects = split_list(a.exclude);
  const auto trials = split_list(a.trials);
  const std::string root = a.root.empty() ? m.root : a.root;
  std::vector<g::TrainingClip> clips;
  for (auto& c : load_dataset(m, root, f)) {
    const std::string id = c.row->subject + "_" + c.row->trial;
    if (!trials.empty() && std::find(trials.begin(), trials.end(), id) == trials.end()) continue;
    clips.push_back({id, std::move(c.clip)});
  }
  if (clips.empty()) throw Error("no AMC clip of style '" + a.style + "' matches", a.manifest);
  g::Settings s = a.arch == "paper" ? g::Settings::paper() : g::Settings{};
  s.layers = a.layers;
  s.hidden = a.hidden;
  s.dropout = a.dropout;
  if (a.window > 0) s.window = a.window;
  s.epochs = a.epochs;
  s.batch = a.batch;
  s.lr = a.lr;
  s.weight_decay = a.weight_decay;
  s.seed = a.seed;
  s.threads = a.threads;
  s.max_minutes = a.max_minutes;
  g::TrainReport rep;
  const bool tty = stderr_is_terminal();
  const g::Model model = g::train(clips, a.style, s, &rep, [tty](const g::EpochReport& e, int total) {
    if (!tty) return;
    const double eta = e.seconds / e.epoch * (total - e.epoch);
    const int width = 30, done = width * e.epoch / total;
    std::fprintf(stderr, "\r[%.*s%*s] epoch %d/%d  loss %.5f  val %.5f  ETA %.0f s   ", done,
                 "##############################", width - done, "", e.epoch, total, e.train_loss, e.val_loss, eta);
    if (e.epoch == total) std::fprintf(stderr, "\n");
  });
  model.save(a.out);
  std::printf("style %s: %zu clips (%zu for validation), %d training windows, %s arch %dx%d, window %d frames\n",
              a.style.c_str(), clips.size(), rep.val_clips.size(), rep.train_windows, g::arch_name(s.arch).c_str(),
              s.layers, s.hidden, s.window);
  const auto& best = rep.epochs[static_cast<std::size_t>(rep.best_epoch - 1)];
  std::printf("best epoch %d of %zu: train loss %.6f, validation loss %.6f%s\n", rep.best_epoch, rep.epochs.size(),
              best.train_loss, best.val_loss, rep.stopped_by_budget ? " (stopped by --max-minutes)" : "");
  std::printf("wrote %s\n", a.out.c_str());
  return 0;
}

struct GenerateArgs {
  std::string model, seed, asf, out;
  int seed_frames = 0, frames = 0;
};

int run_generate(const GenerateArgs& a) {
  const std::string ext = extension_of(a.out);
  if (ext != "amc" && ext != "bvh") throw Error("output must end in .amc or .bvh", a.out);
  const g::Model model = g::Model::load(a.model);
  LoadOptions opt;
  if (!a.asf.empty()) opt.asf = a.asf;
  Clip seed = load_motion(a.seed, opt);
  if (seed.skeleton()->convention() != Convention::acclaim) throw Error("the seed clip must be an AMC", a.seed);
  if (a.seed_frames > 0) {
    if (a.seed_frames > seed.frames())
      throw Error("--seed-frames " + std::to_string(a.seed_frames) + " exceeds the clip's " + std::to_string(seed.frames()) + " frames", a.seed);
    std::vector<float> d(seed.row(0), seed.row(a.seed_frames));
    seed = Clip(seed.skeleton(), seed.channel_names(), seed.fps(), std::move(d), seed.angle_unit());
  }
  const Clip gen = model.generate(seed, a.frames);
  std::vector<float> all = seed.data();
  all.insert(all.end(), gen.data().begin(), gen.data().end());
  const Clip out(seed.skeleton(), seed.channel_names(), seed.fps(), std::move(all), seed.angle_unit());
  std::vector<std::pair<std::string, std::string>> files;
  if (ext == "bvh") {
    files.emplace_back(a.out, write_bvh(acclaim_to_bvh(out)));
  } else {
    files.emplace_back(a.out, write_amc(out));
    if (a.asf.empty()) files.emplace_back(replace_extension(a.out, "asf"), write_asf(*out.skeleton()));
  }
  write_files_atomic(files);
  std::printf("wrote %s (%d seed frames + %d generated, %s, %g fps)\n", a.out.c_str(), seed.frames(), gen.frames(),
              model.style().c_str(), out.fps());
  if (files.size() > 1) std::printf("wrote %s (skeleton)\n", files[1].first.c_str());
  return 0;
}

}  // namespace

void add_generator(CLI::App& app, Registry& registry) {
  CLI::App* group = app.add_subcommand("generator", "Train the per-style motion generator");
  group->require_subcommand(1);
  auto t = std::make_shared<TrainArgs>();
  CLI::App* train = group->add_subcommand("train", "Train one style's model from a manifest");
  train->add_option("--manifest", t->manifest, "MANIFEST.tsv")->required();
  train->add_option("--style", t->style, "the style (exact `style` column value)")->required();
  train->add_option("-o,--output", t->out, "model file to write")->required();
  train->add_option("--root", t->root, "folder the manifest paths are relative to (default: the manifest's)");
  train->add_option("--subjects", t->subjects, "only these subjects");
  train->add_option("--exclude-subjects", t->exclude, "leave these subjects out");
  train->add_option("--trials", t->trials, "only these trials (e.g. 91_10,91_27)");
  train->add_option("--arch", t->arch, "residual (default, measured best) or paper")->check(CLI::IsMember({"paper", "residual"}));
  train->add_option("--layers", t->layers, "GRU layers (default 2)")->check(CLI::PositiveNumber);
  train->add_option("--hidden", t->hidden, "GRU units (default 240)")->check(CLI::PositiveNumber);
  train->add_option("--dropout", t->dropout, "dropout on the GRU outputs (default 0.5)");
  train->add_option("--window", t->window, "input frames at the clip's rate (default: 60 residual, 240 paper)");
  train->add_option("--epochs", t->epochs, "epochs (default 30)")->check(CLI::PositiveNumber);
  train->add_option("--batch", t->batch, "batch size (default 32)")->check(CLI::PositiveNumber);
  train->add_option("--lr", t->lr, "Adam learning rate (default 1e-3)");
  train->add_option("--weight-decay", t->weight_decay, "weight decay (default 1e-5)");
  train->add_option("--seed", t->seed, "random seed (default 1)");
  train->add_option("--threads", t->threads, "torch threads (default 2)")->check(CLI::PositiveNumber);
  train->add_option("--max-minutes", t->max_minutes, "time budget; stops after the epoch that passes it");
  registry.commands.emplace_back(train, [t] { return run_train(*t); });

  auto gen = std::make_shared<GenerateArgs>();
  CLI::App* g = app.add_subcommand("generate", "Continue a clip in a model's style for any number of frames");
  g->add_option("MODEL", gen->model, "generator model")->required();
  g->add_option("--seed-clip", gen->seed, "AMC clip to continue")->required();
  g->add_option("--asf", gen->asf, "skeleton of the seed clip (then no ASF is written beside an AMC output)");
  g->add_option("--seed-frames", gen->seed_frames, "use the first N frames of the seed clip (default: all)");
  g->add_option("--frames", gen->frames, "frames to generate, at the clip's rate")->required()->check(CLI::PositiveNumber);
  g->add_option("-o,--output", gen->out, "OUT.amc or OUT.bvh: the seed frames followed by the new ones")->required();
  registry.commands.emplace_back(g, [gen] { return run_generate(*gen); });
}

}  // namespace motiongen::cli
