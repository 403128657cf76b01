// MANIFEST.tsv: one row per data file (tab-separated, header row naming the
// columns: path, dataset, subject, trial, style, skeleton, frames, fps, ...).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace motiongen {

struct ManifestRow {
  std::string path;  // relative to the manifest's folder
  std::string dataset;
  std::string subject;
  std::string trial;
  std::string style;
  std::string skeleton;  // ASF to read an AMC with, relative to the manifest's folder
  std::optional<long long> frames;
  std::optional<double> fps;  // unset where the column holds a note, not a number
  std::optional<int> values_per_frame;
};

struct Manifest {
  std::string root;  // folder the paths are relative to
  std::vector<ManifestRow> rows;
  const ManifestRow* find(const std::string& relative_path) const;
  // The row of a file given by any path (relative to the working folder or
  // absolute): its path relative to `root` as written, else with symbolic
  // links resolved (a data folder reached through a link). Null if none.
  const ManifestRow* find_file(const std::string& path) const;
};

// Throws Error with file and line for a malformed manifest.
Manifest load_manifest(const std::string& path);
// The same on a manifest's text already in memory; path names it in errors
// and gives the root.
Manifest parse_manifest(const std::string& text, const std::string& path);

}  // namespace motiongen
