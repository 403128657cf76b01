// Batch DTW: pairs of equal lengths run in 16 SIMD lanes (one pair per lane),
// the band windows are shared, and groups are spread over OpenMP threads;
// lane blocks packed once (lane_distances) run up to kMaxBlocks at a time.
// Buffers are allocated once per thread per call, never per pair or cell.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <numeric>

#include "motiongen/dtw/dtw.h"
#include "motiongen/mocap/error.h"

namespace motiongen::dtw {

namespace {

constexpr int kLanes = 16;
constexpr float kInfinity = std::numeric_limits<float>::infinity();

struct LaneBuffers {
  std::vector<float> a, b, prev, cur;
  std::vector<int> lo, hi;
};

// Rows are stored with one sentinel column in front (index j + 1), and every
// cell a row reads outside the previous row's window holds +inf, so the cell
// update has no branches: c[j] = min(c[j-1], p[j], p[j-1]) + |a_i - b_j|.
// Windows only move right, so keeping that invariant costs O(1) per row.
//
// K blocks of queries (block k, lane l: A[k][i * as + l]) against K blocks
// of references, lane by lane: the K dependency chains of a row interleave,
// in vectors of VW lanes (GCC vector extensions). Rows hold K blocks per
// column ([column][block][lane]); c[j-1] stays in a register along the row.
// min(p[j], p[j-1]) comes first: only min + add then depend on c[j-1] (the
// same value as min(min(c[j-1], p[j]), p[j-1]) for finite input).
typedef float Vec8 __attribute__((vector_size(8 * sizeof(float))));
typedef std::int32_t Bits8 __attribute__((vector_size(8 * sizeof(float))));
typedef float Vec16 __attribute__((vector_size(16 * sizeof(float))));
typedef std::int32_t Bits16 __attribute__((vector_size(16 * sizeof(float))));
template <int VW>
struct VecOf;
template <>
struct VecOf<8> {
  typedef Vec8 Vec;
  typedef Bits8 Bits;
};
template <>
struct VecOf<16> {
  typedef Vec16 Vec;
  typedef Bits16 Bits;
};

template <int K, int VW>
__attribute__((always_inline)) inline void run_blocks_impl(const float* const* A, std::ptrdiff_t as,
                                                           const float* const* B, int n, int m, const int* wlo,
                                                           const int* whi, float* prev, float* cur, float* out) {
  typedef typename VecOf<VW>::Vec Vec;
  typedef typename VecOf<VW>::Bits VecBits;
  constexpr std::ptrdiff_t L = kLanes, W = K * kLanes;
  constexpr int V = K * kLanes / VW, H = kLanes / VW;  // vectors per column, per block
  const Vec inf = Vec{} + kInfinity;
  const VecBits magnitude = VecBits{} + 0x7fffffff;
  for (int j = -1; j <= whi[0]; ++j)
    for (int x = 0; x < W; ++x) prev[(j + 1) * W + x] = j == -1 ? 0.0f : kInfinity;
  for (int i = 0; i < n; ++i) {
    const int lo = wlo[i], hi = whi[i];
    Vec a[V], left[V];
    for (int v = 0; v < V; ++v) {
      std::memcpy(&a[v], A[v / H] + static_cast<std::ptrdiff_t>(i) * as + (v % H) * VW, sizeof(Vec));
      left[v] = inf;
    }
    float* c = cur + W;
    const float* p = prev + W;
    for (int x = 0; x < W; ++x) c[(lo - 1) * W + x] = kInfinity;
    for (int j = lo; j <= hi; ++j) {
      float* cj = c + static_cast<std::ptrdiff_t>(j) * W;
      const float* pj = p + static_cast<std::ptrdiff_t>(j) * W;
      for (int v = 0; v < V; ++v) {
        Vec up, diag, b;
        std::memcpy(&up, pj + v * VW, sizeof(Vec));
        std::memcpy(&diag, pj - W + v * VW, sizeof(Vec));
        std::memcpy(&b, B[v / H] + static_cast<std::ptrdiff_t>(j) * L + (v % H) * VW, sizeof(Vec));
        // std::min(x, y) is (y < x ? y : x): the same operand order, so a NaN
        // input gives what distance() gives.
        const Vec upper = diag < up ? diag : up;
        const Vec d = reinterpret_cast<Vec>(reinterpret_cast<VecBits>(a[v] - b) & magnitude);
        left[v] = (upper < left[v] ? upper : left[v]) + d;
        std::memcpy(cj + v * VW, &left[v], sizeof(Vec));
      }
    }
    const int next_hi = i + 1 < n ? whi[i + 1] : hi;
    for (int j = hi + 1; j <= next_hi; ++j)
      for (int x = 0; x < W; ++x) c[static_cast<std::ptrdiff_t>(j) * W + x] = kInfinity;
    std::swap(prev, cur);
  }
  for (int x = 0; x < W; ++x) out[x] = prev[static_cast<std::ptrdiff_t>(m) * W + x];
}

// A block's 16 lanes in one zmm register with AVX-512 when K > 1 (32
// registers hold four blocks' row state); otherwise two ymm per block (two
// dependency chains). AVX2 with K = 4 would spill its 16 registers of state,
// so it runs as two passes of K = 2. Timings: docs/experiments.md.
template <int K>
__attribute__((target("avx512f"))) void run_blocks_avx512(const float* const* A, std::ptrdiff_t as,
                                                          const float* const* B, int n, int m, const int* wlo,
                                                          const int* whi, float* prev, float* cur, float* out) {
  run_blocks_impl<K, 16>(A, as, B, n, m, wlo, whi, prev, cur, out);
}

// clang (14) cannot clone function templates: there the kernel is built for
// the baseline ISA only (correct, slower; the fuzz and sanitizer builds).
#if defined(__clang__)
#define MOTIONGEN_AVX2_CLONES
#else
#define MOTIONGEN_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#endif
template <int K>
MOTIONGEN_AVX2_CLONES void run_blocks_avx2(const float* const* A, std::ptrdiff_t as, const float* const* B, int n,
                                           int m, const int* wlo, const int* whi, float* prev, float* cur, float* out) {
  run_blocks_impl<K, 8>(A, as, B, n, m, wlo, whi, prev, cur, out);
}

template <int K>
void run_blocks(const float* const* A, std::ptrdiff_t as, const float* const* B, int n, int m, const int* wlo,
                const int* whi, float* prev, float* cur, float* out) {
  // MOTIONGEN_DTW_AVX2=1 takes the AVX2 path on an AVX-512 CPU (read once;
  // CTest runs the DTW tests both ways).
  static const bool avx512 = __builtin_cpu_supports("avx512f") && !std::getenv("MOTIONGEN_DTW_AVX2");
  if (avx512 && K > 1) {
    run_blocks_avx512<K>(A, as, B, n, m, wlo, whi, prev, cur, out);
  } else if constexpr (K > 2) {
    run_blocks_avx2<2>(A, as, B, n, m, wlo, whi, prev, cur, out);
    run_blocks_avx2<K - 2>(A + 2, as, B + 2, n, m, wlo, whi, prev, cur, out + 2 * kLanes);
  } else {
    run_blocks_avx2<K>(A, as, B, n, m, wlo, whi, prev, cur, out);
  }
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
           pairs[static_cast<std::size_t>(order[e])].n == first.n &&
           pairs[static_cast<std::size_t>(order[e])].m == first.m)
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
      const float* A = buf.a.data();
      const float* B = buf.b.data();
      run_blocks<1>(&A, kLanes, &B, n, m, buf.lo.data(), buf.hi.data(), buf.prev.data(), buf.cur.data(), result);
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
    for (int l = 0; l < kLanes; ++l)
      data[static_cast<std::size_t>(t) * kLanes + static_cast<std::size_t>(l)] = seqs[std::min(l, count - 1)][t];
}

const LaneWorkspace::Windows& LaneWorkspace::windows_for(int n, int m, const Band& band) {
  for (const Windows& w : windows)
    if (w.n == n && w.m == m && w.band.radius == band.radius && w.band.full == band.full) return w;
  if (windows.size() < kCachedShapes) {
    windows.reserve(kCachedShapes);  // references handed out stay valid while it fills
    windows.emplace_back();
    next = windows.size() - 1;
  }
  Windows& w = windows[next];
  next = (next + 1) % kCachedShapes;
  w.n = -1;  // stays invalid if band_windows throws
  band_windows(n, m, band, w.lo, w.hi);
  w.n = n;
  w.m = m;
  w.band = band;
  return w;
}

void lane_distances(const float* const* a, std::ptrdiff_t a_stride, int n, const LaneBlock* const* b, int count,
                    const Band& band, LaneWorkspace& ws, float* out) {
  if (n < 1) throw Error("DTW of an empty sequence");
  if (band.radius < 0) throw Error("DTW band radius must be >= 0");
  if (count < 0) throw Error("negative block count");
  if (a_stride < kLanes) throw Error("lane_distances needs a query stride of at least one block's lanes");
  for (int s = 0; s < count; s += kMaxBlocks) {
    const int k = std::min(kMaxBlocks, count - s);
    const int m = b[s]->length;
    for (int q = s; q < s + k; ++q)
      if (b[q]->length != m || m < 1) throw Error("lane_distances needs reference blocks of one length");
    const LaneWorkspace::Windows& w = ws.windows_for(n, m, band);
    const std::size_t need = static_cast<std::size_t>(m + 1) * kLanes * kMaxBlocks;
    if (ws.prev.size() < need) {
      ws.prev.resize(need);
      ws.cur.resize(need);
    }
    const float* B[kMaxBlocks];
    for (int q = 0; q < k; ++q) B[q] = b[s + q]->data.data();
    float* o = out + static_cast<std::ptrdiff_t>(s) * kLanes;
    const float* const* A = a + s;
    const int *lo = w.lo.data(), *hi = w.hi.data();
    switch (k) {
      case 1:
        run_blocks<1>(A, a_stride, B, n, m, lo, hi, ws.prev.data(), ws.cur.data(), o);
        break;
      case 2:
        run_blocks<2>(A, a_stride, B, n, m, lo, hi, ws.prev.data(), ws.cur.data(), o);
        break;
      case 3:
        run_blocks<3>(A, a_stride, B, n, m, lo, hi, ws.prev.data(), ws.cur.data(), o);
        break;
      default:
        run_blocks<4>(A, a_stride, B, n, m, lo, hi, ws.prev.data(), ws.cur.data(), o);
        break;
    }
  }
}

void lane_distances(const LaneBlock& a, const LaneBlock* const* b, int count, const Band& band, LaneWorkspace& ws,
                    float* out) {
  if (a.length < 1) throw Error("DTW of an empty sequence");
  if (band.radius < 0) throw Error("DTW band radius must be >= 0");
  if (count < 0) throw Error("negative block count");
  const float* A[kMaxBlocks];
  for (int k = 0; k < kMaxBlocks; ++k) A[k] = a.data.data();
  for (int s = 0; s < count; s += kMaxBlocks)
    lane_distances(A, kLanes, a.length, b + s, std::min(kMaxBlocks, count - s), band, ws,
                   out + static_cast<std::ptrdiff_t>(s) * kLanes);
}

}  // namespace motiongen::dtw
