// Recognition methods behind one interface: each is trained on labelled
// clips and gives every clip a score per style (higher = more like that
// style) and the style it names (the highest score). "Not in the database"
// is decided the same way for all of them (limits.h): per-style limits on
// the named style's score, set from out-of-fold training clips.
//
//  - paper:      the paper's Alg. 1-3 (templates, crucial joints, votes);
//                score = the style's share of the crucial-DOF votes.
//  - voter:      the same templates and votes with distances (the
//                calibrated rule): score = -log(distance / vote share) of the
//                style's nearest template set (shares below 0.01 count as 0.01).
//  - knn_dtw:    k nearest windows per style over all DOF (the sum of per-DOF
//                banded DTW): score = -log of the mean, over the clip's
//                windows, of the mean distance to the style's k nearest
//                training windows (per DOF and cell).
//  - minirocket: MiniRocket features of each window (minirocket.h), a ridge
//                classifier with its penalty chosen by cross-validation over
//                the training clips (ridge.h): score = the mean decision value
//                over the clip's windows (optionally each resampled to a fixed
//                number of frames).
//  - ensemble:   members (the voter and another) whose scores are
//                standardised across the styles per clip (mean 0, sd 1) and
//                summed.
// Every method reads the features, window, stride, band, centring and root
// motion of its discriminator settings; the voter and paper methods read the
// rest of them too.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "motiongen/discriminator/model.h"
#include "motiongen/discriminator/settings.h"
#include "motiongen/discriminator/train.h"
#include "motiongen/mocap/clip.h"
#include "motiongen/recognition/minirocket.h"
#include "motiongen/recognition/ridge.h"

namespace motiongen::recognition {

struct MethodState;  // a trained method's state as a model file holds it (recognizer.h)

enum class MethodKind { paper, voter, knn_dtw, minirocket, ensemble };
std::string method_kind_name(MethodKind k);
MethodKind method_kind_from_name(const std::string& s);  // throws Error

struct MethodSpec {
  MethodKind kind = MethodKind::voter;
  discriminator::Settings settings;
  int k = 1;  // knn_dtw: nearest training windows per style
  MiniRocketSettings minirocket;
  // minirocket: each window resampled (linearly) to this many frames before
  // the transform, so that performers of another tempo compare; 0: as it is.
  int resample_frames = 0;
  // Also train on every training clip mirrored left for right (a performer
  // who uses the other hand, or turns the other way, is then seen). The
  // copy keeps its clip's trial id (folds keep the two together).
  bool mirror = false;
  RidgeSettings ridge;
  std::vector<MethodSpec> members;  // ensemble only
  // A short readable name, e.g. "minirocket expmap w240/120 +root".
  std::string label() const;
  void validate() const;  // throws Error
};

struct Scores {
  std::vector<double> score;  // per style of the method
  int style = -1;             // the highest score
  double named() const { return score[static_cast<std::size_t>(style)]; }
};
Scores scores_from(std::vector<double> score);  // style = argmax (first on a tie)

class Method {
 public:
  virtual ~Method() = default;
  const MethodSpec& spec() const { return spec_; }
  const std::vector<std::string>& styles() const { return styles_; }
  // Scores of a raw clip (the rig of the training clips, any frame rate).
  virtual Scores score(const Clip& clip) const = 0;
  // Writes what score() reads, for a model file (recognizer.h).
  virtual void write_state(MethodState& out) const = 0;

 protected:
  friend std::unique_ptr<Method> train_method(const MethodSpec&, const std::vector<discriminator::TrainingClip>&,
                                              const std::vector<std::string>&, int);
  Method(MethodSpec spec, std::vector<std::string> styles) : spec_(std::move(spec)), styles_(std::move(styles)) {}
  MethodSpec spec_;
  std::vector<std::string> styles_;
};

// Trains `spec` on the clips of `styles` (others ignored). Throws Error when
// a style has no clip.
std::unique_ptr<Method> train_method(const MethodSpec& spec, const std::vector<discriminator::TrainingClip>& clips,
                                     const std::vector<std::string>& styles, int threads = 1);

// The normalised features of the training clips (a model shell holds the
// rate, channels and normaliser that test clips are read with through
// discriminator::model_features).
struct FeatureSet {
  discriminator::Model shell;
  std::vector<Clip> clips;
  std::vector<int> style;  // per clip, into styles
};
FeatureSet training_feature_set(const MethodSpec& spec, const std::vector<discriminator::TrainingClip>& clips,
                                const std::vector<std::string>& styles);

// An ensemble's combination of its members' scores for one clip.
Scores combine_scores(const std::vector<Scores>& members);

}  // namespace motiongen::recognition
