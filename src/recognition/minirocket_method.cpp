// MiniRocket features of each window and a ridge classifier over them.
#include <algorithm>

#include "motiongen/mocap/error.h"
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

 private:
  discriminator::Model shell_;
  MiniRocket transform_;
  RidgeClassifier ridge_;
};

}  // namespace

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
