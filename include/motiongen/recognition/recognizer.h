// A recognizer: the method that won an inner cross-validation on the user's
// training clips, trained on all of them, with its rejection limits and the
// table of candidates it was chosen from. What `discriminator train --auto`
// writes and `recognize` / `run` read.
//
// The job (ozz style): fill RecognizerSettings, call train_recognizer().
// Model files: a versioned, checksummed container ("MOTIONGEN-RECOG") holding
// a CBOR document; methods of every kind are saved (the voter as the
// discriminator model file it is, inside).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "motiongen/discriminator/train.h"
#include "motiongen/mocap/skeleton.h"
#include "motiongen/recognition/limits.h"
#include "motiongen/recognition/method.h"
#include "motiongen/recognition/selection.h"
#include "motiongen/retarget/rig_clip.h"

namespace motiongen::recognition {

struct RecognizerSettings {
  // The candidates: a named grid (named_grid(): "full" or "quick") ...
  std::string grid = "full";
  // ... or, when not empty, these instead.
  std::vector<MethodSpec> candidates;
  // Every setting a named grid does not vary (features' channels, DTW
  // details, calibration folds ...).
  discriminator::Settings base;
  // Rejection: the share of right-named out-of-fold clips of a style that
  // its limit may reject (limits.h).
  double target_false_reject = 0.05;
  unsigned fold_seed = 1;  // the order clips are dealt to trial folds in
  int trial_folds = 5;     // inner folds when splitting by trial
  int threads = 1;         // training and scoring threads (>= 1)
  void validate() const;   // throws Error
};

// One row of the candidate table.
struct CandidateRecord {
  std::string label;          // MethodSpec::label()
  std::string kind;           // method_kind_name()
  double accuracy = 0;        // out-of-fold clips named right
  double accepted_right = 0;  // of them, accepted by limits fitted on these scores
  double seconds = 0;         // training and scoring over the inner folds
  std::string error;          // why it was left out ("" when it was scored)
};

struct RecognizerResult {
  Scores scores;          // per style
  std::string style;      // the highest-scoring style (accepted or not)
  double limit = 0;       // that style's rejection limit
  bool accepted = false;  // scores.named() >= limit
};

struct Recognizer {
  std::shared_ptr<const Method> method;  // the chosen candidate, trained on every clip
  RejectionLimits limits;                // from the chosen candidate's out-of-fold scores
  std::string grid;                      // the named grid, or "custom"
  std::string folds_rule;                // how the inner folds were made
  std::vector<CandidateRecord> candidates;
  int chosen = -1;  // into candidates
  std::vector<int> clips_per_style;
  double seconds = 0;  // the whole training
  // The skeleton of the first ASF/AMC training clip: clips of other rigs are
  // retargeted onto it (null when none was an ASF).
  std::shared_ptr<const Skeleton> skeleton;

  const std::vector<std::string>& styles() const { return method->styles(); }
  // A raw clip on the training rig (any frame rate). Throws Error when the
  // clip is too short for any window.
  RecognizerResult recognize(const Clip& clip) const;
};

// Inner folds on `clips` (selection.h's rule), every candidate scored out of
// fold, the winner trained on all clips. Throws Error when a style has no
// clip or no candidate could be trained. `progress` gets one line per
// candidate and stage.
Recognizer train_recognizer(const std::vector<discriminator::TrainingClip>& clips,
                            const std::vector<std::string>& styles, const RecognizerSettings& settings,
                            const Progress& progress = {});

// Files. load_recognizer throws Error naming the file (wrong kind, newer
// version, checksum, inconsistent sizes); threads: what scoring then uses.
void save_recognizer(const Recognizer& recognizer, const std::string& path);
Recognizer load_recognizer(const std::string& path, int threads = 1);
bool is_recognizer_file(const std::string& path);  // by its magic number
// What `discriminator show --json` prints (one line): kind, styles,
// clips_per_style, method, method_kind, grid, folds_rule, chosen,
// candidates, limits ({style: {limit, basis}}, null = accepts all),
// target_false_reject, training_seconds.
std::string recognizer_summary_json(const Recognizer& recognizer);

// One clip as read for the recognizer (retarget::for_model onto its
// skeleton): an Error without a file gets `input.file`.
RecognizerResult recognize_rig_clip(const Recognizer& recognizer, const retarget::RigClip& input);
// What `motiongen recognize --json` prints for it (one line): file, style
// (null when not accepted), accepted, nearest_style, method, scores ({style:
// score}, null where not finite), score, limit, rig, unmapped_bones,
// static_bones, frames_read, frames_dropped.
std::string recognition_json(const Recognizer& recognizer, const RecognizerResult& result,
                             const retarget::RigClip& input);

}  // namespace motiongen::recognition
