// The paper's discriminator as a method: its votes (paper) or its distances
// and votes (voter) as per-style scores.
#include <algorithm>
#include <cmath>

#include "discriminator/training_features.h"
#include "motiongen/discriminator/model_io.h"
#include "motiongen/discriminator/recognizer.h"
#include "motiongen/mocap/error.h"
#include "recognition/method_state.h"
#include "recognition/methods.h"

namespace motiongen::recognition {
namespace {

class Voter : public Method {
 public:
  Voter(MethodSpec spec, std::vector<std::string> styles, discriminator::Model model, int threads)
      : Method(std::move(spec), std::move(styles)), recognizer_(std::move(model)), threads_(threads) {}
  Scores score(const Clip& clip) const override {
    const discriminator::Recognition r = recognizer_.recognize(clip, threads_);
    const auto& m = recognizer_.model();
    const double cells = static_cast<double>(m.crucial_channels.size()) * std::max(r.windows, 1);
    std::vector<double> s(styles_.size(), 0.0);
    for (std::size_t i = 0; i < styles_.size(); ++i) {
      const double share = cells > 0 ? r.votes[i] / cells : 0.0;
      if (spec_.kind == MethodKind::paper)
        s[i] = share;
      else
        s[i] = -std::log(std::max(discriminator::novelty(r.style_distance[i], share), 1e-12));
    }
    return scores_from(std::move(s));
  }
  void write_state(MethodState& out) const override {
    const std::string bytes = discriminator::to_bytes(recognizer_.model());
    out.j["model"] = nlohmann::json::binary(std::vector<std::uint8_t>(bytes.begin(), bytes.end()));
  }

 private:
  discriminator::Recognizer recognizer_;
  int threads_;
};

}  // namespace

std::unique_ptr<Method> voter_from_state(const MethodSpec& spec, std::vector<std::string> styles,
                                         const nlohmann::json& state, int threads) {
  const auto& b = state.at("model").get_binary();
  discriminator::Model model =
      discriminator::load_from_bytes(std::string(b.begin(), b.end()), "the discriminator model it holds");
  if (model.styles != styles) throw Error("its discriminator model has other styles");
  return std::make_unique<Voter>(spec, std::move(styles), std::move(model), threads);
}

std::unique_ptr<Method> train_voter(const MethodSpec& spec, const std::vector<discriminator::TrainingClip>& clips,
                                    const std::vector<std::string>& styles, int threads) {
  discriminator::Settings settings = spec.settings;
  settings.threads = threads;
  discriminator::Model model = discriminator::train(clips, styles, settings);
  std::vector<std::string> names = model.styles;  // before the model is moved
  return std::make_unique<Voter>(spec, std::move(names), std::move(model), threads);
}

FeatureSet training_feature_set(const MethodSpec& spec, const std::vector<discriminator::TrainingClip>& clips,
                                const std::vector<std::string>& styles) {
  FeatureSet f;
  f.shell.settings = spec.settings;
  f.shell.styles = styles;
  discriminator::TrainingFeatures t = discriminator::training_features(clips, f.shell);
  f.clips = std::move(t.clips);
  f.style = std::move(t.style);
  return f;
}

void channel_major(const ClipView& v, std::vector<float>& out, int frames) {
  const auto C = static_cast<std::size_t>(v.channels);
  if (frames <= 0 || v.frames < 2) {
    const auto F = static_cast<std::size_t>(v.frames);
    out.resize(F * C);
    for (std::size_t t = 0; t < F; ++t)
      for (std::size_t c = 0; c < C; ++c) out[c * F + t] = v.at(static_cast<int>(t), static_cast<int>(c));
    return;
  }
  const auto F = static_cast<std::size_t>(frames);
  out.resize(F * C);
  for (std::size_t t = 0; t < F; ++t) {
    const double pos = F > 1 ? static_cast<double>(t) * (v.frames - 1) / static_cast<double>(F - 1) : 0.0;
    const int lo = std::min(static_cast<int>(pos), v.frames - 2);
    const float w = static_cast<float>(pos - lo);
    for (std::size_t c = 0; c < C; ++c)
      out[c * F + t] = (1 - w) * v.at(lo, static_cast<int>(c)) + w * v.at(lo + 1, static_cast<int>(c));
  }
}

}  // namespace motiongen::recognition
