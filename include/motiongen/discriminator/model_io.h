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
// The bytes save() writes (a model held inside another file); path names it in errors.
std::string to_bytes(const Model& model, const std::string& path = "");
// Whether `path` is a discriminator model file (by its magic number).
bool is_model_file(const std::string& path);

}  // namespace motiongen::discriminator
