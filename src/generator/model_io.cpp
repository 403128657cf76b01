// A Model's accessors, its file (save, load) and a model from given tensors.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "generator/model_impl.h"
#include "motiongen/mocap/container.h"
#include "motiongen/mocap/error.h"

namespace motiongen::generator {

namespace {

const ContainerKind kKind{"MOTIONGEN-GEN\n\0\0", 1, "generator model"};

}  // namespace

Model::Model() : impl_(std::make_unique<Impl>()) {}
Model::~Model() = default;
Model::Model(Model&&) noexcept = default;
Model& Model::operator=(Model&&) noexcept = default;
const Settings& Model::settings() const { return impl_->settings; }
const std::string& Model::style() const { return impl_->style; }
double Model::fps() const { return impl_->fps; }
const std::vector<std::string>& Model::feature_names() const { return impl_->names; }
const std::vector<float>& Model::feature_min() const { return impl_->norm.min; }
const std::vector<float>& Model::feature_max() const { return impl_->norm.max; }
bool Model::training_range(const std::string& name, float* min, float* max) const {
  const Impl& m = *impl_;
  for (std::size_t k = 0; k < m.names.size(); ++k)
    if (m.names[k] == name) {
      *min = m.norm.min[k];
      *max = m.norm.max[k];
      return true;
    }
  for (std::size_t k = 0; k < m.reference_names.size(); ++k)
    if (m.reference_names[k] == name) {
      *min = m.reference_min[k];
      *max = m.reference_max[k];
      return true;
    }
  return false;
}

void Model::set_inference(Inference inference) { impl_->inference = inference; }
Inference Model::inference() const { return impl_->inference; }

void Model::save(const std::string& path) const {
  const Impl& m = *impl_;
  const Settings& s = m.settings;
  nlohmann::json j;
  j["settings"] = {{"arch", arch_name(s.arch)},
                   {"layers", s.layers},
                   {"hidden", s.hidden},
                   {"dropout", s.dropout},
                   {"window", s.window},
                   {"rate_step", s.rate_step},
                   {"rollout", s.rollout},
                   {"relative_to_seed_mean", s.relative_to_seed_mean},
                   {"relu_output", s.relu_output},
                   {"clip_grad", s.clip_grad},
                   {"epochs", s.epochs},
                   {"batch", s.batch},
                   {"lr", s.lr},
                   {"weight_decay", s.weight_decay},
                   {"seed", s.seed},
                   {"window_stride", s.window_stride},
                   {"uniform_scale", s.uniform_scale},
                   {"zero_init_output", s.zero_init_output},
                   {"root", root_frame_name(s.root)},
                   {"tempo", s.tempo},
                   {"mirror", s.mirror},
                   {"heading_seconds", s.heading_seconds},
                   {"ema", s.ema}};
  j["style"] = m.style;
  j["fps"] = m.fps;
  j["features"] = m.names;
  j["norm_min"] = m.norm.min;
  j["norm_max"] = m.norm.max;
  if (!m.reference_names.empty())
    j["reference_ranges"] = {{"names", m.reference_names}, {"min", m.reference_min}, {"max", m.reference_max}};
  nlohmann::json params = nlohmann::json::array();
  for (const auto& p : m.net->named_parameters()) {
    const torch::Tensor t = p.value().detach().contiguous();
    params.push_back({{"name", p.key()},
                      {"shape", t.sizes().vec()},
                      {"data", std::vector<float>(t.data_ptr<float>(), t.data_ptr<float>() + t.numel())}});
  }
  j["parameters"] = params;
  const auto cbor = nlohmann::json::to_cbor(j);
  write_container(path, kKind, std::string(cbor.begin(), cbor.end()));
}

Model Model::load(const std::string& path) {
  const std::string payload = read_container(path, kKind);
  Model model;
  Impl& m = *model.impl();
  try {
    const nlohmann::json j = nlohmann::json::from_cbor(payload);
    const auto& js = j.at("settings");
    Settings& s = m.settings;
    s.arch = arch_from_name(js.at("arch").get<std::string>());
    s.layers = js.at("layers").get<int>();
    s.hidden = js.at("hidden").get<int>();
    s.dropout = js.at("dropout").get<double>();
    s.window = js.at("window").get<int>();
    s.rate_step = js.at("rate_step").get<int>();
    s.rollout = js.at("rollout").get<int>();
    s.relative_to_seed_mean = js.at("relative_to_seed_mean").get<bool>();
    s.relu_output = js.at("relu_output").get<bool>();
    s.clip_grad = js.at("clip_grad").get<double>();
    s.epochs = js.at("epochs").get<int>();
    s.batch = js.at("batch").get<int>();
    s.lr = js.at("lr").get<double>();
    s.weight_decay = js.at("weight_decay").get<double>();
    s.seed = js.at("seed").get<unsigned>();
    s.window_stride = js.at("window_stride").get<int>();
    s.uniform_scale = js.value("uniform_scale", false);  // absent in older files
    s.zero_init_output = js.value("zero_init_output", false);
    s.root = root_frame_from_name(js.value("root", std::string("world")));
    s.tempo = js.value("tempo", std::vector<double>{1.0});
    s.mirror = js.value("mirror", false);
    s.heading_seconds = js.value("heading_seconds", 1.0);
    s.ema = js.value("ema", 0.0);
    s.validate();
    m.style = j.at("style").get<std::string>();
    m.fps = j.at("fps").get<double>();
    m.names = j.at("features").get<std::vector<std::string>>();
    m.norm.min = j.at("norm_min").get<std::vector<float>>();
    m.norm.max = j.at("norm_max").get<std::vector<float>>();
    if (m.norm.min.size() != m.names.size() || m.norm.max.size() != m.names.size())
      throw Error("generator model's normalisation does not match its features", path);
    if (j.contains("reference_ranges")) {
      const auto& r = j.at("reference_ranges");
      m.reference_names = r.at("names").get<std::vector<std::string>>();
      m.reference_min = r.at("min").get<std::vector<float>>();
      m.reference_max = r.at("max").get<std::vector<float>>();
      if (m.reference_min.size() != m.reference_names.size() || m.reference_max.size() != m.reference_names.size())
        throw Error("generator model's reference ranges do not match their names", path);
    }
    m.net = Net(static_cast<int>(m.names.size()), s);
    auto named = m.net->named_parameters();
    const auto& params = j.at("parameters");
    if (params.size() != named.size())
      throw Error(
          "generator model has " + std::to_string(params.size()) + " tensors, expected " + std::to_string(named.size()),
          path);
    torch::NoGradGuard ng;
    for (const auto& p : params) {
      const std::string name = p.at("name").get<std::string>();
      torch::Tensor* t = named.find(name);
      if (!t) throw Error("generator model has an unknown tensor '" + name + "'", path);
      const auto data = p.at("data").get<std::vector<float>>();
      if (static_cast<long>(data.size()) != t->numel())
        throw Error("generator model tensor '" + name + "' has the wrong size", path);
      t->copy_(torch::from_blob(const_cast<float*>(data.data()), t->sizes(), torch::kFloat));
    }
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("corrupt generator model: ") + e.what(), path);
  }
  m.freeze();
  return model;
}

Model Model::from_parameters(const Settings& settings, const std::vector<std::string>& feature_names,
                             const std::vector<std::pair<std::string, std::vector<float>>>& tensors) {
  settings.validate();
  Model model;
  Impl& m = *model.impl();
  m.settings = settings;
  m.names = feature_names;
  m.norm.min.assign(feature_names.size(), 0.0f);
  m.norm.max.assign(feature_names.size(), 1.0f);
  m.net = Net(static_cast<int>(feature_names.size()), settings);
  auto named = m.net->named_parameters();
  torch::NoGradGuard ng;
  for (const auto& [name, data] : tensors) {
    torch::Tensor* t = named.find(name);
    if (!t) throw Error("unknown tensor '" + name + "'");
    if (static_cast<long>(data.size()) != t->numel()) throw Error("tensor '" + name + "' has the wrong size");
    t->copy_(torch::from_blob(const_cast<float*>(data.data()), t->sizes(), torch::kFloat));
  }
  m.freeze();
  return model;
}

}  // namespace motiongen::generator
