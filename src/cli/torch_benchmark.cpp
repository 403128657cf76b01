// `motiongen eval benchmark cmu-mocap` (torch module): a benchmark model
// trained (or loaded), then the test split scored next to zero-velocity.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "cli/output.h"
#include "cli/torch_commands.h"
#include "motiongen/eval/benchmark_selection.h"
#include "motiongen/eval/generator_benchmark.h"
#include "motiongen/generator/generator.h"
#include "motiongen/mocap/dataset.h"
#include "motiongen/mocap/error.h"

namespace motiongen::cli {
namespace {

// The benchmark recipe of --arch with the options given.
eval::BenchmarkModelSettings benchmark_settings(const CmuBenchmarkArgs& a) {
  eval::BenchmarkModelSettings settings = eval::benchmark_model_settings(generator::preset_from_name(a.arch));
  generator::Settings& s = settings.generator;
  if (a.layers > 0) s.layers = a.layers;
  if (a.hidden > 0) s.hidden = a.hidden;
  if (a.window > 0) s.window = a.window;
  if (a.dropout >= 0) s.dropout = a.dropout;
  s.epochs = a.epochs;
  s.batch = a.batch;
  s.lr = a.lr;
  s.seed = a.seed;
  s.threads = a.threads;
  s.max_minutes = a.max_minutes;
  s.window_stride = a.window_stride;
  s.uniform_scale = a.norm == "uniform";
  s.zero_init_output = a.zero_init;
  s.loss = generator::loss_from_name(a.loss);
  s.velocity_loss = a.velocity_loss;
  if (!a.dct_input.empty()) s.dct_absolute = a.dct_input == "absolute";
  if (a.short_context >= 0) s.short_context = a.short_context;
  settings.velocity_inputs = a.velocity_inputs;
  settings.max_train_files = a.max_train_files;
  settings.clamp_margin = a.no_clamp ? std::numeric_limits<double>::infinity() : a.clamp_margin;
  s.distributed = a.distributed.settings();
  return settings;
}

// --select: the candidates scored on the carved validation files (progress
// on stderr), and the chosen recipe with the run's budget, seed and threads.
eval::BenchmarkModelSettings select_settings(const CmuBenchmarkArgs& a, eval::BenchmarkSelection* selection) {
  eval::BenchmarkSelectionSettings sel;
  sel.candidate_minutes = a.candidate_minutes;
  sel.window_stride = a.val_stride;
  std::vector<eval::BenchmarkCandidate> candidates = eval::default_benchmark_candidates();
  for (eval::BenchmarkCandidate& c : candidates) {
    c.settings.generator.seed = a.seed;
    c.settings.generator.threads = a.threads;
    c.settings.generator.epochs = a.epochs;
    c.settings.generator.window_stride = a.window_stride;
    c.settings.max_train_files = a.max_train_files;
  }
  std::fprintf(stderr, "select: %zu candidates, %.3g minutes each, on validation files carved from the train split\n",
               candidates.size(), sel.candidate_minutes);
  *selection = eval::select_benchmark_model(
      a.data, candidates, sel, [&sel](const eval::CandidateScore& c, int index, int count) {
        const double m = sel.clamp_margins[static_cast<std::size_t>(c.best_margin)];
        std::fprintf(stderr, "select %d/%d: %-20s val %.4f (clamp %s)  %d epochs in %.0f s\n", index + 1, count,
                     c.name.c_str(), c.mean[static_cast<std::size_t>(c.best_margin)],
                     std::isfinite(m) ? number_text(m).c_str() : "none", c.epochs, c.train_seconds);
      });
  eval::BenchmarkModelSettings s = selection->chosen_settings();
  s.generator.max_minutes = a.max_minutes;
  std::fprintf(stderr, "select: chose %s; training it for %.3g minutes on the whole train split\n",
               selection->candidates[static_cast<std::size_t>(selection->chosen)].name.c_str(), a.max_minutes);
  return s;
}

// A saved model is reused only for the settings that made it.
void check_saved_settings(const generator::Settings& saved, const generator::Settings& asked, const std::string& path) {
  std::string diff;
  auto check = [&](const char* name, const std::string& saved_value, const std::string& asked_value) {
    if (saved_value != asked_value)
      diff += std::string(diff.empty() ? "" : ", ") + name + " " + saved_value + " (asked " + asked_value + ")";
  };
  auto norm = [](const generator::Settings& s) { return s.uniform_scale ? "uniform" : "minmax"; };
  check("--arch", generator::arch_name(saved.arch), generator::arch_name(asked.arch));
  check("--layers", std::to_string(saved.layers), std::to_string(asked.layers));
  check("--hidden", std::to_string(saved.hidden), std::to_string(asked.hidden));
  check("--window", std::to_string(saved.window), std::to_string(asked.window));
  check("--loss", generator::loss_name(saved.loss), generator::loss_name(asked.loss));
  check("--velocity-loss", number_text(saved.velocity_loss), number_text(asked.velocity_loss));
  check("--short-context", number_text(saved.short_context), number_text(asked.short_context));
  check("--dct-input", saved.dct_absolute ? "absolute" : "relative", asked.dct_absolute ? "absolute" : "relative");
  check("--seed", std::to_string(saved.seed), std::to_string(asked.seed));
  check("--batch", std::to_string(saved.batch), std::to_string(asked.batch));
  check("--window-stride", std::to_string(saved.window_stride), std::to_string(asked.window_stride));
  check("--norm", norm(saved), norm(asked));
  if (!diff.empty())
    throw Error("the saved model was trained with other settings: " + diff + "; delete it or use another --out", path);
}

// Trains the model (saved as `saved` unless ""), filling `info` with what training did.
generator::Model train_model(const CmuBenchmarkArgs& a, eval::BenchmarkModelSettings settings, const std::string& saved,
                             nlohmann::json& info) {
  const eval::BenchmarkSeries series = eval::load_benchmark_series(a.data, settings);
  if (!saved.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(a.out, ec);
    if (ec) throw Error("cannot create the folder: " + ec.message(), a.out);
    settings.generator.checkpoint = saved + ".ckpt";
  }
  generator::keep_training_buffers_resident();
  generator::TrainReport rep;
  const bool log = a.log || stderr_is_terminal();
  generator::Model model =
      eval::train_benchmark_model(series, settings, &rep, [log](const generator::EpochReport& e, int total) {
        if (log)
          std::fprintf(stderr, "epoch %d/%d  loss %.6f  val %.6f  %.0f s\n", e.epoch, total, e.train_loss, e.val_loss,
                       e.seconds);
      });
  if (!saved.empty()) model.save(saved);
  const auto& best = rep.epochs[static_cast<std::size_t>(rep.best_epoch - 1)];
  info["file"] = saved.empty() ? nlohmann::json(nullptr) : nlohmann::json(saved);
  info["trained_in_this_run"] = true;
  info["train_files"] = series.files;
  info["val_files"] = rep.val_clips;
  info["train_windows"] = rep.train_windows;
  info["val_windows"] = rep.val_windows;
  info["epochs_run"] = rep.epochs.size();
  info["best_epoch"] = rep.best_epoch;
  info["best_val_loss"] = best.val_loss;
  info["train_seconds"] = rep.epochs.back().seconds;
  info["stopped_by_budget"] = rep.stopped_by_budget;
  info["world_size"] = rep.world_size;
  info["global_batch"] = rep.global_batch;
  info["steps"] = rep.steps;
  info["step_seconds"] = rep.step_seconds;
  info["allreduce_seconds"] = rep.allreduce_seconds;
  return model;
}

void describe_model(const generator::Model& model, nlohmann::json& info) {
  const generator::Settings& s = model.settings();
  info["arch"] = generator::arch_name(s.arch);
  info["layers"] = s.layers;
  info["hidden"] = s.hidden;
  info["dropout"] = s.dropout;
  info["window"] = s.window;
  info["loss"] = generator::loss_name(s.loss);
  info["velocity_loss"] = s.velocity_loss;
  info["short_context"] = s.short_context;
  if (s.arch == generator::Arch::dct) info["dct_input"] = s.dct_absolute ? "absolute" : "relative";
  info["rollout"] = s.rollout;
  info["lr"] = s.lr;
  info["batch"] = s.batch;
  info["window_stride"] = s.window_stride;
  info["norm"] = s.uniform_scale ? "uniform" : "minmax";
  info["zero_init_output"] = s.zero_init_output;
  info["seed"] = s.seed;
  info["features"] = model.feature_names().size();
}

}  // namespace

// --curve: the recipe's learning curve on the carved validation files (the
// test split is not read).
int run_learning_curve(const CmuBenchmarkArgs& a) {
  std::vector<double> minutes;
  for (const std::string& m : split_list(a.curve)) minutes.push_back(parse_number(m, "--curve"));
  eval::BenchmarkSelectionSettings sel;
  sel.window_stride = a.val_stride;
  const eval::BenchmarkModelSettings settings = benchmark_settings(a);
  const generator::Settings& g = settings.generator;
  const std::string name = generator::arch_name(g.arch) + " " + std::to_string(g.layers) +
                           (g.arch == generator::Arch::dct ? " blocks" : "x" + std::to_string(g.hidden)) + ", window " +
                           std::to_string(g.window) +
                           (g.arch == generator::Arch::dct && g.dct_absolute ? ", absolute inputs" : "");
  const eval::LearningCurve curve =
      eval::benchmark_learning_curve(a.data, {name, settings}, minutes, sel, [&a](const eval::CurvePoint& p) {
        if (a.log || stderr_is_terminal())
          std::fprintf(stderr, "curve: %.3g min, %d epochs, val %.4f\n", p.minutes, p.epochs, p.mean);
      });
  if (a.json) {
    std::printf("%s\n", eval::learning_curve_json(curve).c_str());
    return 0;
  }
  std::printf("learning curve of %s on %zu validation files (Euler error, mean over the validation actions)\n",
              name.c_str(), curve.val_files.size());
  std::printf("%8s %7s  %s\n", "minutes", "epochs", "80 160 320 400 560 1000 ms   mean");
  for (const eval::CurvePoint& p : curve.points) {
    std::printf("%8.3g %7d ", p.minutes, p.epochs);
    for (double e : p.val_euler) std::printf(" %.3f", e);
    std::printf("   %.3f\n", p.mean);
  }
  return 0;
}

int run_benchmark_cmu_mocap(const CmuBenchmarkArgs& a) {
  const bool spread = a.distributed.world_size > 1;
  if (spread && (a.select || !a.curve.empty() || !a.model.empty()))
    throw Error("--world-size above 1 trains the benchmark model itself: not with --select, --curve or --model");
  if (!a.curve.empty()) return run_learning_curve(a);
  eval::check_test_split(a.data);
  eval::BenchmarkSelection selection;
  const eval::BenchmarkModelSettings settings = a.select ? select_settings(a, &selection) : benchmark_settings(a);
  const std::string saved = a.out.empty() ? "" : a.out + "/cmu_mocap.gen";
  nlohmann::json info;
  generator::Model model;
  std::error_code ec;
  // (a data-parallel run trains: each rank would decide on its own host's file)
  if (!a.model.empty() || (!spread && !saved.empty() && std::filesystem::exists(saved, ec))) {
    const std::string path = a.model.empty() ? saved : a.model;
    model = generator::Model::load(path);
    if (a.model.empty()) {
      check_saved_settings(model.settings(), settings.generator, path);
      std::fprintf(stderr, "motiongen: reusing %s (delete it to train again)\n", path.c_str());
    }
    info["file"] = path;
    info["trained_in_this_run"] = false;
  } else {
    model = train_model(a, settings, a.distributed.rank == 0 ? saved : "", info);
  }
  if (a.distributed.rank != 0) {  // rank 0 scores and writes
    std::printf("rank %d of %d: trained in step with rank 0 (which scores the model and writes it)\n",
                a.distributed.rank, a.distributed.world_size);
    return 0;
  }
  describe_model(model, info);
  const std::vector<eval::BenchmarkChannel> channels = eval::channels_of(model, a.model.empty() ? saved : a.model);
  info["velocity_inputs"] =
      std::any_of(channels.begin(), channels.end(), [](const eval::BenchmarkChannel& c) { return c.velocity; });
  info["clamp_margin"] =
      std::isfinite(settings.clamp_margin) ? nlohmann::json(settings.clamp_margin) : nlohmann::json(nullptr);
  if (a.select) info["selection"] = nlohmann::json::parse(eval::selection_json(selection));
  const eval::Predictor predict = eval::benchmark_predictor(model, channels, static_cast<float>(settings.clamp_margin));
  const auto t0 = std::chrono::steady_clock::now();
  const eval::BenchmarkTable table = eval::run_benchmark(a.data, predict);
  info["score_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (a.json) {
    std::printf("%s\n", eval::benchmark_json(table, info.dump()).c_str());
    return 0;
  }
  const generator::Settings& s = model.settings();
  char label[64];
  std::snprintf(label, sizeof label, "%s %dx%d", generator::arch_name(s.arch).c_str(), s.layers, s.hidden);
  std::printf("%s", eval::benchmark_text(table, label).c_str());
  if (info.value("trained_in_this_run", false))
    std::printf("model: %s %dx%d, %d epochs in %.0f s (best %d%s), %d training windows from %zu files%s%s\n",
                generator::arch_name(s.arch).c_str(), s.layers, s.hidden, info["epochs_run"].get<int>(),
                info["train_seconds"].get<double>(), info["best_epoch"].get<int>(),
                info["stopped_by_budget"].get<bool>() ? ", stopped by --max-minutes" : "",
                info["train_windows"].get<int>(), info["train_files"].get<std::size_t>(),
                saved.empty() ? "" : "; wrote ", saved.c_str());
  else
    std::printf("model: %s (loaded)\n", info["file"].get<std::string>().c_str());
  return 0;
}

}  // namespace motiongen::cli
