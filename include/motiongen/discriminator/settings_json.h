// Discriminator settings as JSON: what model files write, and the reader
// that fills settings missing from older files with the values those files
// were trained with. Throws Error (settings::validate) for invalid values;
// nlohmann::json::exception for a missing key or a wrong type.
#pragma once

#include <nlohmann/json.hpp>

#include "motiongen/discriminator/settings.h"

namespace motiongen::discriminator {

nlohmann::json settings_json(const Settings& s);
Settings settings_from_json(const nlohmann::json& j);

}  // namespace motiongen::discriminator
