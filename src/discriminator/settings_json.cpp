// Discriminator settings as JSON, for the model files that hold them.
#include "motiongen/discriminator/settings_json.h"

#include "mocap/cbor.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/text.h"

namespace motiongen::discriminator {

using nlohmann::json;

namespace {

int setting_int(const json& j, const char* key) {
  return json_int<int>(j.at(key), std::string("setting '") + key + "'");
}
int setting_int_or(const json& j, const char* key, int fallback) {
  return json_int_or(j, key, fallback, std::string("setting '") + key + "'");
}

}  // namespace

json settings_json(const Settings& s) {
  return {{"window", s.window},
          {"stride", s.stride},
          {"band_radius", s.band_radius},
          {"full_band", s.full_band},
          {"template", method_name(s.method)},
          {"features", features::kind_name(s.features)},
          {"crucial_threshold", s.crucial_threshold},
          {"min_crucial_joints", s.min_crucial_joints},
          {"dba_iterations", s.dba_iterations},
          {"templates_per_style", s.templates_per_style},
          {"center", s.center},
          {"root_motion", s.root_motion},
          {"max_clustered_windows", s.max_clustered_windows},
          {"short_crop", s.short_crop},
          {"short_crop_stride", s.short_crop_stride},
          {"crucial_by", s.crucial_by == CrucialBy::out_of_fold ? "out-of-fold" : "training"},
          {"calibration_folds", s.calibration_folds},
          {"target_false_reject", s.target_false_reject}};
}

Settings settings_from_json(const json& j) {
  Settings s;
  s.window = setting_int(j, "window");
  s.stride = setting_int(j, "stride");
  s.band_radius = setting_int(j, "band_radius");
  s.full_band = j.at("full_band").get<bool>();
  s.method = j.at("template").get<std::string>() == "dba" ? TemplateMethod::dba : TemplateMethod::paper;
  s.features = features::kind_from_name(j.at("features").get<std::string>());
  s.crucial_threshold = j.at("crucial_threshold").get<double>();
  s.min_crucial_joints = setting_int(j, "min_crucial_joints");
  s.dba_iterations = setting_int(j, "dba_iterations");
  s.templates_per_style = setting_int_or(j, "templates_per_style", 1);
  s.center = j.value("center", false);
  s.root_motion = j.value("root_motion", false);
  s.max_clustered_windows = setting_int_or(j, "max_clustered_windows", 600);  // what files before the setting used
  s.short_crop = setting_int_or(j, "short_crop", 0);                // files before the setting: whole short clips
  s.short_crop_stride = setting_int_or(j, "short_crop_stride", 8);  // what files before the setting used
  const std::string by = j.value("crucial_by", std::string("training"));
  if (by != "training" && by != "out-of-fold") throw Error("unknown crucial_by " + text::quote(by));
  s.crucial_by = by == "out-of-fold" ? CrucialBy::out_of_fold : CrucialBy::training;
  s.calibration_folds = setting_int(j, "calibration_folds");
  s.target_false_reject = j.at("target_false_reject").get<double>();
  s.validate();
  return s;
}

}  // namespace motiongen::discriminator
