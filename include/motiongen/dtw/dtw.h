// Dynamic time warping of one-dimensional sequences (one DOF each), the cost
// of the paper's Eq. 1: |a_t - b_q| per cell, summed along the warping path
// with the symmetric step pattern (i-1,j), (i,j-1), (i-1,j-1).
//
// Band: the Sakoe-Chiba band of `radius` cells around the length-normalised
// diagonal, c_i = i * (m-1) / (n-1): row i may use columns
// [ceil(c_i - r), floor(c_i + r)], clamped to [0, m-1] (the column nearest c_i
// where that is empty), with three additions
// that keep a path possible whatever the lengths: row 0 starts at column 0,
// the last row ends at column m-1, and each row starts no later than one
// column after the previous row ended. `full` lifts the band (classic DTW).
// The paper's |t - q| <= 3 is radius 3 for equal lengths.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

namespace motiongen::dtw {

struct Band {
  int radius = 3;
  bool full = false;
};

// Column window [lo[i], hi[i]] of each row i (vectors resized to n).
void band_windows(int n, int m, const Band& band, std::vector<int>& lo, std::vector<int>& hi);

// Scratch space reused across calls (no allocation once it has grown).
struct Workspace {
  std::vector<int> lo, hi;
  std::vector<float> prev, cur;
  std::vector<float> matrix;  // banded accumulated costs, for paths
  std::vector<int> row_offset;
};

// DTW distance of a (n values, stride as) and b (m values, stride bs).
float distance(const float* a, int n, int as, const float* b, int m, int bs, const Band& band, Workspace& ws);
inline float distance(const std::vector<float>& a, const std::vector<float>& b, const Band& band, Workspace& ws) {
  return distance(a.data(), static_cast<int>(a.size()), 1, b.data(), static_cast<int>(b.size()), 1, band, ws);
}

// Distance and the warping path (pairs (i, j) from (0,0) to (n-1, m-1)).
float distance_with_path(const float* a, int n, int as, const float* b, int m, int bs, const Band& band, Workspace& ws,
                         std::vector<std::pair<int, int>>& path);

// Many pairs at once. Pair p compares a[p] (length n[p]) with b[p] (length
// m[p]), both contiguous. Pairs with equal lengths run 16 at a time in SIMD
// lanes; groups are spread over `threads` threads (<= 0: all cores).
struct Pair {
  const float* a = nullptr;
  int n = 0;
  const float* b = nullptr;
  int m = 0;
};
void batch_distances(const std::vector<Pair>& pairs, const Band& band, float* out, int threads = 1);

// Sequences interleaved in SIMD lanes, packed once and reused (e.g. a model's
// templates): value t of lane l at data[t * kBlockLanes + l]; every lane has
// one length.
constexpr int kBlockLanes = 16;
struct LaneBlock {
  int length = 0;           // values per lane
  int lanes = 0;            // lanes holding a sequence (the others repeat the last one)
  std::vector<float> data;  // length * kBlockLanes
  // Fills the block with `count` (1..kBlockLanes) sequences of `length`
  // values; reuses its storage. Throws Error for an empty input.
  void pack(const float* const* seqs, int count, int length);
};

// Scratch of lane_distances (no allocation once it has grown): the row
// buffers and the band windows of the last few (n, m, band) shapes.
struct LaneWorkspace {
  struct Windows {
    int n = -1, m = -1;
    Band band{-1, false};
    std::vector<int> lo, hi;
  };
  static constexpr std::size_t kCachedShapes = 16;
  std::vector<Windows> windows;  // at most kCachedShapes
  std::size_t next = 0;          // the entry a new shape replaces once full
  std::vector<float> prev, cur;
  // The band windows of (n, m, band), computed on first use.
  const Windows& windows_for(int n, int m, const Band& band);
};

// DTW of lane l of `a` against lane l of each of `count` blocks b[0..count)
// (all of one length): out[k * kBlockLanes + l] for block k, every lane
// (unused lanes included). Up to kMaxBlocks blocks run together, as
// independent dependency chains; equal to distance() of every lane pair.
constexpr int kMaxBlocks = 4;
void lane_distances(const LaneBlock& a, const LaneBlock* const* b, int count, const Band& band, LaneWorkspace& ws,
                    float* out);

// The same with strided queries: block k's query lane l holds
// a[k][i * a_stride + l] at row i (i < n, a_stride >= kBlockLanes), so one
// array of rows serves blocks whose lanes start at different columns (e.g. a
// window's channels repeated along a row, each block starting at the channel
// of its first lane).
void lane_distances(const float* const* a, std::ptrdiff_t a_stride, int n, const LaneBlock* const* b, int count,
                    const Band& band, LaneWorkspace& ws, float* out);

}  // namespace motiongen::dtw
