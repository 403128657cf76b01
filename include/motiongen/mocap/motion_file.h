// Loading any motion file we read, by extension: .amc (with its ASF), .bvh,
// and .asf (a skeleton without motion: a clip of zero frames).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "motiongen/mocap/clip.h"

namespace motiongen {

struct LoadOptions {
  std::optional<std::string> asf;  // skeleton for an AMC; otherwise found as below
  std::optional<double> fps;       // frame rate of an AMC (default: its "# fps" comment, else 120), or the rate a
                                   // registered reader samples at (scene files); BVH has its own
};

// The ASF for an AMC: `<name>.asf` or `<subject>.asf` beside the AMC
// (subject = the file name up to its first '_', then up to its second '_');
// else the `skeleton` column of a MANIFEST.tsv in one of the AMC's parent
// folders that lists it. Throws Error naming what was tried.
std::string find_asf_for(const std::string& amc_path);

// Readers of further formats that a higher floor provides (the scene floor's
// FBX and glTF reader, scene::register_scene_readers): load_motion calls the
// one registered for a file's extension (lower case, no dot). Register before
// loading from several threads.
using MotionReader = Clip (*)(const std::string& path, const LoadOptions& options);
void register_motion_reader(const std::string& ext, MotionReader reader);

// `asf_used`, when given, receives the ASF an AMC was read with.
Clip load_motion(const std::string& path, const LoadOptions& options = {}, std::string* asf_used = nullptr);

struct SaveOptions {
  // An Acclaim clip saved as .amc: also write its skeleton beside it
  // (`<name>.asf`). A BVH clip saved as .amc always gets its ASF.
  bool asf = true;
};

// Writes `clip` by the extension of `path`: .amc (a BVH clip is converted,
// bvh_to_acclaim) or .bvh (an Acclaim clip is converted, acclaim_to_bvh).
// Every file or none (write_files_atomic). Returns the files written, the
// motion first. Throws Error for another extension.
std::vector<std::string> save_motion(const Clip& clip, const std::string& path, const SaveOptions& options = {});

}  // namespace motiongen
