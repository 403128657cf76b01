// The figures' data and gnuplot scripts (written whether or not gnuplot is
// installed), and the PNG where gnuplot draws it.
#include "motiongen/eval/plots.h"

#include <gtest/gtest.h>

#include <fstream>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "mocap/temp_dir.h"
#include "motiongen/mocap/io.h"

namespace motiongen::eval {
namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A drawn PNG must be there; without gnuplot nothing is drawn.
void expect_png_if_drawn(bool drawn, const std::string& png) {
  if (!drawn) return;
  ASSERT_TRUE(std::filesystem::exists(png));
  EXPECT_EQ(read_file(png).substr(0, 4), "\x89PNG");
}

TEST(Plots, ConfusionRowsAreNormalised) {
  const test::TempDir dir;
  const std::string png = dir / "confusion.png";
  const bool drawn =
      plot_confusion(png, {"walk", "run"}, {"walk", "run", "unknown"}, {{3, 1, 0}, {0, 0, 0}}, "say \"hi\"");
  // x = predicted column, y = true row, value = count / row total (0 for an empty row).
  EXPECT_EQ(read_file(dir / "confusion.tsv"),
            "0\t0\t0.750\n1\t0\t0.250\n2\t0\t0.000\n\n"
            "0\t1\t0.000\n1\t1\t0.000\n2\t1\t0.000\n\n");
  const std::string gp = read_file(dir / "confusion.gp");
  EXPECT_TRUE(contains(gp, "set output \"" + png + "\"\n")) << gp;
  EXPECT_TRUE(contains(gp, "set title \"say \\\"hi\\\"\"\n")) << gp;
  EXPECT_TRUE(contains(gp, "set xtics (\"walk\" 0, \"run\" 1, \"unknown\" 2)")) << gp;
  EXPECT_TRUE(contains(gp, "set ytics (\"walk\" 0, \"run\" 1)\n")) << gp;
  EXPECT_TRUE(contains(gp, "set yrange [2-0.5:-0.5]\nset xrange [-0.5:3-0.5]\n")) << gp;
  EXPECT_TRUE(contains(gp, "plot \"" + dir / "confusion.tsv" + "\" using 1:2:3 with image")) << gp;
  expect_png_if_drawn(drawn, png);
}

TEST(Plots, CurvesPadShorterCurvesWithNaN) {
  const test::TempDir dir;
  const std::string png = dir / "curves.png";
  const bool drawn = plot_curves(png, {"walk", "run"}, {{0.5f, 0.25f, 1.0f}, {2.0f}}, "votes", "share");
  EXPECT_EQ(read_file(dir / "curves.tsv"),
            "frame\twalk\trun\n"
            "0\t0.500000\t2.000000\n"
            "1\t0.250000\tNaN\n"
            "2\t1.000000\tNaN\n");
  const std::string gp = read_file(dir / "curves.gp");
  const std::string tsv = "\"" + dir / "curves.tsv" + "\"";
  EXPECT_TRUE(contains(gp, "set ylabel \"share\"\n")) << gp;
  EXPECT_TRUE(contains(gp, "plot " + tsv + " using 1:2 with lines lw 2 title \"walk\", " + tsv +
                               " using 1:3 with lines lw 2 title \"run\"\n"))
      << gp;
  expect_png_if_drawn(drawn, png);
}

TEST(Plots, BarsWriteNaNForMissingAndNonFiniteValues) {
  const test::TempDir dir;
  const std::string png = dir / "bars.png";
  const bool drawn =
      plot_bars(png, {"walk", "jump"}, {"ours", "paper"}, {{91.5, std::nan("")}, {88.0}}, "accuracy", "%");
  EXPECT_EQ(read_file(dir / "bars.tsv"),
            "category\tours\tpaper\n"
            "\"walk\"\t91.500000\t88.000000\n"
            "\"jump\"\tNaN\tNaN\n");
  const std::string gp = read_file(dir / "bars.gp");
  const std::string tsv = "\"" + dir / "bars.tsv" + "\"";
  EXPECT_TRUE(contains(
      gp, "plot " + tsv + " skip 1 using 2:xtic(1) title \"ours\", " + tsv + " skip 1 using 3 title \"paper\"\n"))
      << gp;
  expect_png_if_drawn(drawn, png);
}

TEST(Plots, WithoutGnuplotTheDataAndScriptStay) {
  const test::TempDir dir;
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", (dir / "empty").c_str(), 1);  // no gnuplot to be found
  const bool drawn = plot_curves(dir / "c.png", {"a"}, {{1.0f}}, "t", "y");
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_FALSE(drawn);
  EXPECT_TRUE(std::filesystem::exists(dir / "c.tsv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "c.gp"));
  EXPECT_FALSE(std::filesystem::exists(dir / "c.png"));
}

TEST(Plots, AGnuplotThatExitsWithoutReadingIsAFailedFigureNotASignal) {
  const test::TempDir dir;
  std::filesystem::create_directories(dir / "bin");
  {
    std::ofstream fake(dir / "bin/gnuplot");
    fake << "#!/bin/sh\nexec 0<&-\nsleep 0.2\nexit 1\n";  // closes its input at once
  }
  std::filesystem::permissions(dir / "bin/gnuplot", std::filesystem::perms::owner_all);
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", (dir / "bin" + ":" + saved).c_str(), 1);
  // A script longer than a pipe's buffer: the write meets the closed pipe.
  const bool drawn = plot_curves(dir / "c.png", {"a"}, {{1.0f}}, std::string(200000, 't'), "y");
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_FALSE(drawn);
  EXPECT_TRUE(std::filesystem::exists(dir / "c.gp"));
  EXPECT_FALSE(std::filesystem::exists(dir / "c.png"));
}

}  // namespace
}  // namespace motiongen::eval
