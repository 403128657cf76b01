// Batch DTW: pairs of equal lengths run in 16 SIMD lanes (one pair per lane),
// the band windows are shared, and groups are spread over OpenMP threads;
// lane blocks packed once (lane_distances) run up to kMaxBlocks at a time.
// Buffers are allocated once per thread per call, never per pair or cell.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "dtw/dtw.h"
#include "mocap/error.h"

namespace motiongen::dtw {

namespace {

constexpr int kLanes = 16;
constexpr float kInf = std::numeric_limits<float>::infinity();

struct LaneBuffers {
  std::vector<float> a, b, prev, cur;
  std::vector<int> lo, hi;
};

// Rows are stored with one sentinel column in front (index j + 1), and every
// cell a row reads outside the previous row's window holds +inf, so the cell
// update has no branches: c[j] = min(c[j-1], p[j], p[j-1]) + |a_i - b_j|.
// Windows only move right, so keeping that invariant costs O(1) per row.
//
// One block of queries (lane l: A[i * kLanes + l]) against K blocks of
// references, lane by lane: the K dependency chains of a row interleave.
// Rows hold K blocks per column ([column][block][lane]). min(p[j], p[j-1])
// comes first: only min + add then depend on c[j-1] (the same value as
// min(min(c[j-1], p[j]), p[j-1]): no NaN here).
template <int K>
__attribute__((target_clones("avx2", "default")))
void run_blocks(const float* A, const float* const* B, int n, int m, const int* wlo, const int* whi, float* prev,
                float* cur, float* out) {
  constexpr std::ptrdiff_t L = kLanes, W = K * kLanes;
  for (int j = -1; j <= whi[0]; ++j)
    for (int x = 0; x < W; ++x) prev[(j + 1) * W + x] = j == -1 ? 0.0f : kInf;
  for (int i = 0; i < n; ++i) {
    const int lo = wlo[i], hi = whi[i];
    const float* ai = A + static_cast<std::ptrdiff_t>(i) * L;
    float* c = cur + W;
    const float* p = prev + W;
    for (int x = 0; x < W; ++x) c[(lo - 1) * W + x] = kInf;
    for (int j = lo; j <= hi; ++j) {
      float* cj = c + static_cast<std::ptrdiff_t>(j) * W;
      const float* pj = p + static_cast<std::ptrdiff_t>(j) * W;
      for (int k = 0; k < K; ++k) {
        const float* bj = B[k] + static_cast<std::ptrdiff_t>(j) * L;
        for (int l = 0; l < L; ++l) {
          const std::ptrdiff_t x = k * L + l;
          const float up = std::min(pj[x], pj[x - W]);
          cj[x] = std::min(cj[x - W], up) + std::fabs(ai[l] - bj[l]);
        }
      }
    }
    const int next_hi = i + 1 < n ? whi[i + 1] : hi;
    for (int j = hi + 1; j <= next_hi; ++j)
      for (int x = 0; x < W; ++x) c[static_cast<std::ptrdiff_t>(j) * W + x] = kInf;
    std::swap(prev, cur);
  }
  for (int x = 0; x < W; ++x) out[x] = prev[static_cast<std::ptrdiff_t>(m) * W + x];
}

}  // namespace

void batch_distances(const std::vector<Pair>& pairs, const Band& band, float* out, int threads) {
  if (pairs.empty()) return;
  // Group pairs by (n, m), then into chunks of kLanes.
  std::vector<int> order(pairs.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
    const Pair& p = pairs[static_cast<std::size_t>(x)];
    const Pair& q = pairs[static_cast<std::size_t>(y)];
    return p.n != q.n ? p.n < q.n : p.m < q.m;
  });
  std::vector<std::pair<int, int>> groups;  // [begin, end) in order
  for (std::size_t s = 0; s < order.size();) {
    const Pair& first = pairs[static_cast<std::size_t>(order[s])];
    std::size_t e = s;
    while (e < order.size() && e - s < static_cast<std::size_t>(kLanes) &&
           pairs[static_cast<std::size_t>(order[e])].n == first.n && pairs[static_cast<std::size_t>(order[e])].m == first.m)
      ++e;
    groups.emplace_back(static_cast<int>(s), static_cast<int>(e));
    s = e;
  }
  int max_n = 0, max_m = 0;
  for (const Pair& p : pairs) {
    max_n = std::max(max_n, p.n);
    max_m = std::max(max_m, p.m);
  }
  // Validate lengths and the band outside the parallel region (errors throw here).
  for (const Pair& p : pairs)
    if (p.n <= 0 || p.m <= 0 || !p.a || !p.b) throw Error("DTW of an empty sequence");
  if (band.radius < 0) throw Error("DTW band radius must be >= 0");

  const int nthreads = threads > 0 ? threads : omp_get_max_threads();
#pragma omp parallel num_threads(nthreads)
  {
    LaneBuffers buf;
    buf.a.resize(static_cast<std::size_t>(max_n) * kLanes);
    buf.b.resize(static_cast<std::size_t>(max_m) * kLanes);
    buf.prev.resize(static_cast<std::size_t>(max_m + 1) * kLanes);
    buf.cur.resize(static_cast<std::size_t>(max_m + 1) * kLanes);
    buf.lo.reserve(static_cast<std::size_t>(max_n));
    buf.hi.reserve(static_cast<std::size_t>(max_n));
    int cached_n = -1, cached_m = -1;
    float result[kLanes];
#pragma omp for schedule(dynamic, 4)
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const auto [s, e] = groups[g];
      const Pair& first = pairs[static_cast<std::size_t>(order[static_cast<std::size_t>(s)])];
      const int n = first.n, m = first.m;
      if (n != cached_n || m != cached_m) {
        band_windows(n, m, band, buf.lo, buf.hi);
        cached_n = n;
        cached_m = m;
      }
      for (int l = 0; l < kLanes; ++l) {
        const Pair& p = pairs[static_cast<std::size_t>(order[static_cast<std::size_t>(std::min(s + l, e - 1))])];
        for (int i = 0; i < n; ++i) buf.a[static_cast<std::size_t>(i) * kLanes + static_cast<std::size_t>(l)] = p.a[i];
        for (int j = 0; j < m; ++j) buf.b[static_cast<std::size_t>(j) * kLanes + static_cast<std::size_t>(l)] = p.b[j];
      }
      const float* B = buf.b.data();
      run_blocks<1>(buf.a.data(), &B, n, m, buf.lo.data(), buf.hi.data(), buf.prev.data(), buf.cur.data(), result);
      for (int l = 0; l < e - s; ++l) out[order[static_cast<std::size_t>(s + l)]] = result[l];
    }
  }
}

void LaneBlock::pack(const float* const* seqs, int count, int len) {
  static_assert(kBlockLanes == kLanes, "one lane count");
  if (count < 1 || count > kLanes || len < 1) throw Error("DTW of an empty sequence");
  for (int l = 0; l < count; ++l)
    if (!seqs[l]) throw Error("DTW of an empty sequence");
  length = len;
  lanes = count;
  data.resize(static_cast<std::size_t>(len) * kLanes);
  for (int t = 0; t < len; ++t)
    for (int l = 0; l < kLanes; ++l) data[static_cast<std::size_t>(t) * kLanes + static_cast<std::size_t>(l)] = seqs[std::min(l, count - 1)][t];
}

void lane_distances(const LaneBlock& a, const LaneBlock* const* b, int count, const Band& band, LaneWorkspace& ws,
                    float* out) {
  if (a.length < 1) throw Error("DTW of an empty sequence");
  if (band.radius < 0) throw Error("DTW band radius must be >= 0");
  if (count < 0) throw Error("negative block count");
  for (int s = 0; s < count; s += kMaxBlocks) {
    const int k = std::min(kMaxBlocks, count - s);
    const int m = b[s]->length;
    for (int q = s; q < s + k; ++q)
      if (b[q]->length != m || m < 1) throw Error("lane_distances needs reference blocks of one length");
    if (a.length != ws.n || m != ws.m || band.radius != ws.band.radius || band.full != ws.band.full) {
      band_windows(a.length, m, band, ws.lo, ws.hi);
      ws.n = a.length;
      ws.m = m;
      ws.band = band;
    }
    const std::size_t need = static_cast<std::size_t>(m + 1) * kLanes * kMaxBlocks;
    if (ws.prev.size() < need) {
      ws.prev.resize(need);
      ws.cur.resize(need);
    }
    const float* B[kMaxBlocks];
    for (int q = 0; q < k; ++q) B[q] = b[s + q]->data.data();
    float* o = out + static_cast<std::ptrdiff_t>(s) * kLanes;
    const float* A = a.data.data();
    switch (k) {
      case 1: run_blocks<1>(A, B, a.length, m, ws.lo.data(), ws.hi.data(), ws.prev.data(), ws.cur.data(), o); break;
      case 2: run_blocks<2>(A, B, a.length, m, ws.lo.data(), ws.hi.data(), ws.prev.data(), ws.cur.data(), o); break;
      case 3: run_blocks<3>(A, B, a.length, m, ws.lo.data(), ws.hi.data(), ws.prev.data(), ws.cur.data(), o); break;
      default: run_blocks<4>(A, B, a.length, m, ws.lo.data(), ws.hi.data(), ws.prev.data(), ws.cur.data(), o); break;
    }
  }
}

}  // namespace motiongen::dtw
