// Discriminator model files: the container of mocap/container.h holding a
// CBOR document (settings, styles, normalisation, templates, crucial DOF,
// thresholds).
#include <cmath>
#include <nlohmann/json.hpp>

#include "motiongen/discriminator/model_io.h"
#include "motiongen/mocap/container.h"
#include "motiongen/mocap/error.h"

namespace motiongen::discriminator {

namespace {

// Version 2 added template sets (several templates per style); version 1
// files hold one set per style in style order.
const ContainerKind kKind{"MOTIONGEN-DISC\n\0", 2, "discriminator model"};

using nlohmann::json;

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

Settings settings_from(const json& j) {
  Settings s;
  s.window = j.at("window").get<int>();
  s.stride = j.at("stride").get<int>();
  s.band_radius = j.at("band_radius").get<int>();
  s.full_band = j.at("full_band").get<bool>();
  s.method = j.at("template").get<std::string>() == "dba" ? TemplateMethod::dba : TemplateMethod::paper;
  s.features = features::kind_from_name(j.at("features").get<std::string>());
  s.crucial_threshold = j.at("crucial_threshold").get<double>();
  s.min_crucial_joints = j.at("min_crucial_joints").get<int>();
  s.dba_iterations = j.at("dba_iterations").get<int>();
  s.templates_per_style = j.value("templates_per_style", 1);
  s.center = j.value("center", false);
  s.root_motion = j.value("root_motion", false);
  s.max_clustered_windows = j.value("max_clustered_windows", 600);  // what files before the setting used
  s.short_crop = j.value("short_crop", 0);                          // files before the setting: whole short clips
  s.short_crop_stride = j.value("short_crop_stride", 8);            // what files before the setting used
  const std::string by = j.value("crucial_by", std::string("training"));
  if (by != "training" && by != "out-of-fold") throw Error("unknown crucial_by '" + by + "'");
  s.crucial_by = by == "out-of-fold" ? CrucialBy::out_of_fold : CrucialBy::training;
  s.calibration_folds = j.at("calibration_folds").get<int>();
  s.target_false_reject = j.at("target_false_reject").get<double>();
  s.validate();
  return s;
}

}  // namespace

void save(const Model& m, const std::string& path) {
  json j;
  j["settings"] = settings_json(m.settings);
  j["fps"] = m.fps;
  j["styles"] = m.styles;
  j["channels"] = m.channels;
  j["norm_min"] = m.normalizer.min;
  j["norm_max"] = m.normalizer.max;
  j["templates"] = m.templates;
  j["template_style"] = m.template_style;
  j["channel_accuracy"] = m.diagnostics.channel_accuracy;
  j["channel_accuracy_oof"] = m.diagnostics.channel_accuracy_oof;
  j["crucial_joints"] = m.crucial_joints;
  j["crucial_channels"] = m.crucial_channels;
  j["crucial_rule"] = m.diagnostics.crucial_rule;
  j["novelty_limit"] = m.novelty_limit;
  j["calibration"] = m.diagnostics.calibration;
  j["oof_clips"] = m.diagnostics.oof_clips;
  j["oof_correct"] = m.diagnostics.oof_correct;
  j["oof_ratio"] = m.diagnostics.oof_ratio;
  j["short_clips"] = m.diagnostics.short_clips;
  j["training_clips"] = m.diagnostics.training_clips;
  j["training_windows"] = m.diagnostics.training_windows;
  const std::vector<std::uint8_t> cbor = json::to_cbor(j);
  write_container(path, kKind, std::string(cbor.begin(), cbor.end()));
}

Model load(const std::string& path) {
  std::uint32_t version = 0;
  const std::string payload = read_container(path, kKind, &version);
  Model m;
  try {
    const json j = json::from_cbor(payload);
    m.settings = settings_from(j.at("settings"));
    m.fps = j.at("fps").get<double>();
    m.styles = j.at("styles").get<std::vector<std::string>>();
    m.channels = j.at("channels").get<std::vector<std::string>>();
    m.normalizer.min = j.at("norm_min").get<std::vector<float>>();
    m.normalizer.max = j.at("norm_max").get<std::vector<float>>();
    m.templates = j.at("templates").get<std::vector<std::vector<float>>>();
    if (version >= 2) {
      m.template_style = j.at("template_style").get<std::vector<int>>();
    } else {
      for (std::size_t st = 0; st < m.styles.size(); ++st) m.template_style.push_back(static_cast<int>(st));
    }
    m.diagnostics.channel_accuracy = j.at("channel_accuracy").get<std::vector<double>>();
    if (j.contains("channel_accuracy_oof"))
      m.diagnostics.channel_accuracy_oof = j.at("channel_accuracy_oof").get<std::vector<double>>();
    m.crucial_joints = j.at("crucial_joints").get<std::vector<std::string>>();
    m.crucial_channels = j.at("crucial_channels").get<std::vector<int>>();
    m.diagnostics.crucial_rule = j.at("crucial_rule").get<std::string>();
    if (version >= 2) {
      m.novelty_limit = j.at("novelty_limit").get<double>();
    } else {
      m.legacy_rule = true;
      m.agreement_threshold = j.at("agreement_threshold").get<double>();
      m.distance_limit = j.at("distance_limit").get<std::vector<double>>();
    }
    m.diagnostics.calibration = j.at("calibration").get<std::string>();
    m.diagnostics.oof_clips = j.value("oof_clips", 0);
    m.diagnostics.oof_correct = j.value("oof_correct", 0);
    m.diagnostics.oof_ratio = j.value("oof_ratio", 0.0);
    m.diagnostics.short_clips = j.value("short_clips", std::string("whole clips"));
    m.diagnostics.training_clips = j.at("training_clips").get<int>();
    m.diagnostics.training_windows = j.at("training_windows").get<int>();
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("corrupt discriminator model: ") + e.what(), path);
  }
  const std::size_t style_count = m.styles.size(), channel_count = m.channels.size();
  const TrainingDiagnostics& diagnostics = m.diagnostics;
  bool ok =
      style_count >= 2 && channel_count > 0 && !m.template_style.empty() &&
      m.templates.size() == m.template_style.size() * channel_count && m.normalizer.min.size() == channel_count &&
      m.normalizer.max.size() == channel_count && !m.crucial_channels.empty() &&
      diagnostics.channel_accuracy.size() == channel_count &&
      (diagnostics.channel_accuracy_oof.empty() || diagnostics.channel_accuracy_oof.size() == channel_count) &&
      (version >= 2 ? std::isfinite(m.novelty_limit) && m.novelty_limit > 0 : m.distance_limit.size() == style_count);
  for (int c : m.crucial_channels) ok = ok && c >= 0 && static_cast<std::size_t>(c) < channel_count;
  for (int st : m.template_style) ok = ok && st >= 0 && static_cast<std::size_t>(st) < style_count;
  for (std::size_t st = 0; st < style_count; ++st) ok = ok && m.first_set(static_cast<int>(st)) >= 0;
  for (const auto& t : m.templates) ok = ok && !t.empty();
  if (!ok) throw Error("inconsistent discriminator model (sizes do not agree)", path);
  pack_templates(m);
  return m;
}

}  // namespace motiongen::discriminator
