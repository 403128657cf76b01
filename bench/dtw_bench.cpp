// DTW cells per second: the SIMD batch kernel and the single-pair kernel
// against the plain textbook full-matrix DTW (tests/dtw/reference_dtw.h), in
// the same run, on the discriminator's workload shape (59 DOF x 6 styles,
// 120-frame windows and templates, band radius 3).
//
// usage: dtw_bench [--pairs N] [--length T] [--radius R] [--tsv FILE]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

#include "dtw/reference_dtw.h"
#include "motiongen/dtw/dtw.h"
#include "motiongen/mocap/io.h"

using namespace motiongen;

namespace {
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
}  // namespace

int main(int argc, char** argv) {
  int npairs = 59 * 6, length = 120, radius = 3;
  std::string tsv;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--pairs"))
      npairs = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--length"))
      length = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--radius"))
      radius = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--tsv"))
      tsv = argv[i + 1];
  }
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(0, 1);
  std::vector<std::vector<float>> a(static_cast<std::size_t>(npairs)), b(static_cast<std::size_t>(npairs));
  std::vector<dtw::Pair> pairs;
  for (int p = 0; p < npairs; ++p) {
    for (int t = 0; t < length; ++t) {
      a[static_cast<std::size_t>(p)].push_back(u(rng));
      b[static_cast<std::size_t>(p)].push_back(u(rng));
    }
    pairs.push_back({a[static_cast<std::size_t>(p)].data(), length, b[static_cast<std::size_t>(p)].data(), length});
  }
  const dtw::Band band{radius, false};
  std::vector<int> lo, hi;
  dtw::band_windows(length, length, band, lo, hi);
  double band_cells = 0;
  for (int i = 0; i < length; ++i) band_cells += hi[static_cast<std::size_t>(i)] - lo[static_cast<std::size_t>(i)] + 1;
  band_cells *= npairs;
  const double full_cells = static_cast<double>(length) * length * npairs;

  auto best_of = [](int reps, auto&& fn) {
    double best = 1e30;
    for (int r = 0; r < reps; ++r) {
      const double t0 = now();
      fn();
      best = std::min(best, now() - t0);
    }
    return best;
  };
  std::vector<float> out(static_cast<std::size_t>(npairs));
  double check = 0;
  const double t_ref = best_of(3, [&] {
    for (int p = 0; p < npairs; ++p)
      check += test::classic_dtw(a[static_cast<std::size_t>(p)], b[static_cast<std::size_t>(p)]);
  });
  const double t_ref_band = best_of(3, [&] {
    for (int p = 0; p < npairs; ++p)
      check += test::reference_dtw(a[static_cast<std::size_t>(p)], b[static_cast<std::size_t>(p)], radius, false);
  });
  dtw::Workspace ws;
  const double t_single = best_of(20, [&] {
    for (int p = 0; p < npairs; ++p)
      check += dtw::distance(a[static_cast<std::size_t>(p)], b[static_cast<std::size_t>(p)], band, ws);
  });
  const double t_batch1 = best_of(20, [&] { dtw::batch_distances(pairs, band, out.data(), 1); });
  const double t_batch2 = best_of(20, [&] { dtw::batch_distances(pairs, band, out.data(), 2); });
  const double ref_rate = full_cells / t_ref;
  std::printf("%d pairs of %d x %d frames, band radius %d (%.0f band cells per pair)\n", npairs, length, length, radius,
              band_cells / npairs);
  std::printf("%-40s %10.1f Mcells/s  %9.3f ms\n", "textbook full-matrix DTW (reference)", ref_rate / 1e6, t_ref * 1e3);
  std::printf("%-40s %10.1f Mcells/s  %9.3f ms  (same banded result: %.1fx faster)\n", "textbook with band mask",
              full_cells / t_ref_band / 1e6, t_ref_band * 1e3, t_ref_band / t_batch1);
  std::printf("%-40s %10.1f Mcells/s  %9.3f ms  %5.1fx reference cells/s\n", "motiongen single pair, 1 thread",
              band_cells / t_single / 1e6, t_single * 1e3, band_cells / t_single / ref_rate);
  std::printf("%-40s %10.1f Mcells/s  %9.3f ms  %5.1fx reference cells/s\n", "motiongen batch (SIMD lanes), 1 thread",
              band_cells / t_batch1 / 1e6, t_batch1 * 1e3, band_cells / t_batch1 / ref_rate);
  std::printf("%-40s %10.1f Mcells/s  %9.3f ms  %5.1fx reference cells/s\n", "motiongen batch (SIMD lanes), 2 threads",
              band_cells / t_batch2 / 1e6, t_batch2 * 1e3, band_cells / t_batch2 / ref_rate);
  std::printf("goal: batch >= 5x reference cells/s on one thread: %s\n",
              band_cells / t_batch1 / ref_rate >= 5 ? "met" : "NOT met");
  if (!tsv.empty()) {
    std::string body = "kernel\tcells\tseconds\tcells_per_s\n";
    auto row = [&](const char* k, double cells, double t) {
      body += std::string(k) + "\t" + std::to_string(cells) + "\t" + std::to_string(t) + "\t" +
              std::to_string(cells / t) + "\n";
    };
    row("reference_full", full_cells, t_ref);
    row("single", band_cells, t_single);
    row("batch_1thread", band_cells, t_batch1);
    row("batch_2threads", band_cells, t_batch2);
    write_file_atomic(tsv, body);
  }
  return check > 0 ? 0 : 1;
}
