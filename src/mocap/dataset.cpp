#include "motiongen/mocap/dataset.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <memory>

#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/bvh.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"

namespace motiongen {

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t c = s.find(',', start);
    const std::string part = s.substr(start, c == std::string::npos ? std::string::npos : c - start);
    if (!part.empty()) out.push_back(part);
    if (c == std::string::npos) break;
    start = c + 1;
  }
  return out;
}

namespace {
bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}
std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
}  // namespace

std::string trial_id(const ManifestRow& row) { return row.subject + "_" + row.trial; }

std::vector<const ManifestRow*> select_rows(const Manifest& manifest, const DatasetFilter& filter) {
  std::vector<const ManifestRow*> out;
  for (const ManifestRow& row : manifest.rows) {
    const std::string ext = extension_of(row.path);
    if (ext != "amc" && !(filter.with_bvh && ext == "bvh")) continue;
    if (!filter.dataset.empty() && lower(row.dataset) != lower(filter.dataset)) continue;
    if (!filter.styles.empty() && !contains(filter.styles, row.style)) continue;
    if (!filter.subjects.empty() && !contains(filter.subjects, row.subject)) continue;
    if (contains(filter.exclude_subjects, row.subject)) continue;
    if (!filter.trials.empty() && !contains(filter.trials, trial_id(row))) continue;
    out.push_back(&row);
  }
  return out;
}

Clip load_row(const ManifestRow& row, const std::string& root, SkeletonCache& skeletons) {
  if (extension_of(row.path) == "bvh") return load_bvh(root + "/" + row.path);
  if (row.skeleton.empty()) throw Error("manifest row has no skeleton column", row.path);
  auto& sk = skeletons[row.skeleton];
  if (!sk) sk = load_asf(root + "/" + row.skeleton);
  return load_amc(root + "/" + row.path, sk, row.fps);
}

std::vector<DatasetClip> load_dataset(const Manifest& manifest, const std::string& root, const DatasetFilter& filter) {
  SkeletonCache skeletons;
  std::vector<DatasetClip> out;
  for (const ManifestRow* row : select_rows(manifest, filter)) out.push_back({row, load_row(*row, root, skeletons)});
  return out;
}

}  // namespace motiongen
