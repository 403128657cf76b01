// Template sets of a model or a calibration fold: per style, its template
// material clustered (k-medoids), one mean template per cluster and DOF.
#pragma once

#include <vector>

#include "discriminator/samples.h"
#include "motiongen/discriminator/settings.h"

namespace motiongen::discriminator {

struct TemplateSets {
  std::vector<std::vector<float>> templates;  // [set * channels + channel]
  std::vector<int> style;                     // per set
};
// Non-owning view of template sets (a model's or a fold's).
struct SetsView {
  const std::vector<std::vector<float>>& templates;
  const std::vector<int>& style;
  SetsView(const std::vector<std::vector<float>>& t, const std::vector<int>& s) : templates(t), style(s) {}
  SetsView(const TemplateSets& ts) : templates(ts.templates), style(ts.style) {}  // NOLINT: implicit on purpose
};

// Summed per-DOF DTW distance (each normalised by the two lengths) between
// every a[i] and b[j]: a.size() x b.size(), row-major (`symmetric`: b is a,
// only j > i is computed and mirrored; the diagonal is 0). Rows go to the DTW
// batch a block at a time, so memory stays bounded whatever the counts.
std::vector<double> cross_distances(const std::vector<const Sample*>& a, const std::vector<const Sample*>& b,
                                    int channels, const Settings& settings, bool symmetric = false);

// Template sets from the given samples: per style, its windows clustered
// into up to templates_per_style groups, one template per group and DOF
// (styles with no sample get no set).
TemplateSets build_templates(const std::vector<const Sample*>& samples, int styles, int channels,
                             const Settings& settings);

}  // namespace motiongen::discriminator
