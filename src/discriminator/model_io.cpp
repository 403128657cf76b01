// Discriminator model files: the container of mocap/container.h holding a
// CBOR document (settings, styles, normalisation, templates, crucial DOF,
// thresholds).
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "mocap/cbor.h"
#include "motiongen/discriminator/model_io.h"
#include "motiongen/discriminator/settings_json.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/container.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/text.h"

namespace motiongen::discriminator {

namespace {

// Version 2 added template sets (several templates per style); version 1
// files hold one set per style in style order.
const ContainerKind kKind{"MOTIONGEN-DISC\n\0", 2, "discriminator model"};

using nlohmann::json;

}  // namespace

void save(const Model& m, const std::string& path) { write_file_atomic(path, to_bytes(m, path)); }

std::string to_bytes(const Model& m, const std::string& path) {
  // The version-1 rule (agreement, per-style distance limits) has no place in the current format.
  if (m.legacy_rule) throw Error("a version-1 discriminator model cannot be saved again: train a new one", path);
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
  if (m.skeleton) j["skeleton_asf"] = write_asf(*m.skeleton);
  const std::vector<std::uint8_t> cbor = json::to_cbor(j);
  return container_bytes(kKind, std::string(cbor.begin(), cbor.end()));
}

bool is_model_file(const std::string& path) { return has_magic(path, kKind); }

Model load(const std::string& path) { return load_from_bytes(read_file(path), path); }

Model load_from_bytes(const std::string& bytes, const std::string& path) {
  std::uint32_t version = 0;
  const std::string payload = parse_container(bytes, path, kKind, &version);
  Model m;
  try {
    const json j = cbor_document(payload);
    m.settings = settings_from_json(j.at("settings"));
    m.fps = j.at("fps").get<double>();
    m.styles = j.at("styles").get<std::vector<std::string>>();
    m.channels = j.at("channels").get<std::vector<std::string>>();
    m.normalizer.min = j.at("norm_min").get<std::vector<float>>();
    m.normalizer.max = j.at("norm_max").get<std::vector<float>>();
    m.templates = j.at("templates").get<std::vector<std::vector<float>>>();
    if (version >= 2) {
      m.template_style = json_ints<int>(j.at("template_style"), "template_style");
    } else {
      for (std::size_t st = 0; st < m.styles.size(); ++st) m.template_style.push_back(static_cast<int>(st));
    }
    m.diagnostics.channel_accuracy = j.at("channel_accuracy").get<std::vector<double>>();
    if (j.contains("channel_accuracy_oof"))
      m.diagnostics.channel_accuracy_oof = j.at("channel_accuracy_oof").get<std::vector<double>>();
    m.crucial_joints = j.at("crucial_joints").get<std::vector<std::string>>();
    m.crucial_channels = json_ints<int>(j.at("crucial_channels"), "crucial_channels");
    m.diagnostics.crucial_rule = j.at("crucial_rule").get<std::string>();
    if (version >= 2) {
      m.novelty_limit = j.at("novelty_limit").get<double>();
    } else {
      m.legacy_rule = true;
      m.agreement_threshold = j.at("agreement_threshold").get<double>();
      m.distance_limit = j.at("distance_limit").get<std::vector<double>>();
    }
    m.diagnostics.calibration = j.at("calibration").get<std::string>();
    m.diagnostics.oof_clips = json_int_or(j, "oof_clips", 0, "oof_clips");
    m.diagnostics.oof_correct = json_int_or(j, "oof_correct", 0, "oof_correct");
    m.diagnostics.oof_ratio = j.value("oof_ratio", 0.0);
    m.diagnostics.short_clips = j.value("short_clips", std::string("whole clips"));
    m.diagnostics.training_clips = json_int<int>(j.at("training_clips"), "training_clips");
    m.diagnostics.training_windows = json_int<int>(j.at("training_windows"), "training_windows");
    if (j.contains("skeleton_asf")) m.skeleton = parse_asf(j.at("skeleton_asf").get<std::string>());
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("corrupt discriminator model: ") + e.what(), path);
  } catch (const Error& e) {  // settings and integers: "corrupt discriminator model: window must be ..."
    throw Error("corrupt discriminator model: " + e.reason(), path);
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
  std::vector<bool> has_set(style_count, false);  // every style has a template set
  for (int st : m.template_style) {
    ok = ok && st >= 0 && static_cast<std::size_t>(st) < style_count;
    if (ok) has_set[static_cast<std::size_t>(st)] = true;
  }
  for (bool h : has_set) ok = ok && h;
  for (const auto& t : m.templates) ok = ok && !t.empty();
  if (!ok) throw Error("inconsistent discriminator model (sizes do not agree)", path);
  const auto finite = [](const std::vector<float>& v) {
    return std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); });
  };
  if (!(std::isfinite(m.fps) && m.fps > 0)) throw Error("corrupt discriminator model: frame rate not positive", path);
  bool finite_numbers = finite(m.normalizer.min) && finite(m.normalizer.max);
  for (const auto& t : m.templates) finite_numbers = finite_numbers && finite(t);
  if (!finite_numbers) throw Error("corrupt discriminator model: a range or template value not finite", path);
  pack_templates(m);
  return m;
}

}  // namespace motiongen::discriminator
