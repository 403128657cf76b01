// The methods behind train_method(), and the features they share.
#pragma once

#include <memory>
#include <vector>

#include "motiongen/discriminator/model.h"
#include "motiongen/recognition/method.h"

namespace motiongen::recognition {

std::unique_ptr<Method> train_voter(const MethodSpec& spec, const std::vector<discriminator::TrainingClip>& clips,
                                    const std::vector<std::string>& styles, int threads);
std::unique_ptr<Method> train_knn_dtw(const MethodSpec& spec, const std::vector<discriminator::TrainingClip>& clips,
                                      const std::vector<std::string>& styles, int threads);
std::unique_ptr<Method> train_minirocket(const MethodSpec& spec, const std::vector<discriminator::TrainingClip>& clips,
                                         const std::vector<std::string>& styles, int threads);

// A window's values channel-major (channels x frames); with frames > 0
// each channel resampled linearly to that many frames.
void channel_major(const ClipView& v, std::vector<float>& out, int frames = 0);

}  // namespace motiongen::recognition
