// The first kTimeSplitTrainFraction of a take trains, the rest after
// kTimeSplitGapFrames tests.
#include "reproduce/time_splits.h"

#include <algorithm>
#include <filesystem>
#include <utility>

#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/dataset.h"
#include "motiongen/mocap/io.h"
#include "reproduce/format.h"

namespace motiongen::reproduce {

std::vector<std::string> write_time_splits(const Manifest& manifest, const std::vector<eval::TimeSplitTake>& takes,
                                           const std::string& dir) {
  std::vector<std::string> present;
  std::string tsv = "path\tdataset\tsubject\ttrial\tstyle\tskeleton\tframes\tfps\tvalues_per_frame\n";
  std::vector<std::pair<std::string, std::string>> files;
  for (const eval::TimeSplitTake& take : takes) {
    DatasetFilter filter;
    filter.styles = {take.style};
    filter.trials = {take.trial};
    const auto clips = load_dataset(manifest, manifest.root, filter);
    for (const DatasetClip& c : clips) {
      const int frames = c.clip.frames();
      const int train = static_cast<int>(eval::kTimeSplitTrainFraction * frames), gap = eval::kTimeSplitGapFrames;
      if (frames - train - gap < 2) continue;
      const std::string subject = c.row->subject;
      const std::string asf_rel = "cmu/" + subject + "/" + subject + ".asf";
      if (std::none_of(files.begin(), files.end(), [&](const auto& file) { return file.first == dir + "/" + asf_rel; }))
        files.emplace_back(dir + "/" + asf_rel, write_asf(*c.clip.skeleton()));
      const std::pair<std::string, std::pair<int, int>> parts[2] = {{"train", {0, train}},
                                                                    {"test", {train + gap, frames - train - gap}}};
      for (const auto& [part, range] : parts) {
        const std::string rel = "cmu/" + subject + "/" + take.trial + "-" + part + ".amc";
        files.emplace_back(dir + "/" + rel, write_amc(frame_range(c.clip, range.first, range.second)));
        tsv += rel + "\tCMU\t" + subject + "\t" + c.row->trial + "-" + part + "\t" + take.style + "\t" + asf_rel +
               "\t" + std::to_string(range.second) + "\t" + format_g(c.clip.fps()) + "\t62\n";
      }
      present.push_back(take.trial);
    }
  }
  files.emplace_back(dir + "/MANIFEST.tsv", tsv);
  for (const auto& file : files) std::filesystem::create_directories(std::filesystem::path(file.first).parent_path());
  write_files_atomic(files);
  return present;
}

}  // namespace motiongen::reproduce
