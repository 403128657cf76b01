// Recognition of a clip by a trained model (Alg. 3, plus the calibrated
// open-set rule).
#pragma once

#include <vector>

#include "motiongen/discriminator/model.h"
#include "motiongen/discriminator/settings.h"
#include "motiongen/mocap/clip.h"

namespace motiongen::discriminator {

struct WindowVotes {
  int start = 0;
  int style = -1;
  std::vector<int> votes;
};

struct Recognition {
  std::vector<int> votes;  // per style, summed over windows
  int best = -1;           // style with the most votes
  int windows = 0;
  double paper_threshold = 0;  // (9/5) h x windows
  bool accepted_paper = false;
  double agreement = 0;  // votes[best] / (crucial DOF x windows)
  double distance = 0;   // mean per-cell DTW distance to the best style's crucial templates
  int nearest = -1;      // style of the smallest mean crucial-DOF distance (calibrated rule)
  double nearest_distance = 0;
  double nearest_agreement = 0;        // share of crucial-DOF votes for `nearest`
  double novelty = 0;                  // nearest_distance / nearest_agreement (calibrated rule)
  std::vector<double> style_distance;  // per style: mean per-cell distance of its nearest template set
  bool accepted_calibrated = false;
  std::vector<WindowVotes> window_votes;
  bool accepted(Rule r) const { return r == Rule::paper ? accepted_paper : accepted_calibrated; }
  // The style each rule names: Alg. 3's most votes, or the calibrated rule's
  // nearest templates (sum of crucial-DOF distances).
  int style(Rule r) const { return r == Rule::paper ? best : nearest; }
};

// The calibrated rule's score: mean per-cell distance to the nearest style's
// templates over the share of crucial-DOF votes for it (shares below
// kMinAgreement count as kMinAgreement).
constexpr double kMinAgreement = 0.01;
double novelty(double distance, double agreement);

// The calibrated rule as a vote count, like the paper's threshold: the votes
// the nearest style needs at its distance (version-1 models: the agreement
// share times the crucial DOF and windows).
double calibrated_vote_threshold(const Model& model, const Recognition& r);

// An immutable recogniser: a model with its templates packed once.
// recognize() is const and may run on several threads at once.
class Recognizer {
 public:
  explicit Recognizer(Model model);
  const Model& model() const { return model_; }
  // threads == 1: the packed templates; more (<= 0: all cores): the DTW
  // pair batch over the templates (the same results).
  Recognition recognize(const Clip& clip, int threads = 1) const;

 private:
  Model model_;
};

// Features of `clip` (AMC, full layout) against the model; resampled to the
// model's rate when it differs. One thread uses Model::packed (packed on the
// fly when out of date).
Recognition recognize(const Model& model, const Clip& clip, int threads = 1);

}  // namespace motiongen::discriminator
