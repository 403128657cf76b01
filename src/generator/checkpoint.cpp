#include "generator/checkpoint.h"

#include <sstream>

#include <ATen/CPUGeneratorImpl.h>
#include <nlohmann/json.hpp>

#include "motiongen/mocap/container.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"

namespace motiongen::generator {

namespace {

const ContainerKind kCheckpoint{"MOTIONGEN-GCKP\n\0", 1, "generator checkpoint"};

// A checkpoint's list of tensors as float arrays, and back (shaped like
// `like`; a different count or size is another model's checkpoint).
nlohmann::json tensors_json(const std::vector<torch::Tensor>& ts) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& t : ts) {
    const torch::Tensor c = t.contiguous();
    out.push_back(std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel()));
  }
  return out;
}
std::vector<torch::Tensor> tensors_from_json(const nlohmann::json& j, const std::vector<torch::Tensor>& like,
                                             const std::string& path) {
  if (j.size() != like.size()) throw Error("checkpoint was made with another model size", path);
  std::vector<torch::Tensor> out;
  for (std::size_t i = 0; i < like.size(); ++i) {
    const auto v = j[i].get<std::vector<float>>();
    if (static_cast<long>(v.size()) != like[i].numel())
      throw Error("checkpoint was made with another model size", path);
    out.push_back(torch::from_blob(const_cast<float*>(v.data()), like[i].sizes(), torch::kFloat).clone());
  }
  return out;
}

std::string module_bytes(Net& net) {
  std::ostringstream os;
  torch::save(net, os);
  return os.str();
}

std::string optimizer_bytes(torch::optim::Adam& opt) {
  torch::serialize::OutputArchive ar;
  opt.save(ar);
  std::ostringstream os;
  ar.save_to(os);
  return os.str();
}

std::vector<std::uint8_t> as_bytes(const std::string& s) { return std::vector<std::uint8_t>(s.begin(), s.end()); }

}  // namespace

void write_checkpoint(const std::string& path, const Checkpoint& state, Net& net, torch::optim::Adam& optimizer) {
  nlohmann::json j;
  j["style"] = state.style;
  j["windows"] = state.windows;
  j["epoch"] = state.epoch;
  j["best_loss"] = state.best_loss;
  j["best_epoch"] = state.best_epoch;
  nlohmann::json eps = nlohmann::json::array();
  for (const auto& e : state.epochs) eps.push_back({e.epoch, e.train_loss, e.val_loss, e.seconds});
  j["epochs"] = eps;
  j["model"] = nlohmann::json::binary(as_bytes(module_bytes(net)));
  j["optimizer"] = nlohmann::json::binary(as_bytes(optimizer_bytes(optimizer)));
  std::ostringstream rs;
  rs << state.rng;
  j["rng"] = rs.str();
  const torch::Tensor st = at::detail::getDefaultCPUGenerator().get_state();
  j["torch_rng"] = nlohmann::json::binary(
      std::vector<std::uint8_t>(st.data_ptr<std::uint8_t>(), st.data_ptr<std::uint8_t>() + st.numel()));
  j["order"] = state.order;
  j["best"] = tensors_json(state.best);
  j["ema"] = state.average.decay;
  if (state.average.on()) {
    j["average"] = tensors_json(state.average.tensors);
    j["average_steps"] = state.average.steps;
  }
  const auto cbor = nlohmann::json::to_cbor(j);
  write_container(path, kCheckpoint, std::string(cbor.begin(), cbor.end()));
}

void read_checkpoint(const std::string& path, Checkpoint& state, Net& net, torch::optim::Adam& optimizer) {
  read_checkpoint_bytes(read_file(path), path, state, net, optimizer);
}

void read_checkpoint_bytes(const std::string& bytes, const std::string& path, Checkpoint& state, Net& net,
                           torch::optim::Adam& optimizer) {
  const std::string payload = parse_container(bytes, path, kCheckpoint);
  try {
    const nlohmann::json j = nlohmann::json::from_cbor(payload);
    if (j.at("style").get<std::string>() != state.style || j.at("windows").get<int>() != state.windows)
      throw Error("checkpoint was made with other clips or settings", path);
    state.epoch = j.at("epoch").get<int>();
    state.best_loss = j.at("best_loss").get<double>();
    state.best_epoch = j.at("best_epoch").get<int>();
    for (const auto& e : j.at("epochs")) {
      EpochReport er;
      er.epoch = e.at(0).get<int>();
      er.train_loss = e.at(1).get<double>();
      er.val_loss = e.at(2).get<double>();
      er.seconds = e.at(3).get<double>();
      state.epochs.push_back(er);
    }
    {
      const auto b = j.at("model").get_binary();
      std::istringstream is(std::string(b.begin(), b.end()));
      torch::load(net, is);
    }
    {
      const auto b = j.at("optimizer").get_binary();
      std::istringstream is(std::string(b.begin(), b.end()));
      torch::serialize::InputArchive ar;
      ar.load_from(is);
      optimizer.load(ar);
    }
    {
      std::istringstream is(j.at("rng").get<std::string>());
      is >> state.rng;
      const auto b = j.at("torch_rng").get_binary();
      torch::Tensor st = torch::empty({static_cast<long>(b.size())}, torch::kUInt8);
      std::copy(b.begin(), b.end(), st.data_ptr<std::uint8_t>());
      at::Generator gen = at::detail::getDefaultCPUGenerator();  // a handle on the default generator
      gen.set_state(st);
    }
    const auto order_saved = j.at("order").get<std::vector<int>>();
    if (order_saved.size() == state.order.size()) state.order = order_saved;
    const auto params = net->parameters();
    state.best.clear();
    if (!j.at("best").empty()) state.best = tensors_from_json(j.at("best"), params, path);
    const double ema = j.value("ema", 0.0);
    if (ema != state.average.decay)
      throw Error("checkpoint was made with weight-average decay " + std::to_string(ema) + ", not " +
                      std::to_string(state.average.decay),
                  path);
    if (state.average.on()) {
      state.average.steps = j.at("average_steps").get<long long>();
      state.average.tensors = tensors_from_json(j.at("average"), params, path);
    }
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("corrupt generator checkpoint: ") + e.what(), path);
  }
}

}  // namespace motiongen::generator
