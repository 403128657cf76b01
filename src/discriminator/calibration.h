// Out-of-fold data: folds of the training clips, template sets rebuilt
// without each fold's clips, and the calibrated rule's novelty limit.
#pragma once

#include <string>
#include <vector>

#include "discriminator/samples.h"
#include "discriminator/template_sets.h"
#include "motiongen/discriminator/model.h"

namespace motiongen::discriminator {

// Folds hold out whole subjects when every style has clips of two or more
// subjects (so the limits see what a new performer looks like), else clips
// (shuffled with a fixed seed, `asked` folds).
struct Folds {
  std::vector<int> of_clip;  // fold of each clip
  int count = 0;
  bool by_subject = false;
  std::string description() const;  // "folds by subject (n)" or "folds by clip (n)"
};
Folds assign_folds(const std::vector<int>& clip_style, const std::vector<std::string>& clip_subject, int asked);

// Per fold: the samples it holds out and the template sets built from the
// material of every other fold (none when it holds out nothing).
struct FoldTemplates {
  std::vector<TemplateSets> sets;
  std::vector<std::vector<const Sample*>> held;
};
FoldTemplates build_fold_templates(const Folds& folds, const TrainingSamples& samples, int styles, int channels,
                                   const Settings& settings);

// The q quantile of v, linearly interpolated between neighbours (0 when empty).
double quantile(std::vector<double> v, double q);

// The calibrated rule's limit from the held-out clips scored against their
// fold's templates: sets model.novelty_limit and the out-of-fold counts of
// model.diagnostics; returns how many clips the limit was taken over.
// Throws Error when no held-out clip is named right.
std::size_t calibrate_novelty(const FoldTemplates& folds, const std::vector<int>& clip_style, Model& model);

}  // namespace motiongen::discriminator
