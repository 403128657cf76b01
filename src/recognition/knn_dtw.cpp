// k nearest training windows per style over all DOF (multivariate DTW as the
// sum of per-DOF banded DTW distances).
#include <algorithm>
#include <cmath>
#include <limits>

#include "mocap/cbor.h"
#include "motiongen/dtw/dtw.h"
#include "motiongen/mocap/error.h"
#include "recognition/method_state.h"
#include "recognition/methods.h"

namespace motiongen::recognition {
namespace {

class KnnDtw : public Method {
 public:
  KnnDtw(MethodSpec spec, std::vector<std::string> styles, FeatureSet features, int threads)
      : Method(std::move(spec), std::move(styles)), shell_(std::move(features.shell)), threads_(threads) {
    for (std::size_t i = 0; i < features.clips.size(); ++i)
      for (const ClipView& v : windows(features.clips[i], spec_.settings.window, spec_.settings.stride)) {
        refs_.emplace_back();
        channel_major(v, refs_.back());
        ref_length_.push_back(v.frames);
        ref_style_.push_back(features.style[i]);
      }
    channels_ = static_cast<int>(shell_.channels.size());
  }
  KnnDtw(MethodSpec spec, std::vector<std::string> styles, const nlohmann::json& state, int threads)
      : Method(std::move(spec), std::move(styles)), shell_(shell_from(state.at("shell"), spec_)), threads_(threads) {
    channels_ = static_cast<int>(shell_.channels.size());
    const std::vector<float> all = floats_from(state.at("refs"), "reference windows");
    ref_length_ = json_ints<int>(state.at("ref_length"), "reference window lengths");
    ref_style_ = json_ints<int>(state.at("ref_style"), "reference window styles");
    if (ref_length_.size() != ref_style_.size()) throw Error("reference windows and their styles disagree");
    std::size_t at = 0;
    std::vector<bool> seen(styles_.size(), false);
    for (std::size_t r = 0; r < ref_length_.size(); ++r) {
      const int st = ref_style_[r];
      if (ref_length_[r] < 1 || st < 0 || static_cast<std::size_t>(st) >= styles_.size())
        throw Error("a reference window has no frames or no style");
      seen[static_cast<std::size_t>(st)] = true;
      const std::size_t n = static_cast<std::size_t>(ref_length_[r]) * static_cast<std::size_t>(channels_);
      if (all.size() - at < n) throw Error("reference windows shorter than their lengths");
      refs_.emplace_back(all.begin() + static_cast<std::ptrdiff_t>(at),
                         all.begin() + static_cast<std::ptrdiff_t>(at + n));
      at += n;
    }
    if (at != all.size()) throw Error("reference windows longer than their lengths");
    for (bool s : seen)
      if (!s) throw Error("a style has no reference window");
  }
  void write_state(MethodState& out) const override {
    out.j["shell"] = shell_json(shell_);
    std::vector<float> all;
    for (const auto& r : refs_) all.insert(all.end(), r.begin(), r.end());
    out.j["refs"] = floats_json(all);
    out.j["ref_length"] = ref_length_;
    out.j["ref_style"] = ref_style_;
  }

  Scores score(const Clip& clip) const override {
    const Clip f = discriminator::model_features(shell_, clip);
    const auto views = windows(f, spec_.settings.window, spec_.settings.stride);
    if (views.empty()) throw Error("the clip has no frames to recognise");
    const std::size_t S = styles_.size();
    std::vector<double> mean_distance(S, 0.0);
    std::vector<float> q, out;
    std::vector<dtw::Pair> pairs;
    std::vector<std::vector<double>> per_style(S);
    for (const ClipView& v : views) {
      channel_major(v, q);
      pairs.clear();
      for (std::size_t r = 0; r < refs_.size(); ++r)
        for (int c = 0; c < channels_; ++c)
          pairs.push_back({q.data() + static_cast<std::size_t>(c) * static_cast<std::size_t>(v.frames), v.frames,
                           refs_[r].data() + static_cast<std::size_t>(c) * static_cast<std::size_t>(ref_length_[r]),
                           ref_length_[r]});
      out.resize(pairs.size());
      dtw::batch_distances(pairs, spec_.settings.band(), out.data(), threads_);
      for (auto& d : per_style) d.clear();
      for (std::size_t r = 0; r < refs_.size(); ++r) {
        double sum = 0;
        for (int c = 0; c < channels_; ++c)
          sum += out[r * static_cast<std::size_t>(channels_) + static_cast<std::size_t>(c)];
        // Per DOF and per cell of the longer sequence: windows of any length compare.
        const double cells = static_cast<double>(channels_) * std::max(v.frames, ref_length_[r]);
        per_style[static_cast<std::size_t>(ref_style_[r])].push_back(sum / cells);
      }
      for (std::size_t s = 0; s < S; ++s) {
        auto& d = per_style[s];
        const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(spec_.k), d.size());
        std::partial_sort(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(k), d.end());
        double m = 0;
        for (std::size_t i = 0; i < k; ++i) m += d[i];
        mean_distance[s] += k > 0 ? m / static_cast<double>(k) : std::numeric_limits<double>::infinity();
      }
    }
    std::vector<double> score(S);
    for (std::size_t s = 0; s < S; ++s)
      score[s] = -std::log(std::max(mean_distance[s] / static_cast<double>(views.size()), 1e-12));
    return scores_from(std::move(score));
  }

 private:
  discriminator::Model shell_;
  int threads_;
  int channels_ = 0;
  std::vector<std::vector<float>> refs_;  // channel-major training windows
  std::vector<int> ref_length_, ref_style_;
};

}  // namespace

std::unique_ptr<Method> knn_dtw_from_state(const MethodSpec& spec, std::vector<std::string> styles,
                                           const nlohmann::json& state, int threads) {
  return std::make_unique<KnnDtw>(spec, std::move(styles), state, threads);
}

std::unique_ptr<Method> train_knn_dtw(const MethodSpec& spec, const std::vector<discriminator::TrainingClip>& clips,
                                      const std::vector<std::string>& styles, int threads) {
  return std::make_unique<KnnDtw>(spec, styles, training_feature_set(spec, clips, styles), threads);
}

}  // namespace motiongen::recognition
