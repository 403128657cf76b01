// Acclaim Motion Capture (AMC) reader and writer. An AMC is read against its
// skeleton (ASF): the DOF order of each bone line comes from the ASF, bones may
// appear in any order within a frame, every bone with DOF must appear exactly
// once per frame, and frame numbers must count up by one.
//
// AMC has no frame rate field; CMU and HDM05 capture at 120 fps, the default.
// A header comment "# fps N" (which motiongen writes when the rate is not
// 120) sets it; `fps` passed explicitly overrides both.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "motiongen/mocap/clip.h"

namespace motiongen {

constexpr double kDefaultAmcFps = 120.0;

Clip parse_amc(std::string_view text, std::shared_ptr<const Skeleton> skeleton,
               std::optional<double> fps = std::nullopt);
Clip load_amc(const std::string& path, std::shared_ptr<const Skeleton> skeleton,
              std::optional<double> fps = std::nullopt);

// AMC text for a clip with its skeleton's full channel layout.
std::string write_amc(const Clip& clip);

}  // namespace motiongen
