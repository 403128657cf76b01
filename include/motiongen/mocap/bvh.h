// Biovision Hierarchy (BVH) reader and writer: any channel order per joint,
// OFFSET, End Site, Frames / Frame Time. One ROOT per file.
#pragma once

#include <string>
#include <string_view>

#include "motiongen/mocap/clip.h"

namespace motiongen {

// The clip's skeleton has Convention::bvh; angles in degrees, fps = 1 / Frame Time.
Clip parse_bvh(std::string_view text);
Clip load_bvh(const std::string& path);

// BVH text for a clip with a BVH-convention skeleton and its full channel layout.
std::string write_bvh(const Clip& clip);

}  // namespace motiongen
