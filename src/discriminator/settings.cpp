#include "motiongen/discriminator/settings.h"

#include <cctype>

#include "motiongen/mocap/error.h"

namespace motiongen::discriminator {

std::string method_name(TemplateMethod m) { return m == TemplateMethod::paper ? "paper" : "dba"; }

std::string rule_name(Rule r) { return r == Rule::paper ? "paper" : "calibrated"; }

Rule rule_from_name(const std::string& name) {
  if (name == "paper") return Rule::paper;
  if (name == "calibrated") return Rule::calibrated;
  throw Error("rule must be paper or calibrated, not '" + name + "'");
}

int parse_short_crop(const std::string& text, const std::string& what) {
  if (text == "auto") return Settings::kAutoShortCrop;
  std::size_t used = 0;
  int v = -2;
  try {
    v = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || !std::isdigit(static_cast<unsigned char>(text[0])) || used != text.size() || v < 0 || v == 1)
    throw Error(what + " must be auto, 0 or a frame count of at least 2 (got '" + text + "')");
  return v;
}

void Settings::validate() const {
  if (window < 2) throw Error("window must be at least 2 frames");
  if (stride < 1) throw Error("stride must be at least 1 frame");
  if (band_radius < 0) throw Error("band radius must be >= 0");
  if (!(crucial_threshold > 0 && crucial_threshold <= 1)) throw Error("crucial threshold must be in (0, 1]");
  if (min_crucial_joints < 1) throw Error("min crucial joints must be >= 1");
  if (dba_iterations < 1) throw Error("DBA iterations must be >= 1");
  if (templates_per_style < 1) throw Error("templates per style must be >= 1");
  if (max_clustered_windows < 2) throw Error("max clustered windows must be >= 2");
  if (short_crop < kAutoShortCrop || short_crop == 1)
    throw Error("short crop must be auto, 0 (off) or at least 2 frames");
  if (short_crop > 0 && short_crop >= window) throw Error("short crop must be shorter than the window");
  if (short_crop_stride < 1) throw Error("short crop stride must be at least 1 frame");
  if (calibration_folds < 2) throw Error("calibration folds must be >= 2");
  if (!(target_false_reject > 0 && target_false_reject < 1)) throw Error("target false-reject rate must be in (0, 1)");
}

}  // namespace motiongen::discriminator
