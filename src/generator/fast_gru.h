// A plain batch-1 inference path for the generator's network (eval mode):
// the GRU stack (PyTorch gate semantics) and the dense head as matrix-vector
// products on contiguous float arrays, copied once from the trained weights.
// One step allocates nothing; the weights are immutable after construction,
// so one FastNet serves any number of threads, each with its own FastState.
// No torch here: net.cpp (fast_net) fills it from the libtorch module, which stays
// the reference (see Model::set_inference).
#pragma once

#include <string>
#include <vector>

namespace motiongen::generator {

class FastNet {
 public:
  FastNet() = default;
  // PyTorch-layout tensors (row-major): for each layer l, weight_ih [3H, in_l]
  // (in_0 = features, else H), weight_hh [3H, H], bias_ih [3H], bias_hh [3H]
  // (gate order r, z, n); dense weight [features, H], dense bias [features].
  // `residual`: output = input frame + dense; `relu`: ReLU on the output
  // (after the residual addition, as the libtorch module does).
  struct LayerWeights {
    const float* weight_ih;
    const float* weight_hh;
    const float* bias_ih;
    const float* bias_hh;
  };
  FastNet(int features, int hidden, const std::vector<LayerWeights>& layers, const float* dense_weight,
          const float* dense_bias, bool residual, bool relu);

  bool empty() const { return layers_.empty(); }
  int features() const { return features_; }
  int hidden() const { return hidden_; }
  int layers() const { return static_cast<int>(layers_.size()); }

  // Per-sequence state: the hidden state of every layer plus scratch.
  struct State {
    std::vector<float> h;       // layers x H
    std::vector<float> gi, gh;  // 3H each
  };
  State make_state() const;      // zero hidden state (a fresh sequence)
  static void reset(State& st);  // back to the zero hidden state

  // One GRU step of every layer on the frame `x` (features values), state
  // carried in `st`. With `y` not null, also the dense head's output
  // (features values) for this step; `y` must not overlap `x`.
  void step(const float* x, State& st, float* y) const;

 private:
  struct Layer {
    int in = 0;
    std::vector<float> wih_t;  // in x 3H: column j of weight_ih, contiguous
    std::vector<float> whh_t;  // H x 3H
    std::vector<float> bih, bhh;
  };
  int features_ = 0, hidden_ = 0;
  std::vector<Layer> layers_;
  std::vector<float> dense_t_;  // H x features
  std::vector<float> dense_b_;
  bool residual_ = false, relu_ = false;
};

}  // namespace motiongen::generator
