// The discriminator evaluation protocol: repeated seeded splits by trial
// (CMU), leave-one-subject/actor-out, open-set rejection, with the 1-NN-DTW
// baseline on the same splits.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "motiongen/discriminator/discriminator.h"
#include "motiongen/mocap/dataset.h"

namespace motiongen::eval {

struct Split {
  std::string name;              // "seed 3", "hold out actor bd"
  std::vector<int> train, test;  // indices into the known clips
};

struct MethodScore {
  std::string name;
  std::vector<double> accuracy;             // per split: correct and accepted / test clips
  std::vector<double> false_reject;         // per split: known test clips rejected
  std::vector<double> unknown_reject;       // per split: unknown clips rejected (open set)
  std::vector<std::vector<int>> confusion;  // [true][predicted], last column "rejected"
};

using Log = std::function<void(const std::string&)>;

// One style left out of training: how often its clips come back "not in the
// database", and how often the known test clips are rejected.
struct OpenSetRun {
  std::string left_out;
  std::string held_out_subject;
  int unknown_clips = 0;
  double unknown_reject_paper = 0, unknown_reject_calibrated = 0;
  double false_reject_paper = 0, false_reject_calibrated = 0;
  // Known styles the left-out clips came nearest to (the calibrated rule's
  // `nearest`), most frequent first, with their clip counts, rejected clips
  // included: what an unseen style resembles most.
  std::vector<std::pair<std::string, int>> taken_for;
};

// One row per run: left-out style, held-out subject, clips, rejected (both
// rules), known rejected, and the styles the left-out clips came nearest to.
std::string open_set_csv(const std::vector<OpenSetRun>& runs);

// One clip's calibrated-rule decision (for decisions.csv): what the
// discriminator named, the scores behind it, and whether it was accepted.
struct Decision {
  std::string split, file, truth;  // truth: the clip's manifest style
  bool known = true;               // its style is in the model
  std::string nearest;
  double distance = 0, agreement = 0, novelty = 0, novelty_limit = 0;
  bool accepted = false;
  std::vector<std::string> styles;     // the model's
  std::vector<double> style_distance;  // per model style: mean per-cell distance of its nearest set
  std::vector<double> style_share;     // per model style: share of crucial-DOF votes
};

struct DiscriminatorReport {
  std::string dataset;
  std::vector<std::string> styles;
  std::vector<std::string> splits;
  std::vector<MethodScore> methods;
  std::vector<std::string> crucial_joints;  // of the first split's model
  std::string crucial_rule;
  discriminator::Model first_model;  // the first split's model (templates, Alg. 2 table)
  std::vector<OpenSetRun> open_set;  // leave-one-style-out runs (HDM05)
  std::vector<Decision> decisions;   // every test and unknown clip of every split
  double seconds = 0;
};

// For each style in turn: train on the other styles without `subjects[k]`
// (k cycles), test that subject's known clips and every clip of the left-out style.
// Decisions are appended to `decisions` when it is given.
std::vector<OpenSetRun> leave_one_style_out(const std::vector<DatasetClip>& known,
                                            const std::vector<std::string>& styles,
                                            const std::vector<std::string>& subjects,
                                            const discriminator::Settings& settings, const Log& log,
                                            std::vector<Decision>* decisions = nullptr);

// Known clips (styles of the model) and unknown clips (styles not in it).
DiscriminatorReport evaluate_discriminator(const std::vector<DatasetClip>& known,
                                           const std::vector<DatasetClip>& unknown,
                                           const std::vector<std::string>& styles, const std::vector<Split>& splits,
                                           const discriminator::Settings& settings, const Log& log);

// 70/30 within each style by trial, `repeats` seeded random splits.
std::vector<Split> random_splits(const std::vector<DatasetClip>& known, const std::vector<std::string>& styles,
                                 int repeats, unsigned seed, double train_fraction = 0.7);
// One split per subject: that subject's clips are the test side.
std::vector<Split> leave_one_subject_out(const std::vector<DatasetClip>& known,
                                         const std::vector<std::string>& subjects);

std::string report_json(const DiscriminatorReport& r);
std::string decisions_csv(const std::vector<Decision>& d);

}  // namespace motiongen::eval
