// The discriminator's enum options by name, shared by `discriminator train`,
// `recognize`, `eval discriminator` and `run`.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "motiongen/discriminator/settings.h"
#include "motiongen/mocap/error.h"

namespace motiongen::cli {

inline const std::map<std::string, discriminator::TemplateMethod>& template_methods() {
  static const std::map<std::string, discriminator::TemplateMethod> names = {
      {"paper", discriminator::TemplateMethod::paper}, {"dba", discriminator::TemplateMethod::dba}};
  return names;
}
inline const std::map<std::string, discriminator::Rule>& decision_rules() {
  static const std::map<std::string, discriminator::Rule> names = {{"paper", discriminator::Rule::paper},
                                                                   {"calibrated", discriminator::Rule::calibrated}};
  return names;
}
inline const std::map<std::string, discriminator::CrucialBy>& crucial_rankings() {
  static const std::map<std::string, discriminator::CrucialBy> names = {
      {"training", discriminator::CrucialBy::training}, {"out-of-fold", discriminator::CrucialBy::out_of_fold}};
  return names;
}

// The value of `name` in `names` (the option's IsMember check has already run).
template <class Enum>
Enum enum_from_name(const std::map<std::string, Enum>& names, const std::string& name) {
  const auto found = names.find(name);
  if (found == names.end()) throw Error("unknown value '" + name + "'");
  return found->second;
}

}  // namespace motiongen::cli
