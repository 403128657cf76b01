// `motiongen generator train` and `motiongen generate`.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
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
  std::string manifest, style, out, root, subjects, exclude, trials, arch = "residual", resume;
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
  s.checkpoint = a.out + ".ckpt";
  g::TrainReport rep;
  const bool tty = stderr_is_terminal();
  const g::Model model = g::train(clips, a.style, s, &rep, [tty](const g::EpochReport& e, int total) {
    if (!tty) return;
    const double eta = e.seconds / e.epoch * (total - e.epoch);
    const int width = 30, done = width * e.epoch / total;
    std::fprintf(stderr, "\r[%.*s%*s] epoch %d/%d  loss %.5f  val %.5f  ETA %.0f s   ", done,
                 "##############################", width - done, "", e.epoch, total, e.train_loss, e.val_loss, eta);
    if (e.epoch == total) std::fprintf(stderr, "\n");
  }, a.resume);
  model.save(a.out);
  std::printf("style %s: %zu clips (%zu for validation), %d training windows, %s arch %dx%d, window %d frames\n",
              a.style.c_str(), clips.size(), rep.val_clips.size(), rep.train_windows, g::arch_name(s.arch).c_str(),
              s.layers, s.hidden, s.window);
  const auto& best = rep.epochs[static_cast<std::size_t>(rep.best_epoch - 1)];
  std::printf("best epoch %d of %zu: train loss %.6f, validation loss %.6f%s\n", rep.best_epoch, rep.epochs.size(),
              best.train_loss, best.val_loss, rep.stopped_by_budget ? " (stopped by --max-minutes)" : "");
  std::printf("wrote %s (checkpoint of the last epoch: %s)\n", a.out.c_str(), s.checkpoint.c_str());
  return 0;
}

struct GenerateArgs {
  std::string model, seed, asf, out, bank, styles;
  int seed_frames = 0, frames = 0;
};

// Writes a clip as AMC (with its ASF beside it unless `asf_given`) or BVH.
std::vector<std::string> write_motion(const Clip& out, const std::string& path, bool asf_given) {
  std::vector<std::pair<std::string, std::string>> files;
  if (extension_of(path) == "bvh") {
    files.emplace_back(path, write_bvh(acclaim_to_bvh(out)));
  } else {
    files.emplace_back(path, write_amc(out));
    if (!asf_given) files.emplace_back(replace_extension(path, "asf"), write_asf(*out.skeleton()));
  }
  write_files_atomic(files);
  std::vector<std::string> written;
  for (const auto& f : files) written.push_back(f.first);
  return written;
}

Clip load_seed(const std::string& path, const std::string& asf, int seed_frames) {
  LoadOptions opt;
  if (!asf.empty()) opt.asf = asf;
  Clip seed = load_motion(path, opt);
  if (seed.skeleton()->convention() != Convention::acclaim) throw Error("the seed clip must be an AMC", path);
  if (seed_frames > 0) {
    if (seed_frames > seed.frames())
      throw Error("--seed-frames " + std::to_string(seed_frames) + " exceeds the clip's " + std::to_string(seed.frames()) + " frames", path);
    std::vector<float> d(seed.row(0), seed.row(seed_frames));
    seed = Clip(seed.skeleton(), seed.channel_names(), seed.fps(), std::move(d), seed.angle_unit());
  }
  return seed;
}

int run_generate(const GenerateArgs& a) {
  const std::string ext = extension_of(a.out);
  if (ext != "amc" && ext != "bvh") throw Error("output must end in .amc or .bvh", a.out);
  if (a.model.empty() == a.bank.empty()) throw Error("give either MODEL or --bank DIR with --styles");
  const Clip seed = load_seed(a.seed, a.asf, a.seed_frames);
  Clip out;
  std::string what;
  if (!a.model.empty()) {
    if (a.frames <= 0) throw Error("--frames N is required with MODEL");
    const g::Model model = g::Model::load(a.model);
    out = g::generate_sequence(seed, {{&model, a.frames}});
    what = model.style();
  } else {
    if (a.styles.empty()) throw Error("--bank needs --styles STYLE:N,...");
    const g::Bank bank = g::load_bank(a.bank);
    std::vector<std::pair<const g::Model*, int>> parts;
    for (const std::string& item : split_list(a.styles)) {
      const std::size_t colon = item.rfind(':');
      const int n = colon == std::string::npos ? 0 : std::atoi(item.c_str() + colon + 1);
      if (colon == std::string::npos || n <= 0) throw Error("--styles takes STYLE:N items, not '" + item + "'");
      const std::string style = item.substr(0, colon);
      const g::Model* m = bank.find(style);
      if (!m) {
        std::string have;
        for (const auto& b : bank.models) have += (have.empty() ? "" : ", ") + b.style();
        throw Error("no model of style '" + style + "' in the bank (it has: " + have + ")", a.bank);
      }
      parts.emplace_back(m, n);
      what += (what.empty() ? "" : " -> ") + style + " " + std::to_string(n);
    }
    out = g::generate_sequence(seed, parts);
  }
  const auto written = write_motion(out, a.out, !a.asf.empty());
  std::printf("wrote %s (%d seed frames + %d generated, %s, %g fps)\n", a.out.c_str(), seed.frames(),
              out.frames() - seed.frames(), what.c_str(), out.fps());
  if (written.size() > 1) std::printf("wrote %s (skeleton)\n", written[1].c_str());
  return 0;
}

struct RepairArgs {
  std::string model, in, out, asf, missing, frames, method = "model";
};

int run_repair(const RepairArgs& a) {
  if (extension_of(a.out) != "amc" && extension_of(a.out) != "bvh") throw Error("output must end in .amc or .bvh", a.out);
  const Clip clip = load_seed(a.in, a.asf, 0);
  const std::size_t dash = a.frames.find('-');
  const int first = std::atoi(a.frames.c_str()), last = dash == std::string::npos ? 0 : std::atoi(a.frames.c_str() + dash + 1);
  if (dash == std::string::npos || first < 1 || last < first)
    throw Error("--frames takes A-B (AMC frame numbers, 1-based, inclusive), not '" + a.frames + "'");
  const auto bones = split_list(a.missing);
  if (bones.empty()) throw Error("--missing needs bone names, comma-separated");
  Clip out;
  if (a.method == "linear") out = g::repair_linear(clip, bones, first - 1, last - 1);
  else if (a.method == "cubic") out = g::repair_cubic(clip, bones, first - 1, last - 1);
  else out = g::repair(g::Model::load(a.model), clip, bones, first - 1, last - 1);
  write_motion(out, a.out, true);
  std::printf("wrote %s (%zu bones repaired over frames %d-%d, %s)\n", a.out.c_str(), bones.size(), first, last, a.method.c_str());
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
  train->add_option("--resume", t->resume, "continue from a checkpoint (OUT.ckpt is written after every epoch)");
  registry.commands.emplace_back(train, [t] { return run_train(*t); });

  auto gen = std::make_shared<GenerateArgs>();
  CLI::App* g = app.add_subcommand("generate", "Continue a clip in a style for any length, or splice styles from a bank");
  g->add_option("MODEL", gen->model, "generator model (or --bank)");
  g->add_option("--bank", gen->bank, "folder of generator models (each file's style is read from it)");
  g->add_option("--styles", gen->styles, "with --bank: STYLE:N,... new frames per style, in order");
  g->add_option("--seed-clip", gen->seed, "AMC clip to continue")->required();
  g->add_option("--asf", gen->asf, "skeleton of the seed clip (then no ASF is written beside an AMC output)");
  g->add_option("--seed-frames", gen->seed_frames, "use the first N frames of the seed clip (default: all)");
  g->add_option("--frames", gen->frames, "frames to generate, at the clip's rate (with MODEL)")->check(CLI::PositiveNumber);
  g->add_option("-o,--output", gen->out, "OUT.amc or OUT.bvh: the seed frames followed by the new ones")->required();
  registry.commands.emplace_back(g, [gen] { return run_generate(*gen); });

  auto r = std::make_shared<RepairArgs>();
  CLI::App* rp = app.add_subcommand("repair", "Fill missing joint data in an AMC clip");
  rp->add_option("MODEL", r->model, "generator model of the clip's style")->required();
  rp->add_option("IN", r->in, "the AMC clip")->required();
  rp->add_option("--asf", r->asf, "skeleton of the clip");
  rp->add_option("--missing", r->missing, "bones whose data is missing, comma-separated")->required();
  rp->add_option("--frames", r->frames, "A-B: AMC frame numbers (1-based, inclusive) of the gap")->required();
  rp->add_option("--method", r->method, "model (default), or the linear / cubic interpolation baselines")
      ->check(CLI::IsMember({"model", "linear", "cubic"}));
  rp->add_option("-o,--output", r->out, "OUT.amc or OUT.bvh")->required();
  registry.commands.emplace_back(rp, [r] { return run_repair(*r); });
}

}  // namespace motiongen::cli
