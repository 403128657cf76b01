// RBF-SVM baseline (libsvm): each clip's normalised feature DOF resampled to
// a fixed number of frames and flattened; C and gamma chosen by 3-fold cross
// validation on the training side only.
#pragma once

#include <vector>

#include "motiongen/mocap/clip.h"

namespace motiongen::eval {

struct SvmBaseline {
  int frames = 20;  // samples per DOF after resampling
  // Trains on (clip, label) pairs; returns predicted labels of `test`.
  std::vector<int> fit_predict(const std::vector<const Clip*>& train, const std::vector<int>& labels,
                               const std::vector<const Clip*>& test) const;
};

// A clip's channels resampled to `frames` time steps, frame-major.
std::vector<double> fixed_length_vector(const Clip& clip, int frames);

}  // namespace motiongen::eval
