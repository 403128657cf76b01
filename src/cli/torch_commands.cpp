// The torch module: the commands that need libtorch, loaded by the motiongen
// executable with dlopen only when one of them runs (libtorch takes most of a
// second to load, which every other command is spared).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <map>

#include "cli/experiment_args.h"
#include "cli/output.h"
#include "cli/torch_args.h"
#include "discriminator/discriminator.h"
#include "eval/cmu_mocap.h"
#include "eval/generator_eval.h"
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

// A whole number or decimal given to `option` (throws Error for "10x", "").
double parse_number(const std::string& text, const std::string& option) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v)) throw Error(option + " takes numbers, not '" + text + "'");
  return v;
}


namespace g = generator;



int run_train(const TrainArgs& a) {
  const Manifest m = load_manifest(a.manifest);
  DatasetFilter f;
  f.styles = {a.style};
  f.subjects = split_list(a.subjects);
  f.exclude_subjects = split_list(a.exclude);
  f.trials = split_list(a.trials);
  const std::string root = a.root.empty() ? m.root : a.root;
  std::vector<g::TrainingClip> clips;
  for (auto& c : load_dataset(m, root, f)) clips.push_back({trial_id(*c.row), std::move(c.clip)});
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
  if (a.rollout > 0) {
    s.rollout = a.rollout;
  } else if (s.arch == g::Arch::residual) {
    // 50 model steps (1.67 s at 30 fps, the longest horizon of the goal runs)
    // measured best on walks and slow walks (40 before); fewer where the clips
    // are too short for it (CMU runs: 17), so that at least three quarters of
    // the clips give a training window.
    std::vector<int> room;
    const int step = a.rate_step > 0 ? a.rate_step : s.rate_step;
    const int win = std::max(1, (a.window > 0 ? a.window : s.window) / step);
    for (const auto& c : clips) room.push_back(c.clip.frames() / step - win);
    std::sort(room.begin(), room.end());
    s.rollout = std::clamp(room[room.size() / 4], 1, 50);
  }
  if (a.rate_step > 0) s.rate_step = a.rate_step;
  if (a.relative_mean >= 0) s.relative_to_seed_mean = a.relative_mean != 0;
  if (a.clip_grad >= 0) s.clip_grad = a.clip_grad;
  if (!a.root_frame.empty()) s.root = g::root_frame_from_name(a.root_frame);
  if (a.mirror >= 0) s.mirror = a.mirror != 0;
  if (a.heading_seconds > 0) s.heading_seconds = a.heading_seconds;
  if (a.ema >= 0) s.ema = a.ema;
  if (a.heading_seconds > 0 && s.root != g::RootFrame::heading) throw Error("--heading-seconds needs --root-frame heading");
  if (!a.tempo.empty()) {
    s.tempo.clear();
    for (const std::string& t : split_list(a.tempo)) s.tempo.push_back(parse_number(t, "--tempo"));
  }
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
  std::string val;
  for (const std::string& v : rep.val_clips) val += (val.empty() ? ": " : ", ") + v;
  std::printf("style %s: %zu clips (%zu for validation%s), %d training windows, %s arch %dx%d, window %d frames, "
              "rollout %d, rate step %d, %s, clip %g, root frame %s, tempo %s%s\n",
              a.style.c_str(), clips.size(), rep.val_clips.size(), val.c_str(), rep.train_windows, g::arch_name(s.arch).c_str(),
              s.layers, s.hidden, s.window, s.rollout, s.rate_step, s.relative_to_seed_mean ? "relative to the window mean" : "absolute",
              s.clip_grad, g::root_frame_name(s.root).c_str(), nlohmann::json(s.tempo).dump().c_str(),
              s.mirror ? ", mirrored copies" : "");
  const auto& best = rep.epochs[static_cast<std::size_t>(rep.best_epoch - 1)];
  std::printf("best epoch %d of %zu: train loss %.6f, validation loss %.6f%s\n", rep.best_epoch, rep.epochs.size(),
              best.train_loss, best.val_loss, rep.stopped_by_budget ? " (stopped by --max-minutes)" : "");
  std::printf("wrote %s (checkpoint of the last epoch: %s)\n", a.out.c_str(), s.checkpoint.c_str());
  return 0;
}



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
    seed = frame_range(seed, 0, seed_frames);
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

int run_eval_generator(const GenEvalArgs& a) {
  const generator::Model model = generator::Model::load(a.model);
  const Manifest m = load_manifest(a.manifest);
  DatasetFilter f;
  f.styles = {a.style};
  auto all = load_dataset(m, m.root, f);
  if (all.empty()) throw Error("no AMC clip of style '" + a.style + "'", a.manifest);
  const auto trials = split_list(a.trials);
  std::vector<DatasetClip> test, database;
  const auto db_trials = split_list(a.database);
  auto listed = [](const std::vector<std::string>& l, const ManifestRow& r) {
    return std::find(l.begin(), l.end(), trial_id(r)) != l.end();
  };
  for (const auto& c : all) {
    if (trials.empty() || listed(trials, *c.row)) test.push_back(c);
    // The nearest-neighbour baseline searches the training side: the listed
    // database trials, else every clip that is not a test clip (never the
    // clip being predicted, and never another held-out clip).
    if (!db_trials.empty() ? listed(db_trials, *c.row) : (trials.empty() || !listed(trials, *c.row))) database.push_back(c);
  }
  if (test.empty()) throw Error("no clip of style '" + a.style + "' among --trials " + a.trials, a.manifest);
  if (database.empty() || (trials.empty() && database.size() < 2))
    throw Error("no clip of style '" + a.style + "' is left for the nearest-neighbour baseline (use --database-trials)", a.manifest);
  eval::GeneratorEvalSettings s;
  s.seed_frames = a.seed_frames;
  s.horizons.clear();
  for (const std::string& h : split_list(a.horizons)) {
    const double v = parse_number(h, "--horizons");
    if (v <= 0 || v != std::floor(v) || v > 1e7) throw Error("--horizons takes positive frame counts, not '" + h + "'");
    s.horizons.push_back(static_cast<int>(v));
  }
  if (s.horizons.empty()) throw Error("--horizons needs at least one frame count");
  eval::GeneratorReport rep = eval::evaluate_generator(model, test, database, s);
  for (const auto& c : database) rep.database.push_back(trial_id(*c.row));
  if (a.json) {
    std::printf("%s\n", eval::generator_report_json(rep).c_str());
    return 0;
  }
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
  return 0;
}


// A benchmark model's feature: expmap value `dim` ("d<dim>") or its
// per-frame change, clamped to +-kVelocityClamp (expmap flips make rare
// jumps of several radians) times kVelocityGain ("v<dim>", --velocity-inputs).
struct BenchChannel {
  int dim = 0;
  bool velocity = false;
};
constexpr double kVelocityGain = 4.0, kVelocityClamp = 0.5;

std::vector<float> bench_features(const double* rows, int frames, int values, const std::vector<BenchChannel>& ch) {
  const std::size_t F = ch.size();
  std::vector<float> out(static_cast<std::size_t>(frames) * F);
  for (int t = 0; t < frames; ++t)
    for (std::size_t k = 0; k < F; ++k) {
      const int d = ch[k].dim;
      double v = rows[static_cast<std::ptrdiff_t>(t) * values + d];
      if (ch[k].velocity) {
        // Backward differences (frame 0 repeats frame 1's).
        const int a = t == 0 ? 0 : t - 1, b = t == 0 ? std::min(1, frames - 1) : t;
        const double dv = rows[static_cast<std::ptrdiff_t>(b) * values + d] - rows[static_cast<std::ptrdiff_t>(a) * values + d];
        v = std::clamp(dv, -kVelocityClamp, kVelocityClamp) * kVelocityGain;
      }
      out[static_cast<std::size_t>(t) * F + k] = static_cast<float>(v);
    }
  return out;
}

// The CMU-Mocap benchmark with a trained generator. The model sees the
// benchmark's expmap values of the dims that vary in the training data, from
// index 6 on (feature "d<index>"); global translation and rotation (dims 0-5,
// which the error ignores) and the dims constant in training are passed
// through as zero-velocity (the last observed value); "constant" means a
// range of at most 1e-4 over the whole split.
int run_benchmark_cmu_mocap(const CmuBenchmarkArgs& a) {
  eval::check_test_split(a.data);
  namespace fs = std::filesystem;
  const std::string saved = a.out.empty() ? "" : a.out + "/cmu_mocap.gen";
  nlohmann::json info;
  g::Model model;
  std::error_code ec;
  if (!a.model.empty() || (!saved.empty() && fs::exists(saved, ec))) {
    const std::string path = a.model.empty() ? saved : a.model;
    model = g::Model::load(path);
    if (a.model.empty()) {
      // A saved model is reused only for the command that made it.
      const g::Settings& ms = model.settings();
      std::string diff;
      auto check = [&](const char* name, const std::string& saved_v, const std::string& asked) {
        if (saved_v != asked) diff += std::string(diff.empty() ? "" : ", ") + name + " " + saved_v + " (asked " + asked + ")";
      };
      check("--arch", g::arch_name(ms.arch), a.arch);
      check("--layers", std::to_string(ms.layers), std::to_string(a.layers));
      check("--hidden", std::to_string(ms.hidden), std::to_string(a.hidden));
      check("--seed", std::to_string(ms.seed), std::to_string(a.seed));
      check("--batch", std::to_string(ms.batch), std::to_string(a.batch));
      check("--window-stride", std::to_string(ms.window_stride), std::to_string(a.window_stride));
      check("--norm", ms.uniform_scale ? "uniform" : "minmax", a.norm);
      if (!diff.empty())
        throw Error("the saved model was trained with other settings: " + diff + "; delete it or use another --out", path);
      std::fprintf(stderr, "motiongen: reusing %s (delete it to train again)\n", path.c_str());
    }
    info["file"] = path;
    info["trained_in_this_run"] = false;
  } else {
    std::vector<eval::SplitFile> files = eval::load_split(a.data, "train");
    if (a.max_train_files > 0) {
      std::vector<eval::SplitFile> keep;
      std::map<std::string, int> count;
      for (auto& f : files)
        if (++count[f.action] <= a.max_train_files) keep.push_back(std::move(f));
      files = std::move(keep);
    }
    const int values = files[0].seq.values;
    std::vector<int> dims;
    for (int d = 6; d < values; ++d) {
      double lo = 1e300, hi = -1e300;
      for (const auto& f : files) {
        if (f.seq.values != values) throw Error("train files with different numbers of values per row", f.path);
        for (int t = 0; t < f.seq.frames; ++t) {
          lo = std::min(lo, f.seq.row(t)[d]);
          hi = std::max(hi, f.seq.row(t)[d]);
        }
      }
      if (hi - lo > 1e-4) dims.push_back(d);  // the metric's own threshold (on std)
    }
    if (dims.empty()) throw Error("every joint value is constant in the train split", a.data);
    std::vector<std::string> names;
    std::vector<BenchChannel> chans;
    for (int d : dims) {
      names.push_back("d" + std::to_string(d));
      chans.push_back({d, false});
    }
    if (a.velocity_inputs)
      for (int d : dims) {
        names.push_back("v" + std::to_string(d));
        chans.push_back({d, true});
      }
    std::vector<g::TrainingSeries> series;
    for (const auto& f : files)
      series.push_back({f.path, Clip(nullptr, names, 25.0, bench_features(f.seq.row(0), f.seq.frames, values, chans), AngleUnit::radians)});
    g::Settings s = a.arch == "paper" ? g::Settings::paper() : g::Settings{};
    s.window = eval::kObserved;
    s.rate_step = 1;
    s.root = g::RootFrame::world;  // the benchmark's own features: no AMC root, no tempo copies
    s.tempo = {1.0};
    if (s.arch == g::Arch::residual) s.rollout = eval::kPredicted;
    s.layers = a.layers;
    s.hidden = a.hidden;
    s.dropout = a.dropout;
    s.epochs = a.epochs;
    s.batch = a.batch;
    s.lr = a.lr;
    s.clip_grad = s.arch == g::Arch::residual ? a.clip_grad : 0.0;
    s.seed = a.seed;
    s.threads = a.threads;
    s.max_minutes = a.max_minutes;
    s.window_stride = a.window_stride;
    s.uniform_scale = a.norm == "uniform";
    s.zero_init_output = a.zero_init;
    if (!saved.empty()) {
      fs::create_directories(a.out, ec);
      if (ec) throw Error("cannot create the folder: " + ec.message(), a.out);
      s.checkpoint = saved + ".ckpt";
    }
    g::TrainReport rep;
    const bool log = a.log || stderr_is_terminal();
    model = g::train_series(series, "cmu-mocap", s, &rep, [log](const g::EpochReport& e, int total) {
      if (log) std::fprintf(stderr, "epoch %d/%d  loss %.6f  val %.6f  %.0f s\n", e.epoch, total, e.train_loss, e.val_loss, e.seconds);
    });
    if (!saved.empty()) model.save(saved);
    const auto& best = rep.epochs[static_cast<std::size_t>(rep.best_epoch - 1)];
    info["file"] = saved.empty() ? nlohmann::json(nullptr) : nlohmann::json(saved);
    info["trained_in_this_run"] = true;
    info["train_files"] = files.size();
    info["val_files"] = rep.val_clips;
    info["train_windows"] = rep.train_windows;
    info["val_windows"] = rep.val_windows;
    info["epochs_run"] = rep.epochs.size();
    info["best_epoch"] = rep.best_epoch;
    info["best_val_loss"] = best.val_loss;
    info["train_seconds"] = rep.epochs.back().seconds;
    info["stopped_by_budget"] = rep.stopped_by_budget;
  }
  const g::Settings& s = model.settings();
  info["arch"] = g::arch_name(s.arch);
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
  // The dims the model predicts, from its feature names.
  std::vector<BenchChannel> chans;
  for (const std::string& n : model.feature_names()) {
    if (n.size() < 2 || (n[0] != 'd' && n[0] != 'v') || n.find_first_not_of("0123456789", 1) != std::string::npos)
      throw Error("not a CMU-Mocap benchmark model (feature '" + n + "')", a.model.empty() ? saved : a.model);
    chans.push_back({std::atoi(n.c_str() + 1), n[0] == 'v'});
  }
  info["velocity_inputs"] = std::any_of(chans.begin(), chans.end(), [](const BenchChannel& c) { return c.velocity; });
  const int F = static_cast<int>(chans.size());
  const float clamp = a.no_clamp ? std::numeric_limits<float>::infinity() : static_cast<float>(a.clamp_margin);
  info["clamp_margin"] = a.no_clamp ? nlohmann::json(nullptr) : nlohmann::json(a.clamp_margin);
  const eval::Predictor predict = [&model, &chans, F, clamp](const double* observed, int values) {
    for (const BenchChannel& c : chans)
      if (c.dim >= values) throw Error("the model predicts more values than a test row has");
    const std::vector<float> w = bench_features(observed, eval::kObserved, values, chans);
    const std::vector<float> p = model.predict_series(w.data(), eval::kObserved, eval::kPredicted, clamp);
    std::vector<double> out = eval::zero_velocity_prediction(observed, values);
    for (int t = 0; t < eval::kPredicted; ++t)
      for (int k = 0; k < F; ++k)
        if (!chans[static_cast<std::size_t>(k)].velocity)
          out[static_cast<std::size_t>(t * values + chans[static_cast<std::size_t>(k)].dim)] = p[static_cast<std::size_t>(t * F + k)];
    return out;
  };
  const auto t0 = std::chrono::steady_clock::now();
  const eval::BenchmarkTable t = eval::run_benchmark(a.data, predict);
  info["score_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (a.json) {
    std::printf("%s\n", eval::benchmark_json(t, info.dump()).c_str());
    return 0;
  }
  char label[64];
  std::snprintf(label, sizeof label, "%s %dx%d", g::arch_name(s.arch).c_str(), s.layers, s.hidden);
  std::printf("%s", eval::benchmark_text(t, label).c_str());
  if (info.value("trained_in_this_run", false))
    std::printf("model: %s %dx%d, %d epochs in %.0f s (best %d%s), %d training windows from %zu files%s%s\n",
                g::arch_name(s.arch).c_str(), s.layers, s.hidden, info["epochs_run"].get<int>(), info["train_seconds"].get<double>(),
                info["best_epoch"].get<int>(), info["stopped_by_budget"].get<bool>() ? ", stopped by --max-minutes" : "",
                info["train_windows"].get<int>(), info["train_files"].get<std::size_t>(), saved.empty() ? "" : "; wrote ",
                saved.c_str());
  else
    std::printf("model: %s (loaded)\n", info["file"].get<std::string>().c_str());
  return 0;
}


// The multi-task pipeline (the paper's Fig. 1): the discriminator names the
// style, the generator of that style continues the clip.
int run_pipeline(const RunArgs& a) {
  const std::string ext = extension_of(a.out);
  if (ext != "amc" && ext != "bvh") throw Error("output must end in .amc or .bvh", a.out);
  if (a.frames <= 0) throw Error("--frames N must be positive");
  const discriminator::Model disc = discriminator::load(a.discriminator);
  const g::Bank bank = g::load_bank(a.bank);
  const Clip clip = load_seed(a.clip, a.asf, 0);
  const discriminator::Rule rule = a.rule == "paper" ? discriminator::Rule::paper : discriminator::Rule::calibrated;
  const discriminator::Recognition r = discriminator::recognize(disc, clip, 1);
  const bool accepted = r.accepted(rule);
  const std::string recognised = disc.styles[static_cast<std::size_t>(r.style(rule))];
  nlohmann::json votes = nlohmann::json::object();
  for (std::size_t i = 0; i < disc.styles.size(); ++i) votes[disc.styles[i]] = r.votes[i];
  nlohmann::json out;
  out["file"] = a.clip;
  out["style"] = accepted ? nlohmann::json(recognised) : nlohmann::json(nullptr);
  out["accepted"] = accepted;
  out["nearest_style"] = recognised;
  out["rule"] = discriminator::rule_name(rule);
  out["votes"] = votes;
  std::string use = accepted ? recognised : "";
  if (!a.style.empty()) {
    use = a.style;
    out["forced_style"] = a.style;
  }
  if (use.empty()) {
    out["frames_generated"] = 0;
    out["frames_written"] = 0;
    out["output"] = nullptr;
    if (a.json) std::printf("%s\n", out.dump().c_str());
    else std::printf("%s: not in the database (nearest %s); nothing generated (use --style S to force one)\n",
                     a.clip.c_str(), recognised.c_str());
    return 0;
  }
  const g::Model* model = bank.find(use);
  if (!model) {
    std::string have;
    for (const auto& b : bank.models) have += (have.empty() ? "" : ", ") + b.style();
    throw Error("no generator of style '" + use + "' in the bank (it has: " + have + ")", a.bank);
  }
  const Clip result = g::generate_sequence(clip, {{model, a.frames}});
  out["style_generated"] = use;
  out["frames_generated"] = result.frames() - clip.frames();
  out["frames_written"] = result.frames();
  out["output"] = a.out;
  // The motion, and the record beside it (which `motiongen view` reads for its label).
  write_motion(result, a.out, !a.asf.empty());
  nlohmann::json record = out;
  record["style"] = use;
  write_file_atomic(replace_extension(a.out, "json"), record.dump(2) + "\n");
  if (a.json) std::printf("%s\n", out.dump().c_str());
  else {
    const std::string verdict = accepted ? recognised : "not in the database (nearest " + recognised + ")";
    std::printf("%s: %s (%s rule); generated %s%s; wrote %s (%d input frames + %d generated)\n", a.clip.c_str(),
                verdict.c_str(), discriminator::rule_name(rule).c_str(), use.c_str(), a.style.empty() ? "" : " (--style)",
                a.out.c_str(), clip.frames(), result.frames() - clip.frames());
  }
  return 0;
}

}  // namespace
}  // namespace motiongen::cli

extern "C" int motiongen_torch_command(const char* name, const char* json) {
  using namespace motiongen::cli;
  try {
    const nlohmann::json j = nlohmann::json::parse(json);
    const std::string n = name;
    if (n == "generator_train") return run_train(j.get<TrainArgs>());
    if (n == "generate") return run_generate(j.get<GenerateArgs>());
    if (n == "repair") return run_repair(j.get<RepairArgs>());
    if (n == "eval_generator") return run_eval_generator(j.get<GenEvalArgs>());
    if (n == "run") return run_pipeline(j.get<RunArgs>());
    if (n == "benchmark_cmu_mocap") return run_benchmark_cmu_mocap(j.get<CmuBenchmarkArgs>());
    if (int rc = 0; run_experiment_command(n, j, rc)) return rc;
    print_error("unknown torch command '" + n + "'");
  } catch (const std::exception& e) {
    print_error(e.what());
  }
  return 2;
}
