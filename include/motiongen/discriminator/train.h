// Training a discriminator from labelled clips.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "motiongen/discriminator/model.h"
#include "motiongen/discriminator/settings.h"
#include "motiongen/mocap/clip.h"

namespace motiongen::discriminator {

struct TrainingClip {
  std::string id;  // trial id; folds never split one
  std::string subject;
  std::string style;
  Clip clip;  // AMC clip (full skeleton layout)
};

using Progress = std::function<void(const std::string&)>;

// Trains on clips whose style is in `styles` (others are ignored).
Model train(const std::vector<TrainingClip>& clips, const std::vector<std::string>& styles, const Settings& settings,
            const Progress& progress = {});

}  // namespace motiongen::discriminator
