// `motiongen generator train` (torch module): a style's clips from the
// manifest, the arch's preset with the options given, one model file.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli/output.h"
#include "cli/torch_commands.h"
#include "motiongen/generator/generator.h"
#include "motiongen/mocap/dataset.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/manifest.h"
#include "motiongen/retarget/rig_clip.h"

namespace motiongen::cli {
namespace {

// The preset of --arch with the options given on top (sentinels: the preset's value).
generator::Settings train_settings(const TrainArgs& a) {
  generator::Settings s = generator::Settings::preset(generator::preset_from_name(a.arch));
  if (a.layers > 0) s.layers = a.layers;
  if (a.hidden > 0) s.hidden = a.hidden;
  if (a.dropout >= 0) s.dropout = a.dropout;
  if (a.window > 0) s.window = a.window;
  s.epochs = a.epochs;
  s.batch = a.batch;
  s.lr = a.lr;
  s.weight_decay = a.weight_decay;
  s.seed = a.seed;
  s.threads = a.threads;
  s.max_minutes = a.max_minutes;
  if (a.rollout != generator::Settings::kAutoRollout) s.rollout = a.rollout;
  if (a.rate_step > 0) s.rate_step = a.rate_step;
  if (a.relative_mean >= 0) s.relative_to_seed_mean = a.relative_mean != 0;
  if (a.clip_grad >= 0) s.clip_grad = a.clip_grad;
  if (!a.root_frame.empty()) s.root = generator::root_frame_from_name(a.root_frame);
  if (a.mirror >= 0) s.mirror = a.mirror != 0;
  if (a.heading_seconds > 0) s.heading_seconds = a.heading_seconds;
  if (a.ema >= 0) s.ema = a.ema;
  if (!a.loss.empty()) s.loss = generator::loss_from_name(a.loss);
  if (a.velocity_loss >= 0) s.velocity_loss = a.velocity_loss;
  if (!a.dct_input.empty()) s.dct_absolute = a.dct_input == "absolute";
  if (a.short_context >= 0) s.short_context = a.short_context;
  if (a.heading_seconds > 0 && s.root != generator::RootFrame::heading)
    throw Error("--heading-seconds needs --root-frame heading");
  if (!a.tempo.empty()) {
    s.tempo.clear();
    for (const std::string& t : split_list(a.tempo)) s.tempo.push_back(parse_number(t, "--tempo"));
  }
  s.checkpoint = a.out + ".ckpt";
  s.distributed = a.distributed.settings();
  return s;
}

// A progress bar on a terminal.
void show_progress(const generator::EpochReport& e, int total) {
  const double eta = e.seconds / e.epoch * (total - e.epoch);
  const int width = 30, done = width * e.epoch / total;
  std::fprintf(stderr, "\r[%.*s%*s] epoch %d/%d  loss %.5f  val %.5f  ETA %.0f s   ", done,
               "##############################", width - done, "", e.epoch, total, e.train_loss, e.val_loss, eta);
  if (e.epoch == total) std::fprintf(stderr, "\n");
}

// The process's peak resident memory (VmHWM), 0 when unknown.
double peak_memory_mib() {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return 0;
  char line[256];
  double kib = 0;
  while (std::fgets(line, sizeof line, f))
    if (std::sscanf(line, "VmHWM: %lf kB", &kib) == 1) break;
  std::fclose(f);
  return kib / 1024;
}

}  // namespace

int run_generator_train(const TrainArgs& a) {
  const Manifest m = load_manifest(a.manifest);
  DatasetFilter f;
  f.styles = {a.style};
  f.subjects = split_list(a.subjects);
  f.exclude_subjects = split_list(a.exclude);
  f.trials = split_list(a.trials);
  const std::string root = a.root.empty() ? m.root : a.root;
  f.with_bvh = true;  // rows of other rigs, carried onto the AMC rows' skeleton
  const generator::Settings s = train_settings(a);
  generator::keep_training_buffers_resident();
  generator::TrainReport rep;
  const bool lead = s.distributed.rank == 0;  // of a data-parallel run: the one that writes
  const bool tty = lead && stderr_is_terminal();
  const generator::Progress progress = [tty](const generator::EpochReport& e, int total) {
    if (tty) show_progress(e, total);
  };
  std::size_t clip_count = 0;
  generator::Model model;
  if (a.max_memory > 0) {  // streamed: each row read when training needs it
    const std::vector<const ManifestRow*> rows = select_rows(m, f);
    if (rows.empty()) throw Error("no AMC or BVH clip of style '" + a.style + "' matches", a.manifest);
    auto skeletons = std::make_shared<SkeletonCache>();
    std::shared_ptr<const Skeleton> model_skeleton;
    for (const ManifestRow* row : rows)
      if (extension_of(row->path) == "amc") {
        model_skeleton = load_row(*row, root, *skeletons).skeleton();
        break;
      }
    // A row as load_dataset + onto_model give it, at the first row's rate.
    auto read = [=](const ManifestRow* row, double fps) {
      std::vector<DatasetClip> one;
      one.push_back({row, load_row(*row, root, *skeletons)});
      retarget::onto_model(one, model_skeleton);
      if (fps > 0 && std::abs(one[0].clip.fps() - fps) > 1e-6) one[0].clip = resample(one[0].clip, fps);
      return std::move(one[0].clip);
    };
    const double fps = read(rows.front(), 0).fps();
    std::vector<generator::ClipSource> sources;
    for (const ManifestRow* row : rows)
      sources.push_back({trial_id(*row), [read, row, fps] { return read(row, fps); }});
    clip_count = sources.size();
    model = generator::train_streamed(sources, a.style, s, a.max_memory, &rep, progress, a.resume);
  } else {
    std::vector<generator::TrainingClip> clips;
    std::vector<DatasetClip> rows = load_dataset(m, root, f);
    retarget::onto_model(rows);
    for (auto& c : rows) {  // a rig's clip at another rate: resampled to the first clip's
      if (std::abs(c.clip.fps() - rows.front().clip.fps()) > 1e-6) c.clip = resample(c.clip, rows.front().clip.fps());
      clips.push_back({trial_id(*c.row), std::move(c.clip)});
    }
    if (clips.empty()) throw Error("no AMC or BVH clip of style '" + a.style + "' matches", a.manifest);
    clip_count = clips.size();
    model = generator::train(clips, a.style, s, &rep, progress, a.resume);
  }
  const double steps_per_second = rep.step_seconds > 0 ? static_cast<double>(rep.steps) / rep.step_seconds : 0;
  if (!lead) {
    std::printf(
        "rank %d of %d: %ld steps in step with rank 0, %.2f steps/s, all-reduce %.0f%% of step time (rank 0 "
        "writes the model)\n",
        s.distributed.rank, rep.world_size, rep.steps, steps_per_second,
        rep.step_seconds > 0 ? 100 * rep.allreduce_seconds / rep.step_seconds : 0.0);
    return 0;
  }
  model.save(a.out);
  std::string val;
  for (const std::string& v : rep.val_clips) val += (val.empty() ? ": " : ", ") + v;
  std::printf(
      "style %s: %zu clips (%zu for validation%s), %d training windows, %s arch %dx%d, window %d frames, "
      "rollout %d, rate step %d, %s, clip %g, root frame %s, tempo %s%s\n",
      a.style.c_str(), clip_count, rep.val_clips.size(), val.c_str(), rep.train_windows,
      generator::arch_name(s.arch).c_str(), s.layers, s.hidden, s.window, rep.rollout, s.rate_step,
      s.relative_to_seed_mean ? "relative to the window mean" : "absolute", s.clip_grad,
      generator::root_frame_name(s.root).c_str(), nlohmann::json(s.tempo).dump().c_str(),
      s.mirror ? ", mirrored copies" : "");
  const auto& best = rep.epochs[static_cast<std::size_t>(rep.best_epoch - 1)];
  if (!a.resume.empty()) std::printf("resumed from epoch %d (%s)\n", rep.resumed_epoch, a.resume.c_str());
  std::string budget;
  if (rep.stopped_by_budget) {
    budget = " (stopped by --max-minutes";
    if (rep.last_epoch_batches < rep.batches_per_epoch)
      budget += " after " + std::to_string(rep.last_epoch_batches) + " of the last epoch's " +
                std::to_string(rep.batches_per_epoch) + " batches";
    budget += ")";
  }
  std::printf("best epoch %d of %zu: train loss %.6f, validation loss %.6f%s\n", rep.best_epoch, rep.epochs.size(),
              best.train_loss, best.val_loss, budget.c_str());
  std::printf("steps %ld, %.2f steps/s, global batch %d", rep.steps, steps_per_second, rep.global_batch);
  if (rep.world_size > 1)
    std::printf(" (%d ranks x %d), all-reduce %.1f%% of step time (%.2f ms per step)", rep.world_size, s.batch,
                rep.step_seconds > 0 ? 100 * rep.allreduce_seconds / rep.step_seconds : 0.0,
                rep.steps > 0 ? 1000 * rep.allreduce_seconds / static_cast<double>(rep.steps) : 0.0);
  std::printf("\n");
  std::printf(
      "memory: %ld feature frames, %.1f MiB of features held (%.0f MiB per million frames), peak %.0f MiB",
      rep.feature_frames, rep.feature_bytes / (1 << 20),
      rep.feature_frames > 0 ? rep.feature_bytes / (1 << 20) * 1e6 / static_cast<double>(rep.feature_frames) : 0,
      peak_memory_mib());
  if (a.max_memory > 0)
    std::printf("; streamed under --max-memory %g GB, %d training chunks", a.max_memory, rep.chunks);
  std::printf("\n");
  std::printf("wrote %s (checkpoint of the last epoch: %s)\n", a.out.c_str(), s.checkpoint.c_str());
  return 0;
}

}  // namespace motiongen::cli
