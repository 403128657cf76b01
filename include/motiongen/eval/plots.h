// Figures drawn by gnuplot (Debian `gnuplot-nox`): the data is written as TSV
// next to each PNG, and the gnuplot script too, so a figure can be redrawn.
#pragma once

#include <string>
#include <vector>

namespace motiongen::eval {

// Heatmap of a row-normalised confusion matrix (rows: true, columns: predicted).
// Returns false (and leaves the TSV and script) when gnuplot is missing or fails.
bool plot_confusion(const std::string& png, const std::vector<std::string>& rows, const std::vector<std::string>& cols,
                    const std::vector<std::vector<int>>& counts, const std::string& title);

// Curves y_k(t) against the frame index, one per label.
bool plot_curves(const std::string& png, const std::vector<std::string>& labels,
                 const std::vector<std::vector<float>>& curves, const std::string& title, const std::string& ylabel);

// Grouped bars: values[series][category].
bool plot_bars(const std::string& png, const std::vector<std::string>& categories,
               const std::vector<std::string>& series, const std::vector<std::vector<double>>& values,
               const std::string& title, const std::string& ylabel);

}  // namespace motiongen::eval
