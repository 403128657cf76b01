// Time to recognise one 480-frame clip against all templates of a CMU model
// (6 styles), one thread: feature extraction, normalisation, windows and the
// DTW votes, for the paper's configuration (1-s windows, one template per
// style) and our default (2-s windows, template sets). Goal: <= 1 ms. Then
// one row per recognition method (recognition/method.h, 2-s windows; Euler
// features, MiniRocket on expmap resampled to 120 frames, the ensemble of the
// voter with it): its training time on every CMU clip of the six styles and
// the time to score the same clip. Goal for the method the nested runs pick:
// <= 5 ms.
//
// usage: recognize_bench [DATA_DIR] [--reps N] [--only CONFIG/FEATURES, e.g. default/euler]
#include <chrono>
#include <cstdio>
#include <cstring>

#include "motiongen/discriminator/discriminator.h"
#include "motiongen/eval/protocols.h"
#include "motiongen/mocap/dataset.h"
#include "motiongen/mocap/manifest.h"
#include "motiongen/recognition/method.h"

using namespace motiongen;

int main(int argc, char** argv) {
  std::string data = MOTIONGEN_DATA_DIR;
  int reps = 200;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--reps") && i + 1 < argc)
      reps = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--only") && i + 1 < argc)
      only = argv[++i];
    else
      data = argv[i];
  }
  const Manifest m = load_manifest(data + "/MANIFEST.tsv");
  DatasetFilter f;
  f.dataset = "CMU";
  f.styles = eval::cmu_styles();
  const auto clips = load_dataset(m, m.root, f);
  std::vector<discriminator::TrainingClip> train;
  for (const auto& c : clips) train.push_back({c.row->path, c.row->subject, c.row->style, c.clip});
  struct Config {
    const char* name;
    int window, stride, sets;
  };
  const discriminator::Settings defaults;
  for (const Config& cfg :
       {Config{"paper", 120, 60, 1}, Config{"default", defaults.window, defaults.stride, defaults.templates_per_style}})
    for (const char* features : {"euler", "expmap"}) {
      if (!only.empty() && only != std::string(cfg.name) + "/" + features) continue;
      discriminator::Settings s;
      s.features = features::kind_from_name(features);
      s.threads = 1;
      s.window = cfg.window;
      s.stride = cfg.stride;
      s.templates_per_style = cfg.sets;
      const discriminator::Model model = discriminator::train(train, f.styles, s);
      // A 480-frame clip: the first 480 frames of the longest slow walk.
      const Clip* longest = &clips[0].clip;
      for (const auto& c : clips)
        if (c.clip.frames() > longest->frames()) longest = &c.clip;
      std::vector<float> d(longest->row(0), longest->row(480));
      const Clip clip(longest->skeleton(), longest->channel_names(), longest->fps(), d, longest->angle_unit());
      double best = 1e30, best_features = 1e30;
      int votes = 0;
      for (int r = 0; r < reps; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        const auto res = discriminator::recognize(model, clip, 1);
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        votes += res.votes[0];
        const auto t1 = std::chrono::steady_clock::now();
        const Clip feats = discriminator::model_features(model, clip);
        best_features =
            std::min(best_features, std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count());
        votes += feats.frames() > 0;
      }
      std::printf(
          "%-7s %-6s features: 480-frame clip, %d template sets (%zu styles) x %zu crucial DOF, %d windows of %d: %.3f "
          "ms "
          "(best of %d, one thread; features %.3f ms of it); goal <= 1 ms: %s\n",
          cfg.name, features, model.sets(), model.styles.size(), model.crucial_channels.size(),
          (480 - s.window) / s.stride + 1, s.window, best * 1e3, reps, best_features * 1e3,
          best <= 1e-3 ? "met" : "NOT met");
      // A clip shorter than a window is one sample; with crops it is compared
      // with the shorter templates at every shift: the longest such clip.
      const Clip* shortest_long = nullptr;
      for (const auto& c : clips)
        if (c.clip.frames() < s.window && (!shortest_long || c.clip.frames() > shortest_long->frames()))
          shortest_long = &c.clip;
      if (shortest_long) {
        double best_short = 1e30;
        for (int r = 0; r < reps; ++r) {
          const auto t0 = std::chrono::steady_clock::now();
          votes += discriminator::recognize(model, *shortest_long, 1).votes[0];
          best_short =
              std::min(best_short, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        }
        std::printf("%-7s %-6s features: %d-frame clip (shorter than a window; short clips: %s): %.3f ms\n", cfg.name,
                    features, shortest_long->frames(), model.diagnostics.short_clips.c_str(), best_short * 1e3);
      }
    }
  // One row per method.
  const Clip* longest = &clips[0].clip;
  for (const auto& c : clips)
    if (c.clip.frames() > longest->frames()) longest = &c.clip;
  const Clip clip(longest->skeleton(), longest->channel_names(), longest->fps(),
                  std::vector<float>(longest->row(0), longest->row(480)), longest->angle_unit());
  using recognition::MethodKind;
  long sink = 0;
  for (MethodKind kind :
       {MethodKind::paper, MethodKind::voter, MethodKind::knn_dtw, MethodKind::minirocket, MethodKind::ensemble}) {
    const std::string name = recognition::method_kind_name(kind);
    if (!only.empty() && only != "method/" + name) continue;
    recognition::MethodSpec spec;
    spec.kind = kind;
    spec.settings.threads = 1;
    recognition::MethodSpec rocket = spec;  // what the nested runs chose most: expmap, resampled to 120 frames
    rocket.kind = MethodKind::minirocket;
    rocket.settings.features = features::Kind::expmap;
    rocket.resample_frames = 120;
    if (kind == MethodKind::minirocket) spec = rocket;
    if (kind == MethodKind::ensemble) {
      recognition::MethodSpec a = spec;
      a.kind = MethodKind::voter;
      spec.members = {a, rocket};
    }
    const auto t0 = std::chrono::steady_clock::now();
    const auto method = recognition::train_method(spec, train, f.styles, 1);
    const double train_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    double best = 1e30;
    int named = 0;
    const int method_reps = std::max(1, kind == MethodKind::knn_dtw ? reps / 20 : reps / 4);
    for (int r = 0; r < method_reps; ++r) {
      const auto t1 = std::chrono::steady_clock::now();
      named += method->score(clip).style;
      best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count());
    }
    std::printf("method %-10s %-55s: training %.2f s (%zu clips), 480-frame clip %.3f ms (best of %d, one thread)\n",
                name.c_str(), spec.label().c_str(), train_s, train.size(), best * 1e3, method_reps);
    sink += named;
  }
  return sink < 0;
}
