// Per-style rejection limits from out-of-fold scores; AUROC.
#include "motiongen/recognition/limits.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "motiongen/mocap/error.h"

namespace motiongen::recognition {

double quantile(std::vector<double> values, double q) {
  if (values.empty()) throw Error("quantile of no values");
  std::sort(values.begin(), values.end());
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(pos);
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

RejectionLimits fit_limits(const std::vector<Scores>& out_of_fold, const std::vector<int>& truth, int styles,
                           double target_false_reject, int min_clips) {
  if (out_of_fold.size() != truth.size()) throw Error("rejection limits need one truth per out-of-fold clip");
  RejectionLimits r;
  r.target_false_reject = target_false_reject;
  std::vector<std::vector<double>> own(static_cast<std::size_t>(styles));
  std::vector<double> pooled;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const Scores& s = out_of_fold[i];
    if (s.style < 0 || s.style != truth[i] || !std::isfinite(s.named())) continue;
    own[static_cast<std::size_t>(s.style)].push_back(s.named());
    pooled.push_back(s.named());
  }
  const double none = -std::numeric_limits<double>::infinity();
  const double pooled_limit = pooled.empty() ? none : quantile(pooled, target_false_reject);
  for (int s = 0; s < styles; ++s) {
    const auto& v = own[static_cast<std::size_t>(s)];
    if (static_cast<int>(v.size()) >= min_clips) {
      r.limit.push_back(quantile(v, target_false_reject));
      r.basis.push_back("own " + std::to_string(v.size()) + " clips");
    } else {
      r.limit.push_back(pooled_limit);
      r.basis.push_back("pooled " + std::to_string(pooled.size()) + " clips");
    }
  }
  return r;
}

double auroc(const std::vector<double>& positives, const std::vector<double>& negatives) {
  if (positives.empty() || negatives.empty()) return 0.5;
  double wins = 0;
  for (double p : positives)
    for (double n : negatives) wins += p > n ? 1.0 : (p == n ? 0.5 : 0.0);
  return wins / (static_cast<double>(positives.size()) * static_cast<double>(negatives.size()));
}

}  // namespace motiongen::recognition
