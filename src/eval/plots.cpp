#include "motiongen/eval/plots.h"

#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "motiongen/mocap/io.h"

namespace motiongen::eval {

namespace {

std::string stem(const std::string& png) { return png.size() > 4 ? png.substr(0, png.size() - 4) : png; }

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// Runs `script` (saved beside the figure, naming `png`) with its output sent
// to a temporary file renamed onto `png` once gnuplot succeeded: a killed run
// leaves no half-drawn figure at the final name.
bool run_gnuplot(const std::string& script, const std::string& png) {
  const std::string tmp = png + ".tmp-motiongen-" + std::to_string(::getpid());
  std::string to_tmp = script;
  const std::string line = "set output " + quoted(png);
  const std::size_t at = to_tmp.find(line);
  if (at == std::string::npos) return false;
  to_tmp.replace(at, line.size(), "set output " + quoted(tmp));
  // A gnuplot that is missing or exits early closes the pipe: writing to it
  // must fail (EPIPE), not kill the process with SIGPIPE.
  // (Set after popen: gnuplot itself keeps the default.)
  std::FILE* pipe = ::popen("gnuplot 2>/dev/null", "w");
  struct sigaction ignore {
  }, previous{};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &previous);
  bool ok = false;
  if (pipe) {
    const bool written = std::fwrite(to_tmp.data(), 1, to_tmp.size(), pipe) == to_tmp.size();
    ok = ::pclose(pipe) == 0 && written && std::rename(tmp.c_str(), png.c_str()) == 0;
  }
  ::sigaction(SIGPIPE, &previous, nullptr);
  if (!pipe) return false;
  if (!ok) std::remove(tmp.c_str());
  return ok;
}

}  // namespace

bool plot_confusion(const std::string& png, const std::vector<std::string>& rows, const std::vector<std::string>& cols,
                    const std::vector<std::vector<int>>& counts, const std::string& title) {
  const std::string base = stem(png);
  std::string data;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    int total = 0;
    for (int v : counts[r]) total += v;
    for (std::size_t c = 0; c < cols.size(); ++c) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%zu\t%zu\t%.3f\n", c, r, total ? static_cast<double>(counts[r][c]) / total : 0.0);
      data += buf;
    }
    data += "\n";
  }
  write_file_atomic(base + ".tsv", data);
  std::string xt, yt;
  for (std::size_t c = 0; c < cols.size(); ++c) xt += (c ? ", " : "") + quoted(cols[c]) + " " + std::to_string(c);
  for (std::size_t r = 0; r < rows.size(); ++r) yt += (r ? ", " : "") + quoted(rows[r]) + " " + std::to_string(r);
  const std::string script =
      "set terminal pngcairo noenhanced size 900,760 font 'sans,10'\nset output " + quoted(png) + "\nset title " +
      quoted(title) + "\nset xlabel 'recognised as'\nset ylabel 'true style'\nset xtics (" + xt +
      ") rotate by 35 right\nset ytics (" + yt + ")\nset yrange [" + std::to_string(rows.size()) +
      "-0.5:-0.5]\nset xrange [-0.5:" + std::to_string(cols.size()) +
      "-0.5]\nset cbrange [0:1]\nset palette defined (0 'white', 1 '#08519c')\nunset key\n"
      "plot " +
      quoted(base + ".tsv") + " using 1:2:3 with image, '' using 1:2:(sprintf('%.2f',$3)) with labels font 'sans,9'\n";
  write_file_atomic(base + ".gp", script);
  return run_gnuplot(script, png);
}

bool plot_curves(const std::string& png, const std::vector<std::string>& labels,
                 const std::vector<std::vector<float>>& curves, const std::string& title, const std::string& ylabel) {
  const std::string base = stem(png);
  std::string data = "frame";
  for (const std::string& l : labels) data += "\t" + l;
  data += "\n";
  std::size_t n = 0;
  for (const auto& c : curves) n = std::max(n, c.size());
  for (std::size_t t = 0; t < n; ++t) {
    data += std::to_string(t);
    for (const auto& c : curves) data += "\t" + (t < c.size() ? std::to_string(c[t]) : std::string("NaN"));
    data += "\n";
  }
  write_file_atomic(base + ".tsv", data);
  std::string plot = "plot ";
  for (std::size_t k = 0; k < labels.size(); ++k)
    plot += (k ? ", " : "") + quoted(base + ".tsv") + " using 1:" + std::to_string(k + 2) + " with lines lw 2 title " +
            quoted(labels[k]);
  const std::string script = "set terminal pngcairo noenhanced size 900,500 font 'sans,10'\nset output " + quoted(png) +
                             "\nset title " + quoted(title) + "\nset xlabel 'frame (120 fps)'\nset ylabel " +
                             quoted(ylabel) + "\nset key top right\nset grid\n" + plot + "\n";
  write_file_atomic(base + ".gp", script);
  return run_gnuplot(script, png);
}

bool plot_bars(const std::string& png, const std::vector<std::string>& categories,
               const std::vector<std::string>& series, const std::vector<std::vector<double>>& values,
               const std::string& title, const std::string& ylabel) {
  const std::string base = stem(png);
  std::string data = "category";
  for (const std::string& l : series) data += "\t" + l;
  data += "\n";
  for (std::size_t c = 0; c < categories.size(); ++c) {
    data += quoted(categories[c]);
    for (std::size_t k = 0; k < series.size(); ++k)
      data += "\t" +
              (c < values[k].size() && std::isfinite(values[k][c]) ? std::to_string(values[k][c]) : std::string("NaN"));
    data += "\n";
  }
  write_file_atomic(base + ".tsv", data);
  std::string plot = "plot ";
  for (std::size_t k = 0; k < series.size(); ++k)
    plot += (k ? ", " : "") + quoted(base + ".tsv") + " skip 1 using " + std::to_string(k + 2) +
            (k == 0 ? ":xtic(1)" : "") + " title " + quoted(series[k]);
  const std::string script =
      "set terminal pngcairo noenhanced size 900,500 font 'sans,10'\nset output " + quoted(png) + "\nset title " +
      quoted(title) + "\nset ylabel " + quoted(ylabel) +
      "\nset style data histogram\nset style histogram cluster gap 1\nset style fill solid 0.8 border -1\n"
      "set datafile separator '\\t'\nset yrange [0:105]\nset key outside bottom center horizontal\nset grid ytics\n" +
      plot + "\n";
  write_file_atomic(base + ".gp", script);
  return run_gnuplot(script, png);
}

}  // namespace motiongen::eval
