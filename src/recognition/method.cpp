// Method names, labels, the factory and the ensemble's combination.
#include "motiongen/recognition/method.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "motiongen/mocap/convert.h"
#include "motiongen/mocap/error.h"
#include "recognition/method_state.h"
#include "recognition/methods.h"

namespace motiongen::recognition {

std::string method_kind_name(MethodKind k) {
  switch (k) {
    case MethodKind::paper:
      return "paper";
    case MethodKind::voter:
      return "voter";
    case MethodKind::knn_dtw:
      return "knn_dtw";
    case MethodKind::minirocket:
      return "minirocket";
    case MethodKind::ensemble:
      return "ensemble";
  }
  return "?";
}

MethodKind method_kind_from_name(const std::string& s) {
  for (MethodKind k :
       {MethodKind::paper, MethodKind::voter, MethodKind::knn_dtw, MethodKind::minirocket, MethodKind::ensemble})
    if (method_kind_name(k) == s) return k;
  throw Error("unknown recognition method '" + s + "' (paper, voter, knn_dtw, minirocket, ensemble)");
}

std::string MethodSpec::label() const {
  std::ostringstream o;
  o << method_kind_name(kind);
  if (kind == MethodKind::ensemble && members.empty())
    return "ensemble (the best voter + the best k-NN DTW or MiniRocket)";
  if (kind == MethodKind::ensemble) {
    o << " (";
    for (std::size_t i = 0; i < members.size(); ++i) o << (i ? " + " : "") << members[i].label();
    o << ")";
    return o.str();
  }
  o << " " << features::kind_name(settings.features) << " w" << settings.window << "/" << settings.stride;
  if (kind == MethodKind::paper || kind == MethodKind::voter)
    o << " " << discriminator::method_name(settings.method) << " x" << settings.templates_per_style;
  if (kind != MethodKind::minirocket)
    o << " band " << (settings.full_band ? "full" : std::to_string(settings.band_radius));
  if (kind == MethodKind::knn_dtw) o << " k" << k;
  if (kind == MethodKind::minirocket && resample_frames > 0) o << " resampled " << resample_frames;
  if (settings.root_motion) o << " +root";
  if (mirror) o << " +mirrored";
  if (settings.center) o << " centred";
  return o.str();
}

void MethodSpec::validate() const {
  settings.validate();
  if (kind == MethodKind::knn_dtw && k < 1) throw Error("k-NN DTW needs k >= 1");
  if (resample_frames < 0 || resample_frames == 1)
    throw Error("MiniRocket resamples windows to 0 (off) or >= 2 frames");
  if (kind == MethodKind::minirocket) {
    minirocket.validate();
    ridge.validate();
  }
  if (kind == MethodKind::ensemble) {
    if (members.size() < 2) throw Error("an ensemble needs at least two members");
    for (const MethodSpec& m : members) {
      if (m.kind == MethodKind::ensemble) throw Error("an ensemble's members cannot be ensembles");
      m.validate();
    }
  }
}

Scores scores_from(std::vector<double> score) {
  Scores s;
  s.score = std::move(score);
  s.style = s.score.empty() ? -1 : static_cast<int>(std::max_element(s.score.begin(), s.score.end()) - s.score.begin());
  return s;
}

Scores combine_scores(const std::vector<Scores>& members) {
  if (members.empty()) throw Error("no member scores to combine");
  const std::size_t S = members[0].score.size();
  std::vector<double> sum(S, 0.0);
  for (const Scores& m : members) {
    if (m.score.size() != S) throw Error("ensemble members disagree on the styles");
    // Over the finite scores (a style a member could not score: -inf stays -inf).
    double mean = 0, var = 0;
    std::size_t n = 0;
    for (double v : m.score)
      if (std::isfinite(v)) {
        mean += v;
        ++n;
      }
    mean = n ? mean / static_cast<double>(n) : 0.0;
    for (double v : m.score)
      if (std::isfinite(v)) var += (v - mean) * (v - mean);
    const double sd = n > 1 ? std::sqrt(var / static_cast<double>(n - 1)) : 1.0;
    for (std::size_t s = 0; s < S; ++s) {
      const double v = m.score[s];
      sum[s] += !std::isfinite(v) ? -std::numeric_limits<double>::infinity() : sd > 1e-12 ? (v - mean) / sd : 0.0;
    }
  }
  return scores_from(std::move(sum));
}

namespace {

class Ensemble : public Method {
 public:
  Ensemble(MethodSpec spec, std::vector<std::string> styles, std::vector<std::unique_ptr<Method>> members)
      : Method(std::move(spec), std::move(styles)), members_(std::move(members)) {}
  Scores score(const Clip& clip) const override {
    std::vector<Scores> s;
    for (const auto& m : members_) s.push_back(m->score(clip));
    return combine_scores(s);
  }
  void write_state(MethodState& out) const override {
    out.j["members"] = nlohmann::json::array();
    for (const auto& m : members_) out.j["members"].push_back(method_json(*m));
  }

 private:
  std::vector<std::unique_ptr<Method>> members_;
};

}  // namespace

std::unique_ptr<Method> ensemble_from_state(const MethodSpec& spec, std::vector<std::string> styles,
                                            const nlohmann::json& state, int threads) {
  std::vector<std::unique_ptr<Method>> members;
  for (const nlohmann::json& m : state.at("members")) {
    members.push_back(method_from_json(m, threads));
    if (members.back()->styles() != styles) throw Error("an ensemble member has other styles");
    if (members.back()->spec().kind == MethodKind::ensemble) throw Error("an ensemble member is an ensemble");
  }
  if (members.size() != spec.members.size()) throw Error("an ensemble's members disagree with its settings");
  return std::make_unique<Ensemble>(spec, std::move(styles), std::move(members));
}

std::unique_ptr<Method> train_method(const MethodSpec& spec, const std::vector<discriminator::TrainingClip>& clips,
                                     const std::vector<std::string>& styles, int threads) {
  spec.validate();
  if (spec.mirror && spec.kind != MethodKind::ensemble) {
    std::vector<discriminator::TrainingClip> both = clips;
    for (const auto& c : clips) both.push_back({c.id, c.subject, c.style, mirror_left_right(c.clip)});
    MethodSpec plain = spec;
    plain.mirror = false;
    std::unique_ptr<Method> m = train_method(plain, both, styles, threads);
    m->spec_ = spec;
    return m;
  }
  switch (spec.kind) {
    case MethodKind::paper:
    case MethodKind::voter:
      return train_voter(spec, clips, styles, threads);
    case MethodKind::knn_dtw:
      return train_knn_dtw(spec, clips, styles, threads);
    case MethodKind::minirocket:
      return train_minirocket(spec, clips, styles, threads);
    case MethodKind::ensemble: {
      std::vector<std::unique_ptr<Method>> members;
      for (const MethodSpec& m : spec.members) members.push_back(train_method(m, clips, styles, threads));
      return std::make_unique<Ensemble>(spec, styles, std::move(members));
    }
  }
  throw Error("unknown recognition method");
}

}  // namespace motiongen::recognition
