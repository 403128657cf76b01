// Access to the shared real data (../shared/mocap) for tests.
#pragma once

#include <string>
#include <vector>

#include "mocap/manifest.h"

namespace motiongen::test {

// Folder holding MANIFEST.tsv (compiled in; MOTIONGEN_DATA_DIR overrides).
std::string data_dir();
std::string data_path(const std::string& relative);
const Manifest& manifest();  // loaded once
// Rows whose path ends in `.ext`.
std::vector<const ManifestRow*> rows_with_extension(const std::string& ext);

}  // namespace motiongen::test
