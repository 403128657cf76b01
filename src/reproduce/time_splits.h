// Table 4's long takes split in time, written as AMC files with their own
// manifest (DIR/data/MANIFEST.tsv) so that ordinary commands can read them.
#pragma once

#include <string>
#include <vector>

#include "motiongen/eval/protocols.h"
#include "motiongen/mocap/manifest.h"

namespace motiongen::reproduce {

// Writes TRIAL-train.amc (the first part) and TRIAL-test.amc (the last, one
// gap after it) of each take found in the manifest, with the ASFs and the
// manifest, under `dir`; returns the trial ids (e.g. 91_10) that were split.
std::vector<std::string> write_time_splits(const Manifest& manifest, const std::vector<eval::TimeSplitTake>& takes,
                                           const std::string& dir);

}  // namespace motiongen::reproduce
