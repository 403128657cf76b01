// What a Model holds: its settings, feature layout and normalisation, the
// torch module and its batch-1 copy. Internal (torch).
#pragma once

#include <string>
#include <vector>

#include "generator/fast_gru.h"
#include "generator/net.h"
#include "motiongen/features/features.h"
#include "motiongen/generator/generator.h"

namespace motiongen::generator {

struct Model::Impl {
  Settings settings;
  std::string style;
  double fps = 120;
  std::vector<std::string> names;
  features::Normalizer norm;
  // RootFrame::heading: the world-frame root features' training ranges (see
  // Model::training_range).
  std::vector<std::string> reference_names;
  std::vector<float> reference_min, reference_max;
  std::shared_ptr<const Skeleton> skeleton;  // the training clips' ASF (null in older files)
  mutable Net net{nullptr};                  // forward() is not const in libtorch
  FastNet fast;                              // net's weights for batch-1 inference, set by freeze()
  FastDct fast_dct;                          // the same for Arch::dct
  Inference inference = Inference::fast;
  // The module is final (trained or loaded): eval mode, the fast copy made.
  void freeze() {
    net->eval();
    if (settings.arch == Arch::dct)
      fast_dct = fast_dct_net(net, settings);
    else
      fast = fast_net(net, settings);
  }
};

}  // namespace motiongen::generator
