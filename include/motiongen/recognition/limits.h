// "Not in the database", the same for every method: a clip is rejected when
// its named style's score is below that style's limit. Each style's limit is
// the target_false_reject quantile of the scores of out-of-fold training
// clips of that style that were named right; a style with fewer than
// min_clips such clips takes the quantile over every style's (pooled).
#pragma once

#include <string>
#include <vector>

#include "motiongen/recognition/method.h"

namespace motiongen::recognition {

struct RejectionLimits {
  std::vector<double> limit;       // per style; -inf accepts every clip named so
  std::vector<std::string> basis;  // per style: "own N clips" or "pooled N clips"
  double target_false_reject = 0.05;
  bool accepts(const Scores& s) const { return s.named() >= limit[static_cast<std::size_t>(s.style)]; }
  // How far above its limit the named style's score lies (< 0: rejected).
  double margin(const Scores& s) const { return s.named() - limit[static_cast<std::size_t>(s.style)]; }
};

constexpr int kMinClipsForOwnLimit = 10;

RejectionLimits fit_limits(const std::vector<Scores>& out_of_fold, const std::vector<int>& truth, int styles,
                           double target_false_reject, int min_clips = kMinClipsForOwnLimit);

// Quantile with linear interpolation between order statistics (numpy's default).
double quantile(std::vector<double> values, double q);

// Area under the ROC curve of telling positives (known clips) from
// negatives (unknown ones) by a score, higher = more likely known; ties count
// half. 0.5 when either side is empty.
double auroc(const std::vector<double>& positives, const std::vector<double>& negatives);

}  // namespace motiongen::recognition
