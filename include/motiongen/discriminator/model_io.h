// Discriminator model files.
#pragma once

#include <string>

#include "motiongen/discriminator/model.h"

namespace motiongen::discriminator {

// Versioned, checksummed model file. load() throws Error naming the file;
// save() refuses a model read from a version-1 file (its rule is not written).
void save(const Model& model, const std::string& path);
Model load(const std::string& path);
// The same on a model file's bytes already in memory; path names it in errors.
Model load_from_bytes(const std::string& bytes, const std::string& path);

}  // namespace motiongen::discriminator
