// Honest model selection for the CMU-Mocap benchmark: every choice (the
// architecture and its size, the window, the learning rate, the clamp margin)
// is made on validation files carved from the benchmark's train split, by
// file; the test split is never read here. Each candidate trains on the rest
// of the train split for a short budget and is scored with the benchmark's
// Euler metric on every window of the validation files; the lowest mean over
// the validation actions and the six report horizons wins. Only the winner
// is then trained on the whole train split for the full budget, and scored on
// the test split once (eval benchmark cmu-mocap --select).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "motiongen/eval/benchmark_selection_settings.h"
#include "motiongen/eval/generator_benchmark.h"

namespace motiongen::eval {

struct BenchmarkCandidate {
  std::string name;  // e.g. "dct-w10-b12"
  BenchmarkModelSettings settings;
};

// The candidates compared by default: the GRU benchmark recipe and the DCT
// predictor at several windows, depths and learning rates.
std::vector<BenchmarkCandidate> default_benchmark_candidates();

struct CandidateScore {
  std::string name;
  BenchmarkModelSettings settings;
  double train_seconds = 0;
  int epochs = 0, best_epoch = 0;
  // Per clamp margin: validation Euler error at the report frames (mean over
  // the validation actions), and its mean over the frames.
  std::vector<std::vector<double>> errors;
  std::vector<double> mean;
  int best_margin = 0;  // index into the clamp margins
};

struct BenchmarkSelection {
  std::vector<std::string> val_files;  // the carved validation files (paths)
  std::vector<std::string> val_actions;
  std::vector<double> clamp_margins;
  std::vector<CandidateScore> candidates;
  int chosen = 0;
  // The chosen candidate's settings with its clamp margin, for the full run.
  BenchmarkModelSettings chosen_settings() const;
};

// The validation files of `files` (one per action with >= min_files files,
// drawn with the seed); the rest are the candidates' training files.
void carve_validation(const std::vector<SplitFile>& files, const BenchmarkSelectionSettings& settings,
                      std::vector<SplitFile>* train, std::vector<SplitFile>* val);

// Validation error of a predictor on `val`: per action, the per-frame Euler
// error over every window (stride apart), at the report frames; the mean over
// the actions.
std::vector<double> validation_error(const std::vector<SplitFile>& val, const Predictor& predict, int stride);

using SelectionProgress = std::function<void(const CandidateScore& score, int index, int count)>;

// Reads only <data>/train. Throws Error when no action has enough files.
BenchmarkSelection select_benchmark_model(const std::string& data, const std::vector<BenchmarkCandidate>& candidates,
                                          const BenchmarkSelectionSettings& settings,
                                          const SelectionProgress& progress = {});

// A learning curve on the carved validation files: one run of `candidate`
// on the other train files for the last of `minutes`, scored (its own clamp
// margin) at each of `minutes` from a snapshot of the model training would
// have given then (generator::Snapshots).
struct CurvePoint {
  double minutes = 0;
  int epochs = 0;
  std::vector<double> val_euler;  // at the report frames
  double mean = 0;
};
struct LearningCurve {
  std::string name;
  std::vector<std::string> val_files;
  std::vector<CurvePoint> points;
};
LearningCurve benchmark_learning_curve(const std::string& data, const BenchmarkCandidate& candidate,
                                       const std::vector<double>& minutes, const BenchmarkSelectionSettings& settings,
                                       const std::function<void(const CurvePoint&)>& progress = {});
std::string learning_curve_json(const LearningCurve& curve);

// One JSON object (a text): validation files, margins, candidates with their
// settings and errors, the chosen one and why.
std::string selection_json(const BenchmarkSelection& selection);

}  // namespace motiongen::eval
