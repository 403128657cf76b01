// Discriminator model files.
#pragma once

#include <string>

#include "motiongen/discriminator/model.h"

namespace motiongen::discriminator {

// Versioned, checksummed model file. load() throws Error naming the file.
void save(const Model& model, const std::string& path);
Model load(const std::string& path);

}  // namespace motiongen::discriminator
