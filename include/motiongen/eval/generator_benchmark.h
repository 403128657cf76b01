// A generator as a CMU-Mocap benchmark model (torch side): the model sees
// the benchmark's expmap values of the dims that vary in the training data,
// from index 6 on (feature "d<index>"), and optionally their per-frame
// changes ("v<index>"); global translation and rotation (dims 0-5, which the
// error ignores) and the dims constant in training are passed through as
// zero-velocity (the last observed value).
#pragma once

#include <string>
#include <vector>

#include "motiongen/eval/benchmark_model_settings.h"
#include "motiongen/eval/cmu_mocap.h"
#include "motiongen/generator/generator.h"

namespace motiongen::eval {

// One model feature: expmap value `dim`, or its per-frame change clamped to
// +-kVelocityClamp (expmap flips make rare jumps of several radians) times
// kVelocityGain.
struct BenchmarkChannel {
  int dim = 0;
  bool velocity = false;
};
constexpr double kVelocityGain = 4.0, kVelocityClamp = 0.5;

// The benchmark model's recipe on the generator preset `preset`.
BenchmarkModelSettings benchmark_model_settings(generator::Preset preset);

// frames x channels model features of `frames` rows of `values` numbers.
std::vector<float> benchmark_features(const double* rows, int frames, int values,
                                      const std::vector<BenchmarkChannel>& channels);

// The dims from 6 on whose range over the files exceeds 1e-4 (the metric's
// own threshold, on std). Throws Error when the files disagree on the values
// per row.
std::vector<int> varying_dims(const std::vector<SplitFile>& files);

// The values of `dims`, then (velocity_inputs) their changes.
std::vector<BenchmarkChannel> benchmark_channels(const std::vector<int>& dims, bool velocity_inputs);
std::string channel_name(const BenchmarkChannel& channel);  // "d7", "v7"
// A benchmark model's channels, from its feature names; throws Error naming
// `model_file` when it is not a benchmark model.
std::vector<BenchmarkChannel> channels_of(const generator::Model& model, const std::string& model_file);

// The train split as the model's training series: <data>/train
// (max_train_files per action), the varying dims' channels.
struct BenchmarkSeries {
  std::vector<generator::TrainingSeries> series;
  std::size_t files = 0;
};
BenchmarkSeries load_benchmark_series(const std::string& data, const BenchmarkModelSettings& settings);
// The same on given train files.
BenchmarkSeries benchmark_series(std::vector<SplitFile> files, const BenchmarkModelSettings& settings);

// Trains on the series; settings.generator's checkpoint is written as it goes.
generator::Model train_benchmark_model(const BenchmarkSeries& series, const BenchmarkModelSettings& settings,
                                       generator::TrainReport* report = nullptr,
                                       const generator::Progress& progress = {});

// The model as the benchmark's predictor (50 observed rows -> 25), its
// predictions clamped to the training range widened by `clamp_margin`
// (normalised units; infinity: no clamping).
Predictor benchmark_predictor(const generator::Model& model, const std::vector<BenchmarkChannel>& channels,
                              float clamp_margin);

}  // namespace motiongen::eval
