// Generator features of AMC clips (rotational DOF, root velocity and height;
// RootFrame::heading: the root's heading relative to its running mean).
#pragma once

#include <vector>

#include "motiongen/generator/generator.h"

namespace motiongen::generator {

// Every `step`-th frame from `phase`, as a clip at fps / step.
Clip subsample(const Clip& clip, int step, int phase);

// The weight per frame of the heading's running mean: an exponential mean
// with a time constant of `seconds`, at `fps`.
double heading_alpha(double fps, double seconds);

// Generator features; for RootFrame::heading also the running mean heading
// before each frame (`mean_before`, degrees) and after the last one
// (`mean_after`), and the world-frame features of the same clip (`world`).
Clip features_of(const Clip& clip, RootFrame root, double heading_seconds, std::vector<double>* mean_before = nullptr,
                 double* mean_after = nullptr, Clip* world = nullptr);

}  // namespace motiongen::generator
