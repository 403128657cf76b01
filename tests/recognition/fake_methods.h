// Methods whose answers the tests decide: a clip is known by its frame count.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "motiongen/mocap/error.h"
#include "motiongen/recognition/method.h"
#include "motiongen/recognition/selection.h"

namespace motiongen::recognition::test {

// A one-channel clip of `frames` frames (its identity in these tests).
inline Clip clip_of(int frames) {
  return Clip(nullptr, {"x"}, 120, std::vector<float>(static_cast<std::size_t>(frames), 0.0f));
}

// Names, for each clip, whatever `answer(frames)` says (a style name); the
// named style scores 1, the others 0.
class Fake : public Method {
 public:
  Fake(MethodSpec spec, std::vector<std::string> styles, std::function<std::string(int)> answer)
      : Method(std::move(spec), std::move(styles)), answer_(std::move(answer)) {}
  Scores score(const Clip& clip) const override {
    const std::string named = answer_(clip.frames());
    std::vector<double> s(styles_.size(), 0.0);
    for (std::size_t i = 0; i < styles_.size(); ++i) s[i] = styles_[i] == named ? 1.0 : 0.0;
    return scores_from(std::move(s));
  }
  void write_state(MethodState&) const override { throw Error("a test method is not saved"); }

 private:
  std::function<std::string(int)> answer_;
};

// Trains knn_dtw candidates as `honest` and minirocket ones as `rigged`.
inline Trainer fake_trainer(std::function<std::string(int)> honest, std::function<std::string(int)> rigged) {
  return [honest, rigged](const MethodSpec& spec, const std::vector<discriminator::TrainingClip>&,
                          const std::vector<std::string>& styles, int) -> std::unique_ptr<Method> {
    return std::make_unique<Fake>(spec, styles, spec.kind == MethodKind::minirocket ? rigged : honest);
  };
}

inline std::vector<MethodSpec> honest_and_rigged() {
  MethodSpec a, b;
  a.kind = MethodKind::knn_dtw;
  b.kind = MethodKind::minirocket;
  return {b, a};  // the rigged one first: it wins every tie
}

}  // namespace motiongen::recognition::test
