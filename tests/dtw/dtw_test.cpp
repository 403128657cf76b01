#include "dtw/dtw.h"

#include <gtest/gtest.h>

#include <random>

#include "dtw/reference_dtw.h"
#include "mocap/error.h"

namespace motiongen::dtw {
namespace {

std::vector<float> random_walk(std::mt19937& rng, int n) {
  std::normal_distribution<float> step(0, 1);
  std::vector<float> v(static_cast<std::size_t>(n));
  float x = 0;
  for (float& e : v) e = (x += step(rng));
  return v;
}

TEST(Dtw, FullBandEqualsClassicDtw) {
  std::mt19937 rng(1);
  Workspace ws;
  for (int t = 0; t < 200; ++t) {
    const auto a = random_walk(rng, 1 + static_cast<int>(rng() % 60));
    const auto b = random_walk(rng, 1 + static_cast<int>(rng() % 60));
    const double want = test::classic_dtw(a, b);
    EXPECT_NEAR(distance(a, b, {3, true}, ws), want, 1e-4 * (1 + want));
    EXPECT_NEAR(test::reference_dtw(a, b, 3, true), want, 1e-9 * (1 + want));
  }
}

TEST(Dtw, BandedEqualsTextbookReference) {
  std::mt19937 rng(2);
  Workspace ws;
  for (int radius : {0, 1, 3, 10}) {
    for (int t = 0; t < 150; ++t) {
      const int n = 1 + static_cast<int>(rng() % 80);
      const int m = 1 + static_cast<int>(rng() % 80);
      const auto a = random_walk(rng, n), b = random_walk(rng, m);
      const double want = test::reference_dtw(a, b, radius, false);
      ASSERT_TRUE(std::isfinite(want));
      EXPECT_NEAR(distance(a, b, {radius, false}, ws), want, 1e-4 * (1 + want)) << n << "x" << m << " r=" << radius;
    }
  }
}

TEST(Dtw, NarrowBandCostsAtLeastTheFullBand) {
  std::mt19937 rng(3);
  Workspace ws;
  for (int t = 0; t < 100; ++t) {
    const auto a = random_walk(rng, 50), b = random_walk(rng, 70);
    EXPECT_GE(distance(a, b, {3, false}, ws) + 1e-3f, distance(a, b, {3, true}, ws));
  }
}

TEST(Dtw, PathIsMonotoneConnectedAndSumsToTheDistance) {
  std::mt19937 rng(4);
  Workspace ws;
  for (int t = 0; t < 100; ++t) {
    const int n = 1 + static_cast<int>(rng() % 40), m = 1 + static_cast<int>(rng() % 40);
    const auto a = random_walk(rng, n), b = random_walk(rng, m);
    std::vector<std::pair<int, int>> path;
    const float d = distance_with_path(a.data(), n, 1, b.data(), m, 1, {3, false}, ws, path);
    EXPECT_NEAR(d, distance(a, b, {3, false}, ws), 1e-4 * (1 + d));
    ASSERT_EQ(path.front(), std::make_pair(0, 0));
    ASSERT_EQ(path.back(), std::make_pair(n - 1, m - 1));
    double sum = 0;
    for (std::size_t k = 0; k < path.size(); ++k) {
      sum += std::abs(a[static_cast<std::size_t>(path[k].first)] - b[static_cast<std::size_t>(path[k].second)]);
      if (k == 0) continue;
      const int di = path[k].first - path[k - 1].first, dj = path[k].second - path[k - 1].second;
      ASSERT_TRUE((di == 1 && dj == 0) || (di == 0 && dj == 1) || (di == 1 && dj == 1));
    }
    EXPECT_NEAR(sum, d, 1e-3 * (1 + d));
  }
}

TEST(Dtw, StridedInputReadsEveryStrideValue) {
  const std::vector<float> a = {1, 9, 2, 9, 3, 9};  // 1 2 3 at stride 2
  const std::vector<float> b = {1, 2, 4};
  Workspace ws;
  EXPECT_FLOAT_EQ(distance(a.data(), 3, 2, b.data(), 3, 1, {1, false}, ws), 1.0f);
}

TEST(Dtw, BatchEqualsSinglePairs) {
  std::mt19937 rng(5);
  std::vector<std::vector<float>> seqs;
  for (int k = 0; k < 60; ++k) seqs.push_back(random_walk(rng, k % 3 == 0 ? 40 : (k % 3 == 1 ? 40 : 25 + k % 7)));
  std::vector<Pair> pairs;
  for (std::size_t x = 0; x < seqs.size(); ++x)
    for (std::size_t y = 0; y < seqs.size(); y += 3)
      pairs.push_back({seqs[x].data(), static_cast<int>(seqs[x].size()), seqs[y].data(), static_cast<int>(seqs[y].size())});
  for (int threads : {1, 2}) {
    std::vector<float> out(pairs.size(), -1);
    batch_distances(pairs, {3, false}, out.data(), threads);
    Workspace ws;
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      const float want = distance(pairs[p].a, pairs[p].n, 1, pairs[p].b, pairs[p].m, 1, {3, false}, ws);
      ASSERT_NEAR(out[p], want, 1e-4 * (1 + want)) << p;
    }
  }
}

// Lane blocks: one block of queries against 1-6 blocks of references (run
// up to 4 at a time, partial lanes) equals the single-pair DTW, for every band.
TEST(Dtw, LaneBlocksEqualPairs) {
  std::mt19937 rng(6);
  std::vector<std::vector<float>> q, r;
  for (int k = 0; k < 11; ++k) q.push_back(random_walk(rng, 40));
  for (int k = 0; k < 6 * 11; ++k) r.push_back(random_walk(rng, 33));
  std::vector<const float*> qp;
  for (const auto& x : q) qp.push_back(x.data());
  LaneBlock a;
  a.pack(qp.data(), 11, 40);
  EXPECT_EQ(a.lanes, 11);
  std::vector<LaneBlock> blocks(6);
  std::vector<const LaneBlock*> bp;
  for (int k = 0; k < 6; ++k) {
    std::vector<const float*> rp;
    for (int l = 0; l < 11; ++l) rp.push_back(r[static_cast<std::size_t>(k * 11 + l)].data());
    blocks[static_cast<std::size_t>(k)].pack(rp.data(), 11, 33);
    bp.push_back(&blocks[static_cast<std::size_t>(k)]);
  }
  LaneWorkspace ws;
  for (const Band band : {Band{3, false}, Band{0, false}, Band{7, false}, Band{3, true}})
    for (int count : {1, 4, 6}) {
      std::vector<float> got(static_cast<std::size_t>(count) * kBlockLanes, -1);
      lane_distances(a, bp.data(), count, band, ws, got.data());
      Workspace single;
      for (int k = 0; k < count; ++k)
        for (int l = 0; l < 11; ++l) {
          const float want = distance(q[static_cast<std::size_t>(l)], r[static_cast<std::size_t>(k * 11 + l)], band, single);
          ASSERT_NEAR(got[static_cast<std::size_t>(k * kBlockLanes + l)], want, 1e-4 * (1 + want)) << "block " << k << " lane " << l;
        }
    }
  // Blocks of different lengths in one call, an empty block: errors.
  LaneBlock other;
  other.pack(qp.data(), 3, 20);
  const LaneBlock* mixed[2] = {&blocks[0], &other};
  std::vector<float> out(2 * kBlockLanes);
  EXPECT_THROW(lane_distances(a, mixed, 2, {3, false}, ws, out.data()), Error);
  EXPECT_THROW(other.pack(qp.data(), 0, 20), Error);
  EXPECT_THROW(other.pack(qp.data(), 17, 20), Error);
}

// Strided queries: rows repeating 5 sequences (column j holds sequence
// j % 5), each block reading 16 lanes from its own start column, against
// reference blocks whose lane l pairs with sequence (start + l) % 5; blocks
// of 1-6 per call, every band: equal to the single-pair DTW.
TEST(Dtw, StridedLaneQueriesEqualPairs) {
  std::mt19937 rng(8);
  constexpr int kSeqs = 5, kWidth = kSeqs + kBlockLanes - 1, kN = 37, kM = 29;
  std::vector<std::vector<float>> q, r;
  for (int k = 0; k < kSeqs; ++k) q.push_back(random_walk(rng, kN));
  for (int k = 0; k < 6 * kBlockLanes; ++k) r.push_back(random_walk(rng, kM));
  std::vector<float> rows(static_cast<std::size_t>(kN) * kWidth);
  for (int t = 0; t < kN; ++t)
    for (int j = 0; j < kWidth; ++j) rows[static_cast<std::size_t>(t * kWidth + j)] = q[static_cast<std::size_t>(j % kSeqs)][static_cast<std::size_t>(t)];
  std::vector<LaneBlock> blocks(6);
  std::vector<const LaneBlock*> bp;
  std::vector<const float*> ap;
  for (int k = 0; k < 6; ++k) {
    std::vector<const float*> rp;
    for (int l = 0; l < kBlockLanes; ++l) rp.push_back(r[static_cast<std::size_t>(k * kBlockLanes + l)].data());
    blocks[static_cast<std::size_t>(k)].pack(rp.data(), kBlockLanes, kM);
    bp.push_back(&blocks[static_cast<std::size_t>(k)]);
    ap.push_back(rows.data() + (k * kBlockLanes) % kSeqs);
  }
  LaneWorkspace ws;
  for (const Band band : {Band{3, false}, Band{0, false}, Band{3, true}})
    for (int count : {1, 3, 6}) {
      std::vector<float> got(static_cast<std::size_t>(count) * kBlockLanes, -1);
      lane_distances(ap.data(), kWidth, kN, bp.data(), count, band, ws, got.data());
      Workspace single;
      for (int k = 0; k < count; ++k)
        for (int l = 0; l < kBlockLanes; ++l) {
          const int seq = (k * kBlockLanes + l) % kSeqs;
          const float want = distance(q[static_cast<std::size_t>(seq)], r[static_cast<std::size_t>(k * kBlockLanes + l)], band, single);
          ASSERT_NEAR(got[static_cast<std::size_t>(k * kBlockLanes + l)], want, 1e-4 * (1 + want)) << "block " << k << " lane " << l;
        }
    }
  // More shapes than the workspace caches: still right after eviction.
  for (int n = 2; n < kN; n += 2) {
    std::vector<float> got(kBlockLanes);
    lane_distances(ap.data(), kWidth, n, bp.data(), 1, {3, false}, ws, got.data());
    Workspace single;
    const std::vector<float> head(q[0].begin(), q[0].begin() + n);
    EXPECT_NEAR(got[0], distance(head, r[0], {3, false}, single), 1e-4) << n;
  }
  EXPECT_LE(ws.windows.size(), LaneWorkspace::kCachedShapes);
  std::vector<float> out(kBlockLanes);
  EXPECT_THROW(lane_distances(ap.data(), kBlockLanes - 1, kN, bp.data(), 1, {3, false}, ws, out.data()), Error);
  EXPECT_THROW(lane_distances(ap.data(), kWidth, 0, bp.data(), 1, {3, false}, ws, out.data()), Error);
}

TEST(Dtw, InvalidInput) {
  Workspace ws;
  const std::vector<float> e, a = {1, 2};
  EXPECT_THROW(distance(e, a, {3, false}, ws), Error);
  EXPECT_THROW(distance(a, a, {-1, false}, ws), Error);
  std::vector<Pair> pairs = {{a.data(), 0, a.data(), 2}};
  float out = 0;
  EXPECT_THROW(batch_distances(pairs, {3, false}, &out), Error);
}

}  // namespace
}  // namespace motiongen::dtw
