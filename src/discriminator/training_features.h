// The features a model compares, of raw clips and of a training set.
#pragma once

#include <string>
#include <vector>

#include "motiongen/discriminator/model.h"
#include "motiongen/discriminator/settings.h"
#include "motiongen/discriminator/train.h"
#include "motiongen/mocap/clip.h"

namespace motiongen::discriminator {

// The features a model compares, before normalisation.
Clip feature_clip(const Clip& clip, const Settings& settings);

// Normalised features of every training clip of one of model.styles, at the
// first such clip's rate (others resampled to it).
struct TrainingFeatures {
  std::vector<Clip> clips;
  std::vector<int> style;            // per clip, into model.styles
  std::vector<std::string> subject;  // per clip
};
// Sets model.fps, model.channels and model.normalizer (fitted on these
// clips); throws Error when a style has no clip.
TrainingFeatures training_features(const std::vector<TrainingClip>& input, Model& model);

}  // namespace motiongen::discriminator
