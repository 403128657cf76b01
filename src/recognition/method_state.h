// A trained method's state as a recognizer file holds it (a JSON value
// written as CBOR), and the readers that rebuild each kind from it. Large
// float arrays travel as byte strings (little-endian float32).
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "motiongen/discriminator/model.h"
#include "motiongen/recognition/method.h"

namespace motiongen::recognition {

struct MethodState {
  nlohmann::json j = nlohmann::json::object();
};

nlohmann::json floats_json(const std::vector<float>& v);
// Throws Error naming `what` when the value is not a byte string of whole floats.
std::vector<float> floats_from(const nlohmann::json& v, const std::string& what);

// The part of a discriminator model that turns raw clips into normalised
// features (rate, channel names, normaliser; its settings are the spec's).
nlohmann::json shell_json(const discriminator::Model& shell);
discriminator::Model shell_from(const nlohmann::json& j, const MethodSpec& spec);

nlohmann::json spec_json(const MethodSpec& spec);
MethodSpec spec_from(const nlohmann::json& j);  // validated

// {"spec", "styles", "state"} of a trained method, and back (threads: what
// scoring uses). Throws Error for an inconsistent state.
nlohmann::json method_json(const Method& method);
std::unique_ptr<Method> method_from_json(const nlohmann::json& j, int threads);

// Per kind, from its state (spec and styles already read).
std::unique_ptr<Method> voter_from_state(const MethodSpec& spec, std::vector<std::string> styles,
                                         const nlohmann::json& state, int threads);
std::unique_ptr<Method> knn_dtw_from_state(const MethodSpec& spec, std::vector<std::string> styles,
                                           const nlohmann::json& state, int threads);
std::unique_ptr<Method> minirocket_from_state(const MethodSpec& spec, std::vector<std::string> styles,
                                              const nlohmann::json& state);
std::unique_ptr<Method> ensemble_from_state(const MethodSpec& spec, std::vector<std::string> styles,
                                            const nlohmann::json& state, int threads);

}  // namespace motiongen::recognition
