// A generator trained and scored on the CMU-Mocap benchmark's own features.
#include "motiongen/eval/generator_benchmark.h"

#include <algorithm>
#include <cstdlib>
#include <map>

#include "motiongen/mocap/error.h"

namespace motiongen::eval {

BenchmarkModelSettings benchmark_model_settings(generator::Preset preset) {
  return benchmark_model_settings(generator::Settings::preset(preset));
}

std::vector<float> benchmark_features(const double* rows, int frames, int values,
                                      const std::vector<BenchmarkChannel>& channels) {
  const std::size_t width = channels.size();
  std::vector<float> out(static_cast<std::size_t>(frames) * width);
  auto value = [&](int frame, int dim) { return rows[static_cast<std::ptrdiff_t>(frame) * values + dim]; };
  for (int t = 0; t < frames; ++t)
    for (std::size_t k = 0; k < width; ++k) {
      const int dim = channels[k].dim;
      double v = value(t, dim);
      if (channels[k].velocity) {
        // Backward differences (frame 0 repeats frame 1's).
        const int before = t == 0 ? 0 : t - 1, after = t == 0 ? std::min(1, frames - 1) : t;
        v = std::clamp(value(after, dim) - value(before, dim), -kVelocityClamp, kVelocityClamp) * kVelocityGain;
      }
      out[static_cast<std::size_t>(t) * width + k] = static_cast<float>(v);
    }
  return out;
}

std::vector<int> varying_dims(const std::vector<SplitFile>& files) {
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
    if (hi - lo > 1e-4) dims.push_back(d);
  }
  return dims;
}

std::vector<BenchmarkChannel> benchmark_channels(const std::vector<int>& dims, bool velocity_inputs) {
  std::vector<BenchmarkChannel> channels;
  for (int d : dims) channels.push_back({d, false});
  if (velocity_inputs)
    for (int d : dims) channels.push_back({d, true});
  return channels;
}

std::string channel_name(const BenchmarkChannel& channel) {
  return (channel.velocity ? "v" : "d") + std::to_string(channel.dim);
}

std::vector<BenchmarkChannel> channels_of(const generator::Model& model, const std::string& model_file) {
  std::vector<BenchmarkChannel> channels;
  for (const std::string& n : model.feature_names()) {
    if (n.size() < 2 || (n[0] != 'd' && n[0] != 'v') || n.find_first_not_of("0123456789", 1) != std::string::npos)
      throw Error("not a CMU-Mocap benchmark model (feature '" + n + "')", model_file);
    channels.push_back({std::atoi(n.c_str() + 1), n[0] == 'v'});
  }
  return channels;
}

BenchmarkSeries load_benchmark_series(const std::string& data, const BenchmarkModelSettings& settings) {
  return benchmark_series(load_split(data, "train"), settings);
}

BenchmarkSeries benchmark_series(std::vector<SplitFile> files, const BenchmarkModelSettings& settings) {
  if (files.empty()) throw Error("no train files for the benchmark model");
  if (settings.max_train_files > 0) {
    std::vector<SplitFile> keep;
    std::map<std::string, int> count;
    for (auto& f : files)
      if (++count[f.action] <= settings.max_train_files) keep.push_back(std::move(f));
    files = std::move(keep);
  }
  const std::vector<int> dims = varying_dims(files);
  if (dims.empty()) throw Error("every joint value is constant in the train split", files[0].path);
  const std::vector<BenchmarkChannel> channels = benchmark_channels(dims, settings.velocity_inputs);
  std::vector<std::string> names;
  for (const BenchmarkChannel& c : channels) names.push_back(channel_name(c));
  const int values = files[0].seq.values;
  BenchmarkSeries out;
  out.files = files.size();
  for (const auto& f : files)
    out.series.push_back(
        {f.path, Clip(nullptr, names, 25.0, benchmark_features(f.seq.row(0), f.seq.frames, values, channels),
                      AngleUnit::radians)});
  return out;
}

generator::Model train_benchmark_model(const BenchmarkSeries& series, const BenchmarkModelSettings& settings,
                                       generator::TrainReport* report, const generator::Progress& progress) {
  return generator::train_series(series.series, "cmu-mocap", settings.generator, report, progress);
}

Predictor benchmark_predictor(const generator::Model& model, const std::vector<BenchmarkChannel>& channels,
                              float clamp_margin) {
  const int width = static_cast<int>(channels.size());
  return [&model, channels, width, clamp_margin](const double* observed, int frames, int values) {
    for (const BenchmarkChannel& c : channels)
      if (c.dim >= values) throw Error("the model predicts more values than a test row has");
    const std::vector<float> window = benchmark_features(observed, frames, values, channels);
    const std::vector<float> predicted = model.predict_series(window.data(), frames, kPredicted, clamp_margin);
    std::vector<double> out = zero_velocity_prediction(observed, frames, values);
    for (int t = 0; t < kPredicted; ++t)
      for (int k = 0; k < width; ++k) {
        const BenchmarkChannel& c = channels[static_cast<std::size_t>(k)];
        if (!c.velocity)
          out[static_cast<std::size_t>(t * values + c.dim)] = predicted[static_cast<std::size_t>(t * width + k)];
      }
    return out;
  };
}

}  // namespace motiongen::eval
