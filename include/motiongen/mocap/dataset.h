// Clips of a manifest, filtered by style and subject, loaded with the ASF
// named in each row's `skeleton` column (paths relative to `root`).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "motiongen/mocap/clip.h"
#include "motiongen/mocap/manifest.h"

namespace motiongen {

struct DatasetFilter {
  std::vector<std::string> styles;    // empty: every style
  std::vector<std::string> subjects;  // empty: every subject
  std::vector<std::string> exclude_subjects;
  std::vector<std::string> trials;  // empty: every trial; else trial ids as trial_id() gives them
  std::string dataset;              // "" or e.g. "CMU", "HDM05" (case-insensitive)
  // Also the BVH rows, as clips of their own rigs (retarget::onto_model
  // carries them onto the ASF the AMC rows use).
  bool with_bvh = false;
};

struct DatasetClip {
  const ManifestRow* row = nullptr;
  Clip clip;
};

// "<subject>_<trial>", e.g. "35_01": how trials are named on the command line.
std::string trial_id(const ManifestRow& row);

// Every AMC row (and BVH row, with_bvh) matching the filter. Throws Error
// naming a file that fails.
std::vector<DatasetClip> load_dataset(const Manifest& manifest, const std::string& root, const DatasetFilter& filter);

// The rows load_dataset() loads, in its order, without reading them.
std::vector<const ManifestRow*> select_rows(const Manifest& manifest, const DatasetFilter& filter);

// The ASFs read so far, by the manifest's `skeleton` path.
using SkeletonCache = std::map<std::string, std::shared_ptr<const Skeleton>>;
// One row's clip as load_dataset() reads it (an AMC with its ASF, from or into `skeletons`).
Clip load_row(const ManifestRow& row, const std::string& root, SkeletonCache& skeletons);

// Splits "a,b,c" (empty parts dropped).
std::vector<std::string> split_list(const std::string& s);

}  // namespace motiongen
