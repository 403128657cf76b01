// Retargeting speed: a 10,000-frame clip of the 31-joint Xia rig (the Xia
// walk repeated) carried onto the CMU ASF and back, next to parsing the same
// clip's BVH text, on one core, in the same run.
//
// usage: retarget_bench [DATA_DIR] [--reps N] [--tsv FILE]
// Prints the milliseconds of each step (best of N runs) and the ratio of
// retargeting to parsing; --tsv writes them as data (step, frames, ms).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/bvh.h"
#include "motiongen/mocap/io.h"
#include "motiongen/retarget/retarget.h"

using namespace motiongen;

namespace {

template <class F>
double best_ms(int reps, F&& f) {
  double best = 1e30;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = MOTIONGEN_DATA_DIR, tsv;
  int reps = 5;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--reps") && i + 1 < argc)
      reps = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--tsv") && i + 1 < argc)
      tsv = argv[++i];
    else
      data = argv[i];
  }
  try {
    const Clip walk = load_bvh(data + "/third-party/xia-neutral_01_000.bvh");
    const auto asf = load_asf(data + "/cmu/35/35.asf");
    constexpr int kFrames = 10000;
    std::vector<float> values;
    for (int f = 0; f < kFrames; ++f)
      values.insert(values.end(), walk.row(f % walk.frames()), walk.row(f % walk.frames()) + walk.channels());
    const Clip clip(walk.skeleton(), walk.channel_names(), walk.fps(), values);
    const std::string text = write_bvh(clip);
    const retarget::Retargeter rt(asf, walk.skeleton(), *retarget::detect_map(*walk.skeleton()));
    Clip model, parsed, back;
    const double parse = best_ms(reps, [&] { parsed = parse_bvh(text); });
    const double to_model = best_ms(reps, [&] { model = rt.to_model(clip); });
    const double to_rig = best_ms(reps, [&] { back = rt.to_rig(model); });
    std::printf("retarget_bench: %d frames, %d joints, one core, best of %d\n", kFrames, walk.skeleton()->bone_count(),
                reps);
    std::printf("  parse BVH text (%.1f MB)   %8.2f ms\n", text.size() / 1e6, parse);
    std::printf("  rig -> model (to_model)    %8.2f ms   (%.2f x the parse)\n", to_model, to_model / parse);
    std::printf("  model -> rig (to_rig)      %8.2f ms   (%.2f x the parse)\n", to_rig, to_rig / parse);
    std::printf("  goal: retargeting < 100 ms: %s\n", to_model < 100 && to_rig < 100 ? "met" : "NOT met");
    if (!tsv.empty()) {
      char buf[256];
      std::string out = "step\tframes\tms\n";
      for (const auto& [name, ms] :
           {std::pair<const char*, double>{"parse_bvh", parse}, {"to_model", to_model}, {"to_rig", to_rig}}) {
        std::snprintf(buf, sizeof buf, "%s\t%d\t%.3f\n", name, kFrames, ms);
        out += buf;
      }
      write_file_atomic(tsv, out);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "retarget_bench: %s\n", e.what());
    return 2;
  }
  return 0;
}
