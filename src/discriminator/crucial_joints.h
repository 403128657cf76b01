// Alg. 2: crucial joints from per-DOF nearest-template accuracy (Eqs. 4-5).
#pragma once

#include <string>
#include <vector>

#include "discriminator/calibration.h"
#include "discriminator/samples.h"
#include "discriminator/template_sets.h"
#include "motiongen/discriminator/model.h"
#include "motiongen/discriminator/settings.h"

namespace motiongen::discriminator {

// The joint a channel belongs to ("lfemur.rx" -> "lfemur").
std::string joint_of(const std::string& channel);

// Joints whose every DOF reaches the threshold in `ranking` (per channel),
// or, when fewer than min_crucial_joints do, that many best-ranked joints
// (by mean DOF accuracy, then worst DOF); `rule` says which.
struct CrucialChoice {
  std::vector<std::string> joints;
  std::string rule;
};
CrucialChoice rank_joints(const std::vector<std::string>& channels, const std::vector<double>& ranking,
                          const Settings& settings);

// Alg. 2 on the training windows against the model's templates and (with
// crucial_by out_of_fold) on the held-out windows against their fold's:
// sets the model's crucial joints and channels and the accuracy table and
// rule of model.diagnostics.
void choose_crucial_joints(const std::vector<const Sample*>& windows, const FoldTemplates& folds, Model& model);

}  // namespace motiongen::discriminator
