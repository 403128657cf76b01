// Training-step time of the 2 x 240 BOGRU (batch 32 x 240 frames, 62
// features) and batch-1 generation frames/s (the hand-written step that
// generate() runs, and the libtorch module for reference), next to the same
// model in Python PyTorch (bench/generator_bench.py, Debian python3-torch) in
// the same run.
// Goals: training step <= 1.0x Python's time; generation >= 1.2x Python's rate.
//
// usage: generator_bench [--threads N] [--reps N]
#include <array>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "generator/generator.h"

using namespace motiongen;

int main(int argc, char** argv) {
  int threads = 2, reps = 5;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--reps")) reps = std::atoi(argv[i + 1]);
  }
  const int F = 62, H = 240, L = 2, B = 32, T = 240, G = 2000;
  generator::Settings s = generator::Settings::paper();
  s.threads = threads;
  const double step = generator::time_training_step(s, F, B, T, reps);
  // Generation on the hand-written batch-1 step (what generate() runs) and,
  // for reference, on the libtorch module.
  const double fps = generator::generation_frames_per_second(s, F, G, generator::Inference::fast);
  const double torch_fps = generator::generation_frames_per_second(s, F, G, generator::Inference::libtorch);
  // Python reference in the same run.
  const std::string cmd = std::string("/usr/bin/python3 ") + MOTIONGEN_BENCH_DIR + "/generator_bench.py " +
                          std::to_string(F) + " " + std::to_string(H) + " " + std::to_string(L) + " " + std::to_string(B) +
                          " " + std::to_string(T) + " " + std::to_string(threads) + " " + std::to_string(G);
  double py_step = 0, py_fps = 0;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char line[256];
    while (std::fgets(line, sizeof line, p)) {
      std::sscanf(line, "train_step_s %lf", &py_step);
      std::sscanf(line, "generate_fps %lf", &py_fps);
    }
    pclose(p);
  }
  // GRU cost per generated frame: per layer 3 gates x (in + hidden) x hidden
  // multiply-adds, plus the dense layer; 2 flops per multiply-add.
  const double flops = 2.0 * (3.0 * (F + H) * H + 3.0 * (H + H) * H + H * F);
  std::printf("2 x %d GRU, %d features, %d threads\n", H, F, threads);
  std::printf("training step, batch %d x %d frames: motiongen %.1f ms, Python %.1f ms: ratio %.2fx (goal <= 1.0x: %s)\n", B, T,
              step * 1e3, py_step * 1e3, py_step > 0 ? step / py_step : 0.0,
              py_step > 0 && step <= py_step ? "met" : "NOT met");
  std::printf("generation, batch 1: motiongen %.0f frames/s, Python %.0f frames/s: %.2fx (goal >= 1.2x: %s); %.2f MFLOP/frame -> %.2f GFLOP/s\n",
              fps, py_fps, py_fps > 0 ? fps / py_fps : 0.0, py_fps > 0 && fps >= 1.2 * py_fps ? "met" : "NOT met", flops / 1e6,
              fps * flops / 1e9);
  std::printf("generation, batch 1, libtorch path (reference): motiongen %.0f frames/s: %.2fx of Python\n", torch_fps,
              py_fps > 0 ? torch_fps / py_fps : 0.0);
  return 0;
}
