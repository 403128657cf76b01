// Training-step time of the 2 x 240 BOGRU (batch 32 x 240 frames, 62
// features) and batch-1 generation frames/s (the hand-written step that
// generate() runs, and the libtorch module for reference), next to the same
// model in Python PyTorch (bench/generator_bench.py, Debian python3-torch) in
// the same run.
// Goals: training step <= 1.0x Python's time; generation >= 1.2x Python's rate.
//
// usage: generator_bench [--threads N] [--reps N]
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "generator/bench_probes.h"
#include "generator/fast_gru.h"
#include "motiongen/generator/generator.h"

using namespace motiongen;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Seconds per training step, the best of `reps` (after one that warms up).
double time_training_step(const generator::Settings& settings, int features, int batch, int frames, int reps) {
  generator::keep_training_buffers_resident();
  generator::TrainingStepProbe probe(settings, features, batch, frames);
  double best = 1e30;
  for (int r = 0; r < reps + 1; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    probe.step();
    const double t = seconds_since(t0);
    if (r > 0) best = std::min(best, t);  // the first step warms up
  }
  return best;
}

// Generated frames per second at batch 1 (one GRU step per frame, state
// carried) on the given inference path.
double generation_frames_per_second(const generator::Settings& settings, int features, int frames,
                                    generator::Inference inference) {
  if (inference == generator::Inference::fast) {
    const generator::FastNet fast = generator::random_fast_net(settings, features);
    generator::FastNet::State st = fast.make_state();
    std::vector<float> x(static_cast<std::size_t>(features)), y(x.size());
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (float& v : x) v = u(rng);
    fast.step(x.data(), st, y.data());
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < frames; ++k) {
      std::swap(x, y);  // the output fed back in (swapping the buffers allocates nothing)
      fast.step(x.data(), st, y.data());
    }
    return frames / seconds_since(t0);
  }
  generator::LibtorchStepProbe probe(settings, features);
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < frames; ++k) probe.step();
  return frames / seconds_since(t0);
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 2, reps = 5;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--threads"))
      threads = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--reps"))
      reps = std::atoi(argv[i + 1]);
  }
  const int features = 62, hidden = 240, layers = 2, batch = 32, frames = 240, generated = 2000;
  generator::Settings s = generator::Settings::paper();
  s.threads = threads;
  const double step = time_training_step(s, features, batch, frames, reps);
  // Generation on the hand-written batch-1 step (what generate() runs) and,
  // for reference, on the libtorch module.
  const double fps = generation_frames_per_second(s, features, generated, generator::Inference::fast);
  const double torch_fps = generation_frames_per_second(s, features, generated, generator::Inference::libtorch);
  // Python reference in the same run.
  const std::string cmd = std::string("/usr/bin/python3 ") + MOTIONGEN_BENCH_DIR + "/generator_bench.py " +
                          std::to_string(features) + " " + std::to_string(hidden) + " " + std::to_string(layers) + " " +
                          std::to_string(batch) + " " + std::to_string(frames) + " " + std::to_string(threads) + " " +
                          std::to_string(generated);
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
  const double flops =
      2.0 * (3.0 * (features + hidden) * hidden + 3.0 * (hidden + hidden) * hidden + hidden * features);
  std::printf("2 x %d GRU, %d features, %d threads\n", hidden, features, threads);
  std::printf(
      "training step, batch %d x %d frames: motiongen %.1f ms, Python %.1f ms: ratio %.2fx (goal <= 1.0x: %s)\n", batch,
      frames, step * 1e3, py_step * 1e3, py_step > 0 ? step / py_step : 0.0,
      py_step > 0 && step <= py_step ? "met" : "NOT met");
  std::printf(
      "generation, batch 1: motiongen %.0f frames/s, Python %.0f frames/s: %.2fx (goal >= 1.2x: %s); %.2f MFLOP/frame "
      "-> %.2f GFLOP/s\n",
      fps, py_fps, py_fps > 0 ? fps / py_fps : 0.0, py_fps > 0 && fps >= 1.2 * py_fps ? "met" : "NOT met", flops / 1e6,
      fps * flops / 1e9);
  std::printf("generation, batch 1, libtorch path (reference): motiongen %.0f frames/s: %.2fx of Python\n", torch_fps,
              py_fps > 0 ? torch_fps / py_fps : 0.0);
  return 0;
}
