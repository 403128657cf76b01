// Acclaim Skeleton File (ASF) reader and writer.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "motiongen/mocap/skeleton.h"

namespace motiongen {

// Permissive parse into a RawSkeleton (syntax errors throw Error with line).
RawSkeleton parse_asf_raw(std::string_view text);
// Parse + build. Errors carry the line; the caller attaches the file name.
std::shared_ptr<const Skeleton> parse_asf(std::string_view text);
// Reads a file; errors carry file and line.
std::shared_ptr<const Skeleton> load_asf(const std::string& path);

// ASF text for an Acclaim skeleton (throws Error for a BVH-convention one).
std::string write_asf(const Skeleton& skeleton);

}  // namespace motiongen
