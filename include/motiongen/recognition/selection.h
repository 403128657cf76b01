// Model selection by inner cross-validation on training clips alone: every
// candidate (a method and its settings) is trained on the inner training
// folds and scores the clips of its validation fold; the candidate whose
// out-of-fold clips are named right most often wins (ties: more of them
// accepted with the rejection limits, then the earlier candidate). The
// winner's out-of-fold scores set its rejection limits (limits.h).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "motiongen/discriminator/train.h"
#include "motiongen/recognition/limits.h"
#include "motiongen/recognition/method.h"

namespace motiongen::recognition {

struct InnerFold {
  std::vector<int> train, validation;  // indices into the training clips
};
struct InnerFolds {
  std::vector<InnerFold> folds;
  std::string rule;  // how the clips were split, e.g. "by subject (3 folds)"
};

// By subject (one fold per subject, at most max_subject_folds, subjects
// dealt round-robin beyond that) when every style has clips of two or more
// subjects; else by trial: trial_folds folds with each style's clips dealt
// round-robin in a seeded order. A style with a single clip (no fold could
// both train on it and validate it) is trained on in every fold and never
// validated, and the rule says so. Throws Error naming a style without
// clips, or when every style has a single clip.
InnerFolds inner_folds(const std::vector<discriminator::TrainingClip>& clips, const std::vector<std::string>& styles,
                       unsigned seed = 1, int trial_folds = 5, int max_subject_folds = 10);

struct CandidateScore {
  MethodSpec spec;
  double accuracy = 0;        // out-of-fold clips named right
  double accepted_right = 0;  // out-of-fold clips accepted and right under limits fitted on these scores
  double seconds = 0;         // training and scoring over the inner folds
  std::vector<Scores> oof;    // per training clip, from the fold that held it out
  std::string error;          // why it could not be trained on some fold (then no scores: it cannot win)
};

struct Selection {
  std::vector<CandidateScore> candidates;
  int chosen = -1;
  std::string folds_rule;
  std::vector<int> truth;  // per training clip, into styles
  RejectionLimits limits;  // the chosen candidate's
  const CandidateScore& winner() const { return candidates[static_cast<std::size_t>(chosen)]; }
  // The best candidate of one method kind by the same ordering (-1 if none).
  int best_of(MethodKind kind) const;
};

using Progress = std::function<void(const std::string&)>;
// How a candidate is trained (empty: train_method).
using Trainer = std::function<std::unique_ptr<Method>(
    const MethodSpec&, const std::vector<discriminator::TrainingClip>&, const std::vector<std::string>&, int threads)>;
std::unique_ptr<Method> train_with(const Trainer& trainer, const MethodSpec& spec,
                                   const std::vector<discriminator::TrainingClip>& clips,
                                   const std::vector<std::string>& styles, int threads);

// A candidate that cannot be trained on some inner fold (e.g. too few clips
// for its own calibration) is left out with its error. An ensemble candidate
// without members stands for "the best voter with the
// best candidate of another kind" (its out-of-fold scores are combined from
// theirs; no training of its own).
Selection select_method(const std::vector<MethodSpec>& grid, const std::vector<discriminator::TrainingClip>& clips,
                        const std::vector<std::string>& styles, const InnerFolds& folds, double target_false_reject,
                        int threads, const Progress& progress = {}, const Trainer& trainer = {});

// The named grids: "full" (20 candidates over the kinds, features,
// windows, bands, resampling and mirrored training copies) and "quick" (4:
// the default voter, MiniRocket on expmap resampled to 120 frames, 1-NN-DTW
// and their ensemble). `base` supplies every setting a grid does not vary.
std::vector<MethodSpec> named_grid(const std::string& name, const discriminator::Settings& base);
const std::vector<std::string>& grid_names();  // full, quick

}  // namespace motiongen::recognition
