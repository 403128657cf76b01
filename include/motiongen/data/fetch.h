// Getting the data: CMU trials from the CMU site's per-subject file layout
// (BASE/subjects/35/35.asf, BASE/subjects/35/35_01.amc, ...).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace motiongen::data {

struct FetchSettings {
  std::string base_url = "http://mocap.cs.cmu.edu";
  std::vector<std::string> subjects;  // e.g. "35", "09"
  std::vector<std::string> trials;    // e.g. "35_01"; their subjects are fetched too
  std::string to;                     // destination folder (DIR/35/35_01.amc, DIR/MANIFEST.tsv)
  std::string index;                  // optional trial<TAB>description file (labels)
  // Optional trial<TAB>style file (lines starting with # are comments): its
  // trials are fetched (added to `trials`) and labelled with its styles (it
  // serves as the index). The repository's data/cmu-default.tsv is one.
  std::string list;
  int probe_limit = 99;   // highest trial number probed
  void validate() const;  // throws Error
};

struct FetchReport {
  int downloaded = 0;
  int already_present = 0;           // valid files from an earlier run, not fetched again
  std::vector<std::string> missing;  // remote paths that were not there (or failed)
  std::string manifest;              // path of the MANIFEST.tsv written
  int manifest_rows = 0;
};

// A subject's trials are the numbered AMC files present, probed in order
// (01, 02, ...) until the first missing one; listed trials are fetched as
// listed. Every file is checked by parsing (an AMC against its subject's ASF,
// or another CMU ASF of the run when the subject has none) before it is
// renamed into place, so no half or broken file is ever left; a rerun skips
// what is already there. A missing file is reported and the rest fetched; a
// site that cannot be reached at all (no network, no such host) throws Error.
FetchReport fetch_cmu(const FetchSettings& settings, const std::function<void(const std::string&)>& log = {});

}  // namespace motiongen::data
