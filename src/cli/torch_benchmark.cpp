// `motiongen eval benchmark cmu-mocap` (torch module): a benchmark model
// trained (or loaded), then the test split scored next to zero-velocity.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "cli/output.h"
#include "cli/torch_commands.h"
#include "motiongen/eval/generator_benchmark.h"
#include "motiongen/generator/generator.h"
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
  settings.velocity_inputs = a.velocity_inputs;
  settings.max_train_files = a.max_train_files;
  settings.clamp_margin = a.no_clamp ? std::numeric_limits<double>::infinity() : a.clamp_margin;
  return settings;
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
  return model;
}

void describe_model(const generator::Model& model, nlohmann::json& info) {
  const generator::Settings& s = model.settings();
  info["arch"] = generator::arch_name(s.arch);
  info["layers"] = s.layers;
  info["hidden"] = s.hidden;
  info["dropout"] = s.dropout;
  info["window"] = s.window;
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

int run_benchmark_cmu_mocap(const CmuBenchmarkArgs& a) {
  eval::check_test_split(a.data);
  const eval::BenchmarkModelSettings settings = benchmark_settings(a);
  const std::string saved = a.out.empty() ? "" : a.out + "/cmu_mocap.gen";
  nlohmann::json info;
  generator::Model model;
  std::error_code ec;
  if (!a.model.empty() || (!saved.empty() && std::filesystem::exists(saved, ec))) {
    const std::string path = a.model.empty() ? saved : a.model;
    model = generator::Model::load(path);
    if (a.model.empty()) {
      check_saved_settings(model.settings(), settings.generator, path);
      std::fprintf(stderr, "motiongen: reusing %s (delete it to train again)\n", path.c_str());
    }
    info["file"] = path;
    info["trained_in_this_run"] = false;
  } else {
    model = train_model(a, settings, saved, info);
  }
  describe_model(model, info);
  const std::vector<eval::BenchmarkChannel> channels = eval::channels_of(model, a.model.empty() ? saved : a.model);
  info["velocity_inputs"] =
      std::any_of(channels.begin(), channels.end(), [](const eval::BenchmarkChannel& c) { return c.velocity; });
  info["clamp_margin"] = a.no_clamp ? nlohmann::json(nullptr) : nlohmann::json(a.clamp_margin);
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
