// The recognizer side of `discriminator train --auto`, `discriminator show`
// and `recognize` (a model chosen by inner cross-validation).
#pragma once

#include <string>
#include <vector>

#include "motiongen/discriminator/train.h"
#include "motiongen/recognition/recognizer.h"
#include "motiongen/retarget/rig_clip.h"

namespace motiongen::cli {

// Trains, prints the candidate table and the winner, writes `out`.
int train_recognizer_file(const std::vector<discriminator::TrainingClip>& clips, const std::vector<std::string>& styles,
                          const recognition::RecognizerSettings& settings, const std::string& out);
int show_recognizer(const std::string& path, bool json);
// One line (text or JSON) for a clip read for the recognizer.
void print_recognition(const recognition::Recognizer& r, const std::string& file, const retarget::RigClip& input,
                       bool json);

}  // namespace motiongen::cli
