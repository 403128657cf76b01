// Trained methods as JSON values of a recognizer file: the spec, the styles
// and each kind's state.
#include <cstring>

#include "mocap/cbor.h"
#include "motiongen/discriminator/settings_json.h"
#include "motiongen/mocap/error.h"
#include "recognition/method_state.h"

namespace motiongen::recognition {

using nlohmann::json;

json floats_json(const std::vector<float>& v) {
  std::vector<std::uint8_t> bytes(v.size() * 4);
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::uint32_t u = 0;
    std::memcpy(&u, &v[i], 4);
    for (int b = 0; b < 4; ++b) bytes[i * 4 + static_cast<std::size_t>(b)] = static_cast<std::uint8_t>(u >> (8 * b));
  }
  return json::binary(std::move(bytes));
}

std::vector<float> floats_from(const json& v, const std::string& what) {
  if (!v.is_binary() || v.get_binary().size() % 4 != 0) throw Error(what + ": not a byte string of floats");
  const auto& bytes = v.get_binary();
  std::vector<float> out(bytes.size() / 4);
  for (std::size_t i = 0; i < out.size(); ++i) {
    std::uint32_t u = 0;
    for (int b = 0; b < 4; ++b) u |= static_cast<std::uint32_t>(bytes[i * 4 + static_cast<std::size_t>(b)]) << (8 * b);
    std::memcpy(&out[i], &u, 4);
    if (!std::isfinite(out[i])) throw Error(what + ": a value is not finite");
  }
  return out;
}

json shell_json(const discriminator::Model& shell) {
  return {{"fps", shell.fps},
          {"channels", shell.channels},
          {"norm_min", floats_json(shell.normalizer.min)},
          {"norm_max", floats_json(shell.normalizer.max)}};
}

discriminator::Model shell_from(const json& j, const MethodSpec& spec) {
  discriminator::Model m;
  m.settings = spec.settings;
  m.fps = j.at("fps").get<double>();
  m.channels = j.at("channels").get<std::vector<std::string>>();
  m.normalizer.min = floats_from(j.at("norm_min"), "feature ranges");
  m.normalizer.max = floats_from(j.at("norm_max"), "feature ranges");
  if (!(std::isfinite(m.fps) && m.fps > 0) || m.channels.empty() || m.normalizer.min.size() != m.channels.size() ||
      m.normalizer.max.size() != m.channels.size())
    throw Error("inconsistent feature reader (rate, channels and ranges)");
  return m;
}

json spec_json(const MethodSpec& spec) {
  json j = {{"kind", method_kind_name(spec.kind)},
            {"settings", discriminator::settings_json(spec.settings)},
            {"k", spec.k},
            {"minirocket",
             {{"features", spec.minirocket.features},
              {"max_dilations_per_kernel", spec.minirocket.max_dilations_per_kernel},
              {"seed", spec.minirocket.seed}}},
            {"resample_frames", spec.resample_frames},
            {"mirror", spec.mirror},
            {"ridge", {{"alphas", spec.ridge.alphas}, {"folds", spec.ridge.folds}}},
            {"members", json::array()}};
  for (const MethodSpec& m : spec.members) j["members"].push_back(spec_json(m));
  return j;
}

MethodSpec spec_from(const json& j) {
  MethodSpec s;
  s.kind = method_kind_from_name(j.at("kind").get<std::string>());
  s.settings = discriminator::settings_from_json(j.at("settings"));
  s.k = json_int<int>(j.at("k"), "k");
  const json& mr = j.at("minirocket");
  s.minirocket.features = json_int<int>(mr.at("features"), "MiniRocket features");
  s.minirocket.max_dilations_per_kernel = json_int<int>(mr.at("max_dilations_per_kernel"), "MiniRocket dilations");
  s.minirocket.seed = json_int<std::uint32_t>(mr.at("seed"), "MiniRocket seed");
  s.resample_frames = json_int<int>(j.at("resample_frames"), "resample_frames");
  s.mirror = j.at("mirror").get<bool>();
  s.ridge.alphas = j.at("ridge").at("alphas").get<std::vector<double>>();
  s.ridge.folds = json_int<int>(j.at("ridge").at("folds"), "ridge folds");
  for (const json& m : j.at("members")) s.members.push_back(spec_from(m));
  s.validate();
  return s;
}

json method_json(const Method& method) {
  MethodState state;
  method.write_state(state);
  return {{"spec", spec_json(method.spec())}, {"styles", method.styles()}, {"state", std::move(state.j)}};
}

std::unique_ptr<Method> method_from_json(const json& j, int threads) {
  const MethodSpec spec = spec_from(j.at("spec"));
  std::vector<std::string> styles = j.at("styles").get<std::vector<std::string>>();
  if (styles.size() < 2) throw Error("a method of fewer than two styles");
  const json& state = j.at("state");
  switch (spec.kind) {
    case MethodKind::paper:
    case MethodKind::voter:
      return voter_from_state(spec, std::move(styles), state, threads);
    case MethodKind::knn_dtw:
      return knn_dtw_from_state(spec, std::move(styles), state, threads);
    case MethodKind::minirocket:
      return minirocket_from_state(spec, std::move(styles), state);
    case MethodKind::ensemble:
      return ensemble_from_state(spec, std::move(styles), state, threads);
  }
  throw Error("unknown recognition method");
}

}  // namespace motiongen::recognition
