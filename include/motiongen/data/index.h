// A MANIFEST.tsv for a folder tree of motion files (a user's full CMU
// download, another corpus), so that every command can train and evaluate on
// it: `motiongen data index DIR -o DIR/MANIFEST.tsv`.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace motiongen::data {

struct IndexSettings {
  std::string dir;  // the folder tree; the manifest's paths are relative to it
  // Optional trial<TAB>style file (# comments), e.g. data/cmu-default.tsv:
  // the style of each listed trial ("35_01"); other files get "unknown".
  std::string labels;
  // The dataset column: "" takes the first folder of each path in upper case
  // when it is cmu or hdm05 ("CMU", "HDM05"), else the folder's own name.
  std::string dataset;
  int threads = 1;        // files read side by side
  void validate() const;  // throws Error
};

struct IndexReport {
  std::string manifest;  // the MANIFEST.tsv text
  int asf = 0, amc = 0, bvh = 0;
  // Files that could not be read (one line each, with the reason); they get
  // no row.
  std::vector<std::string> skipped;
};

// Every .asf, .amc and .bvh below `dir` (sorted by path), parsed: an AMC
// against the ASF of its name's longest '_'-separated prefix in its folder or
// anywhere in the tree ("35_01" -> 35.asf, "HDM_bd_walk_001_120" ->
// HDM_bd.asf), else the first ASF of the same top folder that reads it (a
// note says so: CMU subjects without an ASF share the topology), frames, rate (an AMC's "# fps" comment, else 120; a
// BVH's own), values per frame, line endings, SHA-256 and size; subject and trial from CMU-style names ("35_01":
// subject 35, trial 01) or the ASF's stem. `progress(done, total)` is called after each file.
IndexReport index_folder(const IndexSettings& settings, const std::function<void(int, int)>& progress = {});

}  // namespace motiongen::data
