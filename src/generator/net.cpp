#include "generator/net.h"

#include <string>
#include <vector>

#include "generator/dct.h"
#include "motiongen/mocap/error.h"

namespace motiongen::generator {

DctBlockImpl::DctBlockImpl(int features, int coefficients, double dropout) {
  temporal = register_module("temporal", torch::nn::Linear(coefficients, coefficients));
  norm = register_module("norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({features})));
  drop = register_module("drop", torch::nn::Dropout(dropout));
}

torch::Tensor DctBlockImpl::forward(const torch::Tensor& c) {
  // The dense layer acts on the coefficient axis: [B, N, F] -> [B, F, N] and back.
  const torch::Tensor t = temporal->forward(c.transpose(1, 2)).transpose(1, 2);
  return c + drop->forward(norm->forward(t));
}

NetImpl::NetImpl(int features, const Settings& s)
    : dct(s.arch == Arch::dct), residual(s.arch == Arch::residual), relu(s.relu_output), absolute(s.dct_absolute) {
  if (dct) {
    if (s.rollout < 1) throw Error("the DCT predictor needs its horizon (rollout) resolved");
    observed = s.model_window();
    horizon = s.rollout;
    const int n = observed + horizon;
    fc_in = register_module("fc_in", torch::nn::Linear(features, features));
    blocks = register_module("blocks", torch::nn::ModuleList());
    for (int l = 0; l < s.layers; ++l) blocks->push_back(DctBlock(features, n, s.dropout));
    fc_out = register_module("fc_out", torch::nn::Linear(features, features));
    const std::vector<double> d = dct_matrix(n);
    basis = register_buffer("basis", torch::tensor(d, torch::kDouble).reshape({n, n}).to(torch::kFloat));
    basis_row_sums = basis.sum(1).view({1, -1, 1});
    return;
  }
  gru = register_module("gru", torch::nn::GRU(torch::nn::GRUOptions(features, s.hidden)
                                                  .num_layers(s.layers)
                                                  .batch_first(true)
                                                  .dropout(s.layers > 1 ? s.dropout : 0.0)));
  drop = register_module("drop", torch::nn::Dropout(s.dropout));
  dense = register_module("dense", torch::nn::Linear(s.hidden, features));
}

std::pair<torch::Tensor, torch::Tensor> NetImpl::forward(const torch::Tensor& x, const torch::Tensor& h) {
  if (dct) throw Error("the DCT predictor predicts blocks (forward_block), not single frames");
  auto res = h.defined() ? gru->forward(x, h) : gru->forward(x);
  const torch::Tensor out = std::get<0>(res);
  torch::Tensor y = dense->forward(drop->forward(out.select(1, out.size(1) - 1)));
  if (residual) y = x.select(1, x.size(1) - 1) + y;
  if (relu) y = torch::relu(y);
  return {y, std::get<1>(res)};
}

torch::Tensor NetImpl::forward_block(const torch::Tensor& x) {
  const torch::Tensor last = x.slice(1, observed - 1, observed);  // [B, 1, F]
  // The window relative to its last frame, padded with it over the horizon
  // (zeros): only the observed columns of the basis meet non-zero frames.
  torch::Tensor c = torch::matmul(basis.slice(1, 0, observed), x - last);  // [B, N, F]
  // Absolute: the padded window itself, D (z + 1 last) = D z + (D 1) last.
  if (absolute) c = c + basis_row_sums * last;
  c = fc_in->forward(c);
  for (const auto& b : *blocks) c = b->as<DctBlock>()->forward(c);
  c = fc_out->forward(c);
  // Inverse DCT (D^T) of the horizon's frames.
  return last + torch::matmul(basis.slice(1, observed, observed + horizon).t(), c);
}

void zero_output_layer(Net& net) {
  torch::NoGradGuard ng;
  torch::nn::Linear& out = net->dct ? net->fc_out : net->dense;
  out->weight.zero_();
  out->bias.zero_();
}

namespace {

// Contiguous float copies of named parameters, alive as long as the holder.
struct TensorPointers {
  explicit TensorPointers(Net& net) : named(net->named_parameters()) {}
  const float* operator()(const std::string& name) {
    const torch::Tensor* t = named.find(name);
    if (!t) throw Error("generator network has no tensor '" + name + "'");
    keep.push_back(t->detach().to(torch::kFloat).contiguous());
    return static_cast<const float*>(keep.back().data_ptr<float>());
  }
  torch::OrderedDict<std::string, torch::Tensor> named;
  std::vector<torch::Tensor> keep;
};

}  // namespace

FastNet fast_net(Net& net, const Settings& s) {
  torch::NoGradGuard ng;
  TensorPointers ptr(net);
  std::vector<FastNet::LayerWeights> layers;
  for (int l = 0; l < s.layers; ++l) {
    const std::string k = std::to_string(l);
    layers.push_back(
        {ptr("gru.weight_ih_l" + k), ptr("gru.weight_hh_l" + k), ptr("gru.bias_ih_l" + k), ptr("gru.bias_hh_l" + k)});
  }
  const float* dw = ptr("dense.weight");
  const float* db = ptr("dense.bias");
  return FastNet(static_cast<int>(net->dense->weight.size(0)), s.hidden, layers, dw, db, net->residual, net->relu);
}

FastDct fast_dct_net(Net& net, const Settings& s) {
  torch::NoGradGuard ng;
  TensorPointers ptr(net);
  std::vector<FastDct::BlockWeights> blocks;
  for (int l = 0; l < s.layers; ++l) {
    const std::string k = "blocks." + std::to_string(l) + ".";
    blocks.push_back(
        {ptr(k + "temporal.weight"), ptr(k + "temporal.bias"), ptr(k + "norm.weight"), ptr(k + "norm.bias")});
  }
  const float* iw = ptr("fc_in.weight");
  const float* ib = ptr("fc_in.bias");
  const float* ow = ptr("fc_out.weight");
  const float* ob = ptr("fc_out.bias");
  return FastDct(static_cast<int>(net->fc_in->weight.size(0)), net->observed, net->horizon, iw, ib, blocks, ow, ob,
                 net->absolute);
}

}  // namespace motiongen::generator
