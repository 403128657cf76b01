#include "generator/bench_probes.h"

#include "generator/net.h"

namespace motiongen::generator {

struct TrainingStepProbe::State {
  State(const Settings& settings, int features)
      : net(features, settings),
        optimizer(net->parameters(), torch::optim::AdamOptions(settings.lr).weight_decay(settings.weight_decay)) {}
  Net net;
  torch::optim::Adam optimizer;
  torch::Tensor x, y;
};

namespace {

// Torch seeded with 1 on the settings' threads, as every probe starts.
const Settings& seeded(const Settings& settings) {
  torch::manual_seed(1);
  torch::set_num_threads(settings.threads);
  return settings;
}

}  // namespace

TrainingStepProbe::TrainingStepProbe(const Settings& settings, int features, int batch, int frames)
    : state_(std::make_unique<State>(seeded(settings), features)) {
  state_->net->train();
  state_->x = torch::rand({batch, frames, features});
  state_->y = torch::rand({batch, features});
}
TrainingStepProbe::~TrainingStepProbe() = default;

void TrainingStepProbe::step() {
  state_->optimizer.zero_grad();
  torch::Tensor loss = torch::mse_loss(state_->net->forward(state_->x, torch::Tensor()).first, state_->y);
  loss.backward();
  state_->optimizer.step();
}

struct LibtorchStepProbe::State {
  explicit State(Net module) : net(std::move(module)) {}
  Net net;
  torch::Tensor y, h;
};

LibtorchStepProbe::LibtorchStepProbe(const Settings& settings, int features)
    : state_(std::make_unique<State>(Net(features, seeded(settings)))) {
  state_->net->eval();
  torch::NoGradGuard ng;
  const torch::Tensor x = torch::rand({1, 1, features});
  std::tie(state_->y, state_->h) = state_->net->forward(x, torch::Tensor());
}
LibtorchStepProbe::~LibtorchStepProbe() = default;

void LibtorchStepProbe::step() {
  torch::NoGradGuard ng;
  auto next = state_->net->forward(state_->y.unsqueeze(1), state_->h);
  state_->y = next.first;
  state_->h = next.second;
}

FastNet random_fast_net(const Settings& settings, int features) {
  Net net(features, seeded(settings));
  net->eval();
  return fast_net(net, settings);
}

}  // namespace motiongen::generator
