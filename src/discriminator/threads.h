// Thread counts of the discriminator's parallel stages.
#pragma once

#include <omp.h>

namespace motiongen::discriminator {

// <= 0: all cores.
inline int thread_count(int threads) { return threads > 0 ? threads : omp_get_max_threads(); }

}  // namespace motiongen::discriminator
