// The baselines of the repair experiment: a gap of the channels of `bones` in
// frames [first, last] (0-based, inclusive) filled by linear and by cubic
// (Catmull-Rom) interpolation between the frames around it. Other channels
// keep their values.
#pragma once

#include <string>
#include <vector>

#include "motiongen/mocap/clip.h"

namespace motiongen::eval {

Clip repair_linear(const Clip& clip, const std::vector<std::string>& bones, int first, int last);
// Linear where the gap touches either end of the clip.
Clip repair_cubic(const Clip& clip, const std::vector<std::string>& bones, int first, int last);

}  // namespace motiongen::eval
