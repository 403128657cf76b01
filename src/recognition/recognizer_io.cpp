// Recognizer files: the container of mocap/container.h holding a CBOR
// document (the chosen method and its state, limits, candidate table).
#include <cmath>
#include <limits>

#include "mocap/cbor.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/container.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/recognition/recognizer.h"
#include "recognition/method_state.h"

namespace motiongen::recognition {

namespace {

const ContainerKind kKind{"MOTIONGEN-RECOG\n", 1, "recognizer model"};

using nlohmann::json;

// -inf (a limit that accepts every clip) as null; no other limit is not finite.
json limit_json(double v) {
  if (std::isnan(v) || v == std::numeric_limits<double>::infinity()) throw Error("a rejection limit is not a number");
  return std::isfinite(v) ? json(v) : json(nullptr);
}
double limit_from(const json& v) {
  if (v.is_null()) return -std::numeric_limits<double>::infinity();
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw Error("a rejection limit is not finite");
  return x;
}

json candidates_json(const std::vector<CandidateRecord>& candidates) {
  json out = json::array();
  for (const CandidateRecord& c : candidates)
    out.push_back({{"label", c.label},
                   {"kind", c.kind},
                   {"accuracy", c.accuracy},
                   {"accepted_right", c.accepted_right},
                   {"seconds", c.seconds},
                   {"error", c.error}});
  return out;
}

}  // namespace

std::string recognizer_summary_json(const Recognizer& r) {
  json j;
  j["kind"] = "recognizer";
  j["styles"] = r.styles();
  j["clips_per_style"] = r.clips_per_style;
  j["method"] = r.method->spec().label();
  j["method_kind"] = method_kind_name(r.method->spec().kind);
  j["grid"] = r.grid;
  j["folds_rule"] = r.folds_rule;
  j["chosen"] = r.chosen;
  j["candidates"] = candidates_json(r.candidates);
  json limits = json::object();
  for (std::size_t i = 0; i < r.styles().size(); ++i)
    limits[r.styles()[i]] = {{"limit", limit_json(r.limits.limit[i])}, {"basis", r.limits.basis[i]}};
  j["limits"] = limits;
  j["target_false_reject"] = r.limits.target_false_reject;
  j["training_seconds"] = r.seconds;
  return j.dump();
}

void save_recognizer(const Recognizer& r, const std::string& path) {
  if (!r.method) throw Error("no trained method to save", path);
  json j;
  j["method"] = method_json(*r.method);
  j["limits"] = {
      {"limit", json::array()}, {"basis", r.limits.basis}, {"target_false_reject", r.limits.target_false_reject}};
  for (double v : r.limits.limit) j["limits"]["limit"].push_back(limit_json(v));
  j["grid"] = r.grid;
  j["folds_rule"] = r.folds_rule;
  j["chosen"] = r.chosen;
  j["candidates"] = candidates_json(r.candidates);
  j["clips_per_style"] = r.clips_per_style;
  j["seconds"] = r.seconds;
  if (r.skeleton) j["skeleton_asf"] = write_asf(*r.skeleton);
  const std::vector<std::uint8_t> cbor = json::to_cbor(j);
  write_container(path, kKind, std::string(cbor.begin(), cbor.end()));
}

Recognizer load_recognizer(const std::string& path, int threads) {
  const std::string payload = read_container(path, kKind);
  Recognizer r;
  try {
    const json j = cbor_document(payload);
    r.method = method_from_json(j.at("method"), threads);
    const json& lj = j.at("limits");
    for (const json& v : lj.at("limit")) r.limits.limit.push_back(limit_from(v));
    r.limits.basis = lj.at("basis").get<std::vector<std::string>>();
    r.limits.target_false_reject = lj.at("target_false_reject").get<double>();
    r.grid = j.at("grid").get<std::string>();
    r.folds_rule = j.at("folds_rule").get<std::string>();
    r.chosen = json_int<int>(j.at("chosen"), "chosen");
    for (const json& c : j.at("candidates"))
      r.candidates.push_back({c.at("label").get<std::string>(), c.at("kind").get<std::string>(),
                              c.at("accuracy").get<double>(), c.at("accepted_right").get<double>(),
                              c.at("seconds").get<double>(), c.at("error").get<std::string>()});
    r.clips_per_style = json_ints<int>(j.at("clips_per_style"), "clips_per_style");
    r.seconds = j.at("seconds").get<double>();
    if (j.contains("skeleton_asf")) r.skeleton = parse_asf(j.at("skeleton_asf").get<std::string>());
  } catch (const json::exception& e) {
    throw Error(std::string("corrupt recognizer model: ") + e.what(), path);
  } catch (const Error& e) {
    throw Error("corrupt recognizer model: " + e.reason(), path);
  }
  const std::size_t S = r.styles().size();
  const double target = r.limits.target_false_reject;
  const bool ok = r.limits.limit.size() == S && r.limits.basis.size() == S && r.clips_per_style.size() == S &&
                  r.chosen >= 0 && static_cast<std::size_t>(r.chosen) < r.candidates.size() && target > 0 && target < 1;
  if (!ok) throw Error("inconsistent recognizer model (sizes do not agree)", path);
  return r;
}

bool is_recognizer_file(const std::string& path) { return has_magic(path, kKind); }

RecognizerResult recognize_rig_clip(const Recognizer& recognizer, const retarget::RigClip& input) {
  try {
    return recognizer.recognize(input.model);
  } catch (const Error& e) {
    if (!e.file().empty()) throw;
    throw Error(e.reason(), input.file);
  }
}

std::string recognition_json(const Recognizer& r, const RecognizerResult& res, const retarget::RigClip& input) {
  const auto number_or_null = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json j;
  j["file"] = input.file;
  j["style"] = res.accepted ? nlohmann::json(res.style) : nlohmann::json(nullptr);
  j["accepted"] = res.accepted;
  j["nearest_style"] = res.style;
  j["method"] = r.method->spec().label();
  nlohmann::json scores = nlohmann::json::object();
  for (std::size_t i = 0; i < r.styles().size(); ++i) scores[r.styles()[i]] = number_or_null(res.scores.score[i]);
  j["scores"] = scores;
  j["score"] = number_or_null(res.scores.named());
  j["limit"] = number_or_null(res.limit);
  j["rig"] = input.retargeter ? nlohmann::json(input.map_name()) : nlohmann::json(nullptr);
  j["unmapped_bones"] = input.unmapped_bones();
  j["static_bones"] = input.static_bones;
  j["frames_read"] = input.frames_read;
  j["frames_dropped"] = input.frames_dropped;
  return j.dump();
}

}  // namespace motiongen::recognition
