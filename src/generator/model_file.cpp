// The generator model file: settings, layout and named tensors as CBOR in a
// checksummed container, read and validated without torch.
#include "generator/model_file.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "mocap/cbor.h"
#include "motiongen/mocap/container.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/text.h"

namespace motiongen::generator {

namespace {

// Version 2: a model whose predictions need a reader that knows
// Settings::dct_absolute (older readers would skip the key and predict
// wrongly); every other model is still written as version 1, byte for byte.
const ContainerKind kKind{"MOTIONGEN-GEN\n\0\0", 2, "generator model"};
const ContainerKind kKindV1{"MOTIONGEN-GEN\n\0\0", 1, "generator model"};

using nlohmann::json;

int int_at(const json& j, const char* key) {
  return json_int<int>(j.at(key), std::string("generator model's setting '") + key + "'");
}

template <typename T>
void require_finite(const std::vector<T>& v, const std::string& what) {
  for (T x : v)
    if (!std::isfinite(x)) throw Error("generator model's " + what + " holds a number that is not finite");
}

json settings_json(const Settings& s) {
  json j = {{"arch", arch_name(s.arch)},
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
  // Absent at their defaults, so older recipes' files stay byte for byte.
  if (s.loss != Loss::mse) j["loss"] = loss_name(s.loss);
  if (s.velocity_loss != 0) j["velocity_loss"] = s.velocity_loss;
  if (s.dct_absolute) j["dct_input"] = "absolute";
  if (s.short_context != 0) j["short_context"] = s.short_context;
  return j;
}

Settings settings_from(const json& js) {
  Settings s;
  s.arch = arch_from_name(js.at("arch").get<std::string>());
  s.layers = int_at(js, "layers");
  s.hidden = int_at(js, "hidden");
  s.dropout = js.at("dropout").get<double>();
  s.window = int_at(js, "window");
  s.rate_step = int_at(js, "rate_step");
  s.rollout = int_at(js, "rollout");
  s.relative_to_seed_mean = js.at("relative_to_seed_mean").get<bool>();
  s.relu_output = js.at("relu_output").get<bool>();
  s.clip_grad = js.at("clip_grad").get<double>();
  s.epochs = int_at(js, "epochs");
  s.batch = int_at(js, "batch");
  s.lr = js.at("lr").get<double>();
  s.weight_decay = js.at("weight_decay").get<double>();
  s.seed = json_int<unsigned>(js.at("seed"), "generator model's setting 'seed'");
  s.window_stride = int_at(js, "window_stride");
  s.uniform_scale = js.value("uniform_scale", false);  // absent in older files
  s.zero_init_output = js.value("zero_init_output", false);
  s.root = root_frame_from_name(js.value("root", std::string("world")));
  s.tempo = js.value("tempo", std::vector<double>{1.0});
  s.mirror = js.value("mirror", false);
  s.heading_seconds = js.value("heading_seconds", 1.0);
  s.ema = js.value("ema", 0.0);
  s.loss = loss_from_name(js.value("loss", std::string("mse")));  // absent in older files
  s.velocity_loss = js.value("velocity_loss", 0.0);
  const std::string dct_input = js.value("dct_input", std::string("relative"));
  if (dct_input != "relative" && dct_input != "absolute")
    throw Error("generator model's dct_input '" + dct_input + "' is not relative or absolute");
  s.dct_absolute = dct_input == "absolute";
  s.short_context = js.value("short_context", 0.0);
  require_finite(std::vector<double>{s.dropout, s.clip_grad, s.lr, s.weight_decay, s.heading_seconds, s.ema,
                                     s.velocity_loss, s.short_context},
                 "settings");
  s.validate();
  if (s.arch == Arch::dct && s.rollout == Settings::kAutoRollout)
    throw Error("generator model's DCT predictor has no horizon (rollout)");
  return s;
}

void read_tensors(const json& params, ModelFile& f) {
  const auto want = model_tensor_shapes(static_cast<int>(f.feature_names.size()), f.settings);
  if (params.size() != want.size())
    throw Error("generator model has " + std::to_string(params.size()) + " tensors, expected " +
                std::to_string(want.size()));
  std::vector<bool> seen(want.size(), false);
  for (const auto& p : params) {
    ModelTensor t;
    t.name = p.at("name").get<std::string>();
    std::size_t k = 0;
    while (k < want.size() && want[k].first != t.name) ++k;
    if (k == want.size()) throw Error("generator model has an unknown tensor " + text::quote(t.name));
    if (seen[k]) throw Error("generator model has tensor " + text::quote(t.name) + " twice");
    seen[k] = true;
    const auto& shape = p.at("shape");
    if (!shape.is_array()) throw Error("generator model tensor " + text::quote(t.name) + " has no shape");
    for (const auto& d : shape)
      t.shape.push_back(json_int<std::int64_t>(d, "generator model tensor " + text::quote(t.name) + "'s shape"));
    if (t.shape != want[k].second)
      throw Error("generator model tensor " + text::quote(t.name) + " has the wrong shape");
    t.data = p.at("data").get<std::vector<float>>();
    std::int64_t numel = 1;
    for (std::int64_t d : t.shape) numel *= d;
    if (static_cast<std::int64_t>(t.data.size()) != numel)
      throw Error("generator model tensor " + text::quote(t.name) + " has the wrong size");
    require_finite(t.data, "tensor " + text::quote(t.name));
    f.tensors.push_back(std::move(t));
  }
}

ModelFile parse_document(const json& j) {
  ModelFile f;
  f.settings = settings_from(j.at("settings"));
  f.style = j.at("style").get<std::string>();
  f.fps = j.at("fps").get<double>();
  if (!(std::isfinite(f.fps) && f.fps > 0)) throw Error("generator model's fps is not a positive number");
  f.feature_names = j.at("features").get<std::vector<std::string>>();
  if (f.feature_names.empty()) throw Error("generator model has no features");
  f.norm_min = j.at("norm_min").get<std::vector<float>>();
  f.norm_max = j.at("norm_max").get<std::vector<float>>();
  if (f.norm_min.size() != f.feature_names.size() || f.norm_max.size() != f.feature_names.size())
    throw Error("generator model's normalisation does not match its features");
  require_finite(f.norm_min, "normalisation");
  require_finite(f.norm_max, "normalisation");
  if (j.contains("reference_ranges")) {
    const auto& r = j.at("reference_ranges");
    f.reference_names = r.at("names").get<std::vector<std::string>>();
    f.reference_min = r.at("min").get<std::vector<float>>();
    f.reference_max = r.at("max").get<std::vector<float>>();
    if (f.reference_min.size() != f.reference_names.size() || f.reference_max.size() != f.reference_names.size())
      throw Error("generator model's reference ranges do not match their names");
    require_finite(f.reference_min, "reference ranges");
    require_finite(f.reference_max, "reference ranges");
  }
  if (j.contains("skeleton_asf")) f.skeleton_asf = j.at("skeleton_asf").get<std::string>();
  read_tensors(j.at("parameters"), f);
  return f;
}

}  // namespace

std::vector<std::pair<std::string, std::vector<std::int64_t>>> model_tensor_shapes(int features, const Settings& s) {
  const std::int64_t f = features, h = s.hidden;
  std::vector<std::pair<std::string, std::vector<std::int64_t>>> out;
  if (s.arch == Arch::dct) {
    const std::int64_t n = s.model_window() + s.rollout;
    out.push_back({"fc_in.weight", {f, f}});
    out.push_back({"fc_in.bias", {f}});
    for (int l = 0; l < s.layers; ++l) {
      const std::string k = "blocks." + std::to_string(l) + ".";
      out.push_back({k + "temporal.weight", {n, n}});
      out.push_back({k + "temporal.bias", {n}});
      out.push_back({k + "norm.weight", {f}});
      out.push_back({k + "norm.bias", {f}});
    }
    out.push_back({"fc_out.weight", {f, f}});
    out.push_back({"fc_out.bias", {f}});
    return out;
  }
  for (int l = 0; l < s.layers; ++l) {
    const std::string k = std::to_string(l);
    out.push_back({"gru.weight_ih_l" + k, {3 * h, l == 0 ? f : h}});
    out.push_back({"gru.weight_hh_l" + k, {3 * h, h}});
    out.push_back({"gru.bias_ih_l" + k, {3 * h}});
    out.push_back({"gru.bias_hh_l" + k, {3 * h}});
  }
  out.push_back({"dense.weight", {f, h}});
  out.push_back({"dense.bias", {f}});
  return out;
}

void write_model_file(const std::string& path, const ModelFile& f) {
  json j;
  j["settings"] = settings_json(f.settings);
  j["style"] = f.style;
  j["fps"] = f.fps;
  j["features"] = f.feature_names;
  j["norm_min"] = f.norm_min;
  j["norm_max"] = f.norm_max;
  if (!f.reference_names.empty())
    j["reference_ranges"] = {{"names", f.reference_names}, {"min", f.reference_min}, {"max", f.reference_max}};
  if (!f.skeleton_asf.empty()) j["skeleton_asf"] = f.skeleton_asf;
  json params = json::array();
  for (const ModelTensor& t : f.tensors) params.push_back({{"name", t.name}, {"shape", t.shape}, {"data", t.data}});
  j["parameters"] = params;
  const auto cbor = json::to_cbor(j);
  write_container(path, f.settings.dct_absolute ? kKind : kKindV1, std::string(cbor.begin(), cbor.end()));
}

ModelFile read_model_file(const std::string& path) { return parse_model_file(read_file(path), path); }

ModelFile parse_model_file(const std::string& bytes, const std::string& path) {
  const std::string payload = parse_container(bytes, path, kKind);
  try {
    return parse_document(cbor_document(payload));
  } catch (const json::exception& e) {
    throw Error(std::string("corrupt generator model: ") + e.what(), path);
  } catch (const Error& e) {
    if (!e.file().empty()) throw;
    rethrow_with_file(e, path);
  }
}

}  // namespace motiongen::generator
