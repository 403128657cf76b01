// The settings of the CMU-Mocap benchmark's model selection
// (benchmark_selection.h). Torch-free, so that the CLI shows the defaults
// without loading torch.
#pragma once

#include <limits>
#include <vector>

namespace motiongen::eval {

struct BenchmarkSelectionSettings {
  // Training budget of each candidate, minutes (its settings' max_minutes are
  // replaced by it; <= 0: the candidate's own).
  double candidate_minutes = 4;
  // Validation: of each train action with at least `min_files` files, one file
  // drawn with `seed` (about 20 % of an action's 5 files).
  int min_files = 3;
  unsigned seed = 1;
  // Frames between the starts of the validation windows (50 observed + 25).
  int window_stride = 10;
  // Clamp margins tried on each candidate (normalised units; infinity: none).
  std::vector<double> clamp_margins = {0.0, 0.25, std::numeric_limits<double>::infinity()};
  void validate() const;  // throws Error
};

}  // namespace motiongen::eval
