// The generator model file without torch: a container (mocap/container.h)
// holding a CBOR document with the settings, style, fps, feature layout,
// normalisation, reference ranges and the network's named float tensors.
// Reading validates all a network needs before one is built: the settings
// (Settings::validate and its caps), finite numbers, and exactly the tensors,
// with the shapes, that model_tensor_shapes lists. Internal.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "motiongen/generator/generator.h"

namespace motiongen::generator {

struct ModelTensor {
  std::string name;
  std::vector<std::int64_t> shape;
  std::vector<float> data;  // row-major, as many as the shape says
};

struct ModelFile {
  Settings settings;
  std::string style;
  double fps = 120;
  std::vector<std::string> feature_names;
  std::vector<float> norm_min, norm_max;  // per feature
  // RootFrame::heading: the world-frame root features' training ranges.
  std::vector<std::string> reference_names;
  std::vector<float> reference_min, reference_max;
  std::string skeleton_asf;          // ASF text of the training skeleton ("" in older files)
  std::vector<ModelTensor> tensors;  // in the file's order
};

// The named tensors (libtorch's parameter names and shapes) of the network
// for `features` channels with settings s, in its parameter order.
std::vector<std::pair<std::string, std::vector<std::int64_t>>> model_tensor_shapes(int features, const Settings& s);

void write_model_file(const std::string& path, const ModelFile& file);
// Throw Error naming the file.
ModelFile read_model_file(const std::string& path);
ModelFile parse_model_file(const std::string& bytes, const std::string& path);  // a file's bytes in memory

}  // namespace motiongen::generator
