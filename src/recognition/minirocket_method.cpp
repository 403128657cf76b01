// MiniRocket features of each window and a ridge classifier over them.
#include <algorithm>
#include <cmath>

#include "mocap/cbor.h"
#include "motiongen/mocap/error.h"
#include "recognition/method_state.h"
#include "recognition/methods.h"

namespace motiongen::recognition {
namespace {

class MiniRocketMethod : public Method {
 public:
  MiniRocketMethod(MethodSpec spec, std::vector<std::string> styles, discriminator::Model shell, MiniRocket transform,
                   RidgeClassifier ridge)
      : Method(std::move(spec), std::move(styles)),
        shell_(std::move(shell)),
        transform_(std::move(transform)),
        ridge_(std::move(ridge)) {}

  Scores score(const Clip& clip) const override {
    const Clip f = discriminator::model_features(shell_, clip);
    const auto views = windows(f, spec_.settings.window, spec_.settings.stride);
    if (views.empty()) throw Error("the clip has no frames to recognise");
    std::vector<float> series, scratch, feat(static_cast<std::size_t>(transform_.feature_count()));
    std::vector<double> d(styles_.size()), sum(styles_.size(), 0.0);
    for (const ClipView& v : views) {
      channel_major(v, series, spec_.resample_frames);
      minirocket_transform(transform_, {series.data(), v.channels, static_cast<int>(series.size()) / v.channels},
                           feat.data(), scratch);
      ridge_.decision(feat.data(), d.data());
      for (std::size_t s = 0; s < d.size(); ++s) sum[s] += d[s];
    }
    for (double& s : sum) s /= static_cast<double>(views.size());
    return scores_from(std::move(sum));
  }
  void write_state(MethodState& out) const override {
    out.j["shell"] = shell_json(shell_);
    const MiniRocket& t = transform_;
    out.j["transform"] = {{"length", t.length},
                          {"channels", t.channels},
                          {"dilations", t.dilations},
                          {"features_per_dilation", t.features_per_dilation},
                          {"channel_subsets", t.channel_subsets},
                          {"biases", floats_json(t.biases)}};
    const RidgeClassifier& r = ridge_;
    out.j["ridge"] = {{"features", r.features},
                      {"classes", r.classes},
                      {"alpha", r.alpha},
                      {"mean", floats_json(r.mean)},
                      {"inv_norm", floats_json(r.inv_norm)},
                      {"weights", floats_json(r.weights)},
                      {"intercept", r.intercept}};
  }

 private:
  discriminator::Model shell_;
  MiniRocket transform_;
  RidgeClassifier ridge_;
};

}  // namespace

std::unique_ptr<Method> minirocket_from_state(const MethodSpec& spec, std::vector<std::string> styles,
                                              const nlohmann::json& state) {
  discriminator::Model shell = shell_from(state.at("shell"), spec);
  const nlohmann::json& tj = state.at("transform");
  MiniRocket t;
  t.length = json_int<int>(tj.at("length"), "MiniRocket length");
  t.channels = json_int<int>(tj.at("channels"), "MiniRocket channels");
  t.dilations = json_ints<int>(tj.at("dilations"), "MiniRocket dilations");
  t.features_per_dilation = json_ints<int>(tj.at("features_per_dilation"), "MiniRocket features per dilation");
  for (const nlohmann::json& subset : tj.at("channel_subsets"))
    t.channel_subsets.push_back(json_ints<int>(subset, "MiniRocket channel subsets"));
  t.biases = floats_from(tj.at("biases"), "MiniRocket biases");
  const nlohmann::json& rj = state.at("ridge");
  RidgeClassifier r;
  r.features = json_int<int>(rj.at("features"), "ridge features");
  r.classes = json_int<int>(rj.at("classes"), "ridge classes");
  r.alpha = rj.at("alpha").get<double>();
  r.mean = floats_from(rj.at("mean"), "ridge means");
  r.inv_norm = floats_from(rj.at("inv_norm"), "ridge scales");
  r.weights = floats_from(rj.at("weights"), "ridge weights");
  for (const nlohmann::json& v : rj.at("intercept")) {
    const double x = v.get<double>();
    if (!std::isfinite(x) || std::abs(x) > 1e30) throw Error("a ridge intercept is not finite");
    r.intercept.push_back(static_cast<float>(x));
  }
  // Every size the transform and the classifier index by.
  bool ok = t.channels == static_cast<int>(shell.channels.size()) && t.length >= 1 && !t.dilations.empty() &&
            t.features_per_dilation.size() == t.dilations.size() &&
            t.channel_subsets.size() == static_cast<std::size_t>(t.pairs());
  long features = 0;
  // Dilations as minirocket_dilations() makes them: increasing, at most
  // (length - 1) / 8 (so that no index arithmetic can overflow).
  ok = ok && t.length <= (1 << 24);
  for (std::size_t i = 0; ok && i < t.dilations.size(); ++i) {
    ok = t.dilations[i] >= 1 && t.dilations[i] <= std::max(1, (t.length - 1) / 8) &&
         (i == 0 || t.dilations[i] > t.dilations[i - 1]) && t.features_per_dilation[i] >= 1 &&
         t.features_per_dilation[i] <= (1 << 20);
    features += static_cast<long>(t.features_per_dilation[i]) * kMiniRocketKernels;
  }
  for (const auto& subset : t.channel_subsets) {
    ok = ok && !subset.empty();
    for (int c : subset) ok = ok && c >= 0 && c < t.channels;
  }
  const auto F = static_cast<std::size_t>(r.features), C = static_cast<std::size_t>(r.classes);
  ok = ok && features == static_cast<long>(t.biases.size()) && r.features == t.feature_count() &&
       r.classes == static_cast<int>(styles.size()) && r.mean.size() == F && r.inv_norm.size() == F &&
       r.weights.size() == F * C && r.intercept.size() == C;
  if (!ok) throw Error("inconsistent MiniRocket state (sizes do not agree)");
  return std::make_unique<MiniRocketMethod>(spec, std::move(styles), std::move(shell), std::move(t), std::move(r));
}

std::unique_ptr<Method> train_minirocket(const MethodSpec& spec, const std::vector<discriminator::TrainingClip>& clips,
                                         const std::vector<std::string>& styles, int threads) {
  FeatureSet fs = training_feature_set(spec, clips, styles);
  std::vector<std::vector<float>> series;
  std::vector<int> label, group;
  for (std::size_t i = 0; i < fs.clips.size(); ++i)
    for (const ClipView& v : windows(fs.clips[i], spec.settings.window, spec.settings.stride)) {
      series.emplace_back();
      channel_major(v, series.back(), spec.resample_frames);
      label.push_back(fs.style[i]);
      group.push_back(static_cast<int>(i));
    }
  const int channels = static_cast<int>(fs.shell.channels.size());
  std::vector<SeriesView> views;
  for (const auto& s : series) views.push_back({s.data(), channels, static_cast<int>(s.size()) / channels});
  const MiniRocket transform = fit_minirocket(views, spec.minirocket);
  const int n = static_cast<int>(views.size()), p = transform.feature_count();
  std::vector<float> x(static_cast<std::size_t>(n) * static_cast<std::size_t>(p));
#pragma omp parallel num_threads(std::max(threads, 1))
  {
    std::vector<float> scratch;
#pragma omp for schedule(dynamic)
    for (int i = 0; i < n; ++i)
      minirocket_transform(transform, views[static_cast<std::size_t>(i)],
                           x.data() + static_cast<std::size_t>(i) * static_cast<std::size_t>(p), scratch);
  }
  RidgeClassifier ridge = fit_ridge_cv(x, n, p, label, static_cast<int>(styles.size()), group, spec.ridge);
  return std::make_unique<MiniRocketMethod>(spec, styles, std::move(fs.shell), transform, std::move(ridge));
}

}  // namespace motiongen::recognition
