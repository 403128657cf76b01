// A Model's accessors, its file (save, load: the Net from generator/model_file.h)
// and a model from given tensors.
#include <string>
#include <vector>

#include "generator/model_file.h"
#include "generator/model_impl.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/error.h"

namespace motiongen::generator {

Model::Model() : impl_(std::make_unique<Impl>()) {}
Model::~Model() = default;
Model::Model(Model&&) noexcept = default;
Model& Model::operator=(Model&&) noexcept = default;
const Settings& Model::settings() const { return impl_->settings; }
const std::string& Model::style() const { return impl_->style; }
double Model::fps() const { return impl_->fps; }
const std::shared_ptr<const Skeleton>& Model::skeleton() const { return impl_->skeleton; }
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
  ModelFile f;
  f.settings = m.settings;
  f.style = m.style;
  f.fps = m.fps;
  f.feature_names = m.names;
  f.norm_min = m.norm.min;
  f.norm_max = m.norm.max;
  f.reference_names = m.reference_names;
  f.reference_min = m.reference_min;
  f.reference_max = m.reference_max;
  if (m.skeleton) f.skeleton_asf = write_asf(*m.skeleton);
  for (const auto& p : m.net->named_parameters()) {
    const torch::Tensor t = p.value().detach().contiguous();
    f.tensors.push_back(
        {p.key(), t.sizes().vec(), std::vector<float>(t.data_ptr<float>(), t.data_ptr<float>() + t.numel())});
  }
  write_model_file(path, f);
}

// The file is validated (tensor names and shapes included) before the Net is built.
Model Model::load(const std::string& path) {
  ModelFile f = read_model_file(path);
  Model model;
  Impl& m = *model.impl();
  m.settings = f.settings;
  m.style = std::move(f.style);
  m.fps = f.fps;
  m.names = std::move(f.feature_names);
  m.norm.min = std::move(f.norm_min);
  m.norm.max = std::move(f.norm_max);
  m.reference_names = std::move(f.reference_names);
  m.reference_min = std::move(f.reference_min);
  m.reference_max = std::move(f.reference_max);
  if (!f.skeleton_asf.empty()) {
    try {
      m.skeleton = parse_asf(f.skeleton_asf);
    } catch (const Error& e) {
      throw Error("corrupt generator model: its skeleton: " + e.reason(), path);
    }
  }
  m.net = Net(static_cast<int>(m.names.size()), m.settings);
  auto named = m.net->named_parameters();
  if (f.tensors.size() != named.size())
    throw Error("generator model has " + std::to_string(f.tensors.size()) + " tensors, expected " +
                    std::to_string(named.size()),
                path);
  torch::NoGradGuard ng;
  for (const ModelTensor& t : f.tensors) {
    torch::Tensor* p = named.find(t.name);
    if (!p || p->sizes().vec() != t.shape)
      throw Error("generator model tensor '" + t.name + "' does not fit the network", path);
    p->copy_(torch::from_blob(const_cast<float*>(t.data.data()), p->sizes(), torch::kFloat));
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

std::vector<std::pair<std::string, std::vector<float>>> Model::parameters() const {
  std::vector<std::pair<std::string, std::vector<float>>> out;
  for (const auto& item : impl_->net->named_parameters()) {
    const torch::Tensor t = item.value().detach().contiguous();
    out.emplace_back(item.key(), std::vector<float>(t.data_ptr<float>(), t.data_ptr<float>() + t.numel()));
  }
  return out;
}

}  // namespace motiongen::generator
