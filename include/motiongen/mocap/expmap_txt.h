// The CMU-Mocap motion-prediction benchmark's text format (Li et al. 2018):
// one frame per row, comma-separated values (117 = 39 triples: global
// translation, global rotation as an exponential map, then joint exponential
// maps). A trailing comma is accepted. The reference loaders keep every 2nd row.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace motiongen {

struct ExpmapSequence {
  int frames = 0;
  int values = 0;            // per frame (117 for the benchmark)
  std::vector<double> data;  // frames x values, row-major
  const double* row(int f) const {
    return data.data() + static_cast<std::size_t>(f) * static_cast<std::size_t>(values);
  }
};

// Rows 0, keep, 2*keep, ... (keep = 2: the reference subsampling). Errors name
// the line; every row must have the same number of values.
ExpmapSequence parse_expmap_txt(std::string_view text, int keep = 2);
ExpmapSequence load_expmap_txt(const std::string& path, int keep = 2);

}  // namespace motiongen
