#include "generator/net.h"

#include <string>
#include <vector>

#include "motiongen/mocap/error.h"

namespace motiongen::generator {

NetImpl::NetImpl(int features, const Settings& s) : residual(s.arch == Arch::residual), relu(s.relu_output) {
  gru = register_module("gru", torch::nn::GRU(torch::nn::GRUOptions(features, s.hidden)
                                                  .num_layers(s.layers)
                                                  .batch_first(true)
                                                  .dropout(s.layers > 1 ? s.dropout : 0.0)));
  drop = register_module("drop", torch::nn::Dropout(s.dropout));
  dense = register_module("dense", torch::nn::Linear(s.hidden, features));
}

std::pair<torch::Tensor, torch::Tensor> NetImpl::forward(const torch::Tensor& x, const torch::Tensor& h) {
  auto res = h.defined() ? gru->forward(x, h) : gru->forward(x);
  const torch::Tensor out = std::get<0>(res);
  torch::Tensor y = dense->forward(drop->forward(out.select(1, out.size(1) - 1)));
  if (residual) y = x.select(1, x.size(1) - 1) + y;
  if (relu) y = torch::relu(y);
  return {y, std::get<1>(res)};
}

FastNet fast_net(Net& net, const Settings& s) {
  torch::NoGradGuard ng;
  auto named = net->named_parameters();
  std::vector<torch::Tensor> keep;  // contiguous copies, alive until FastNet has copied them
  const auto ptr = [&](const std::string& name) {
    const torch::Tensor* t = named.find(name);
    if (!t) throw Error("generator network has no tensor '" + name + "'");
    keep.push_back(t->detach().to(torch::kFloat).contiguous());
    return static_cast<const float*>(keep.back().data_ptr<float>());
  };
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

}  // namespace motiongen::generator
