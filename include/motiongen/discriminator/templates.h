// Mean templates of one DOF: the paper's Alg. 1 (Eq. 2) or DBA.
#pragma once

#include <vector>

#include "motiongen/discriminator/settings.h"
#include "motiongen/dtw/dtw.h"

namespace motiongen::discriminator {

// Template building on one DOF (exposed for tests): sequences of any lengths;
// the template takes the time axis of seqs[reference] (reference < 0: the
// longest sequence).
std::vector<float> build_template(const std::vector<std::vector<float>>& seqs, TemplateMethod method,
                                  const dtw::Band& band, int iterations = 10, int reference = -1);

}  // namespace motiongen::discriminator
