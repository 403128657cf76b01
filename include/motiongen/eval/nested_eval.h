// Nested evaluation of recognition: in each outer split, every setting and
// the method itself are chosen by an inner cross-validation on that split's
// training clips alone (recognition/selection.h); the outer test clips are
// scored once, by the choice already made. Beside the overall choice
// ("auto"), each method kind's own inner winner is trained and scored the
// same way, so the kinds compare in one run; the RBF-SVM baseline runs on
// the same splits (closed set, nothing chosen).
#pragma once

#include <string>
#include <vector>

#include "motiongen/eval/discriminator_eval.h"
#include "motiongen/recognition/selection.h"

namespace motiongen::eval {

struct NestedSettings {
  std::string grid = "full";     // recognition::named_grid
  discriminator::Settings base;  // what the grid does not vary
  double target_false_reject = 0.05;
  int threads = 0;                                  // <= 0: all cores
  unsigned seed = 1;                                // inner trial folds
  std::vector<recognition::MethodSpec> candidates;  // non-empty: this grid instead of the named one
  recognition::Trainer trainer;                     // empty: recognition::train_method
  bool svm_baseline = true;                         // the RBF-SVM row
};

// One outer split's selection.
struct NestedFold {
  std::string split;
  std::string inner_rule;
  std::vector<std::string> labels;                                          // per candidate
  std::vector<double> inner_accuracy, inner_accepted_right, inner_seconds;  // -1: left out
  std::vector<std::string> inner_error;  // why a candidate was left out ("" when scored)
  std::string chosen;                    // the overall winner's label
  std::vector<std::string> limits_basis;
};

struct NestedMethod {
  std::string name;                         // "auto", "paper", "voter", "knn_dtw", "minirocket", "ensemble", "svm"
  std::vector<std::string> chosen;          // per split: the candidate's label
  std::vector<double> accuracy;             // per split: accepted with the right style / known test clips
  std::vector<double> closed_set;           // per split: named right, rejection ignored
  std::vector<double> false_reject;         // per split: known test clips rejected
  std::vector<double> unknown_reject;       // per split (unknown clips only): rejected at the limits used
  std::vector<double> auroc;                // per split (unknown clips only): known vs unknown by margin
  std::vector<double> unknown_reject_at_5;  // per split: unknown rejected when 5 % of known test clips are
  std::vector<double> train_seconds;        // per split: training the chosen candidate on the outer side
  std::vector<std::vector<int>> confusion;  // [true][named], last column "rejected"
};

struct NestedOpenSet {
  std::string left_out, held_out_subject, chosen;
  int unknown_clips = 0, known_clips = 0;
  double unknown_reject = 0, false_reject = 0, auroc = 0, unknown_reject_at_5 = 0;
  std::vector<double> known_margin, unknown_margin;
};

struct NestedReport {
  std::string dataset;
  std::vector<std::string> styles, splits, grid;
  std::vector<NestedFold> folds;
  std::vector<NestedMethod> methods;  // methods[0] is "auto"
  std::vector<NestedOpenSet> open_set;
  std::vector<recognition::MethodSpec> chosen_specs;  // per split (not written)
  double pooled_open_set_auroc = 0;                   // every open-set run's margins together
  double seconds = 0;
};

NestedReport evaluate_nested(const std::vector<DatasetClip>& known, const std::vector<DatasetClip>& unknown,
                             const std::vector<std::string>& styles, const std::vector<Split>& splits,
                             const NestedSettings& settings, const Log& log);

// Each style left out in turn (the actor held out cycles as in
// leave_one_style_out), with the method `report` chose in the outer split of
// that actor ("hold out subject X"); its limits from an inner
// cross-validation of that one candidate on the reduced training side.
void nested_open_set(const std::vector<DatasetClip>& known, const std::vector<std::string>& styles,
                     const std::vector<std::string>& subjects, const NestedSettings& settings, NestedReport& report,
                     const Log& log);

// summary.json's "nested" object: the grid, each outer split's inner
// scores and choice, each method's outer figures, the open-set runs.
std::string nested_json(const NestedReport& report);
// One row per outer split and candidate: its inner scores and whether it won.
std::string nested_candidates_csv(const NestedReport& report);

}  // namespace motiongen::eval
