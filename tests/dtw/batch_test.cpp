// Batch DTW and lane blocks (src/dtw/batch.cpp) against the single-pair DTW
// and hand-computed costs. Every test here has "Batch" in its name: the
// AVX2-path ctest entry (tests/CMakeLists.txt) runs them again with
// MOTIONGEN_DTW_AVX2=1.
#include <gtest/gtest.h>

#include <random>

#include "dtw/random_walk.h"
#include "motiongen/dtw/dtw.h"
#include "motiongen/mocap/error.h"

namespace motiongen::dtw {
namespace {

using test::random_walk;

// |a_i - b_j| summed along the best path, by hand: a = 0 1 2, b = 0 2.
//   cost  0 2     accumulated  0 2
//         1 1                  1 1
//         2 0                  3 1   -> 1
TEST(Batch, HandComputedPairs) {
  const std::vector<float> a = {0, 1, 2}, b = {0, 2}, c = {1, 2, 3}, d = {1, 2, 4};
  const std::vector<Pair> pairs = {
      {a.data(), 3, b.data(), 2}, {c.data(), 3, d.data(), 3}, {b.data(), 2, a.data(), 3}, {c.data(), 3, c.data(), 3}};
  std::vector<float> out(pairs.size(), -1);
  batch_distances(pairs, {3, false}, out.data());
  EXPECT_FLOAT_EQ(out[0], 1.0f);
  EXPECT_FLOAT_EQ(out[1], 1.0f);  // diagonal: 0 + 0 + 1
  EXPECT_FLOAT_EQ(out[2], 1.0f);  // DTW is symmetric
  EXPECT_FLOAT_EQ(out[3], 0.0f);
}

// Constant sequences k and k + 0.5: every cell costs 0.5, and the shortest
// path has max(n, m) cells. 40 pairs of five shapes (groups of 16 lanes and
// partial groups), written back in the input order.
TEST(Batch, ConstantSequencesCostHalfThePathLength) {
  std::vector<std::vector<float>> as, bs;
  std::vector<Pair> pairs;
  for (int k = 0; k < 40; ++k) {
    const int n = 5 + 7 * (k % 5), m = 5 + 3 * (k % 3);
    as.emplace_back(static_cast<std::size_t>(n), static_cast<float>(k));
    bs.emplace_back(static_cast<std::size_t>(m), static_cast<float>(k) + 0.5f);
  }
  for (std::size_t k = 0; k < as.size(); ++k)
    pairs.push_back({as[k].data(), static_cast<int>(as[k].size()), bs[k].data(), static_cast<int>(bs[k].size())});
  std::vector<float> out(pairs.size(), -1);
  batch_distances(pairs, {3, true}, out.data(), 2);
  for (std::size_t k = 0; k < pairs.size(); ++k)
    EXPECT_FLOAT_EQ(out[k], 0.5f * static_cast<float>(std::max(pairs[k].n, pairs[k].m))) << k;
}

TEST(Batch, ThreadCountDoesNotChangeResults) {
  std::mt19937 rng(9);
  std::vector<std::vector<float>> seqs;
  for (int k = 0; k < 50; ++k) seqs.push_back(random_walk(rng, 20 + k % 4));
  std::vector<Pair> pairs;
  for (std::size_t x = 0; x + 1 < seqs.size(); ++x)
    pairs.push_back(
        {seqs[x].data(), static_cast<int>(seqs[x].size()), seqs[x + 1].data(), static_cast<int>(seqs[x + 1].size())});
  std::vector<float> one(pairs.size()), all(pairs.size());
  batch_distances(pairs, {3, false}, one.data(), 1);
  batch_distances(pairs, {3, false}, all.data(), 0);  // <= 0: every core
  EXPECT_EQ(one, all);
  batch_distances({}, {3, false}, nullptr);  // nothing to do, nothing written
}

TEST(Batch, DistancesEqualSinglePairs) {
  std::mt19937 rng(5);
  std::vector<std::vector<float>> seqs;
  for (int k = 0; k < 60; ++k) seqs.push_back(random_walk(rng, k % 3 == 0 ? 40 : (k % 3 == 1 ? 40 : 25 + k % 7)));
  std::vector<Pair> pairs;
  for (std::size_t x = 0; x < seqs.size(); ++x)
    for (std::size_t y = 0; y < seqs.size(); y += 3)
      pairs.push_back(
          {seqs[x].data(), static_cast<int>(seqs[x].size()), seqs[y].data(), static_cast<int>(seqs[y].size())});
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
TEST(Batch, LaneBlocksEqualPairs) {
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
          const float want =
              distance(q[static_cast<std::size_t>(l)], r[static_cast<std::size_t>(k * 11 + l)], band, single);
          ASSERT_NEAR(got[static_cast<std::size_t>(k * kBlockLanes + l)], want, 1e-4 * (1 + want))
              << "block " << k << " lane " << l;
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
TEST(Batch, StridedLaneQueriesEqualPairs) {
  std::mt19937 rng(8);
  constexpr int kSeqs = 5, kWidth = kSeqs + kBlockLanes - 1, kN = 37, kM = 29;
  std::vector<std::vector<float>> q, r;
  for (int k = 0; k < kSeqs; ++k) q.push_back(random_walk(rng, kN));
  for (int k = 0; k < 6 * kBlockLanes; ++k) r.push_back(random_walk(rng, kM));
  std::vector<float> rows(static_cast<std::size_t>(kN) * kWidth);
  for (int t = 0; t < kN; ++t)
    for (int j = 0; j < kWidth; ++j)
      rows[static_cast<std::size_t>(t * kWidth + j)] =
          q[static_cast<std::size_t>(j % kSeqs)][static_cast<std::size_t>(t)];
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
          const float want = distance(q[static_cast<std::size_t>(seq)],
                                      r[static_cast<std::size_t>(k * kBlockLanes + l)], band, single);
          ASSERT_NEAR(got[static_cast<std::size_t>(k * kBlockLanes + l)], want, 1e-4 * (1 + want))
              << "block " << k << " lane " << l;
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

TEST(Batch, LaneBlockPackInterleavesAndRepeatsTheLastLane) {
  const std::vector<float> s0 = {1, 2, 3, 4}, s1 = {5, 6, 7, 8}, s2 = {9, 10, 11, 12};
  const float* seqs[3] = {s0.data(), s1.data(), s2.data()};
  LaneBlock block;
  block.pack(seqs, 3, 4);
  EXPECT_EQ(block.lanes, 3);
  EXPECT_EQ(block.length, 4);
  ASSERT_EQ(block.data.size(), 4u * kBlockLanes);
  EXPECT_FLOAT_EQ(block.data[0 * kBlockLanes + 0], 1.0f);
  EXPECT_FLOAT_EQ(block.data[2 * kBlockLanes + 1], 7.0f);
  EXPECT_FLOAT_EQ(block.data[3 * kBlockLanes + 2], 12.0f);
  for (int l = 3; l < kBlockLanes; ++l)
    EXPECT_FLOAT_EQ(block.data[static_cast<std::size_t>(1 * kBlockLanes + l)], 10.0f) << l;
  // Packing again reuses the block for a new shape.
  block.pack(seqs, 1, 2);
  EXPECT_EQ(block.lanes, 1);
  EXPECT_EQ(block.length, 2);
  ASSERT_EQ(block.data.size(), 2u * kBlockLanes);
  EXPECT_FLOAT_EQ(block.data[1 * kBlockLanes + 15], 2.0f);
  const float* none[1] = {nullptr};
  EXPECT_THROW(block.pack(none, 1, 2), Error);
  EXPECT_THROW(block.pack(seqs, 1, 0), Error);
}

TEST(Batch, LaneWorkspaceCachesTheBandWindowsOfEachShape) {
  LaneWorkspace ws;
  std::vector<int> lo, hi;
  band_windows(30, 20, {3, false}, lo, hi);
  const LaneWorkspace::Windows& w = ws.windows_for(30, 20, {3, false});
  EXPECT_EQ(w.lo, lo);
  EXPECT_EQ(w.hi, hi);
  EXPECT_EQ(&ws.windows_for(30, 20, {3, false}), &w);  // found again, not recomputed
  EXPECT_NE(&ws.windows_for(30, 20, {2, false}), &w);  // another band is another shape
  EXPECT_NE(&ws.windows_for(30, 20, {3, true}), &w);
  EXPECT_EQ(ws.windows.size(), 3u);
  for (int n = 1; n <= 40; ++n) ws.windows_for(n, 7, {1, false});
  EXPECT_EQ(ws.windows.size(), LaneWorkspace::kCachedShapes);
  const LaneWorkspace::Windows& last = ws.windows_for(40, 7, {1, false});
  band_windows(40, 7, {1, false}, lo, hi);
  EXPECT_EQ(last.lo, lo);
  EXPECT_EQ(last.hi, hi);
}

TEST(Batch, InvalidInput) {
  const std::vector<float> a = {1, 2};
  float out = 0;
  EXPECT_THROW(batch_distances({{a.data(), 0, a.data(), 2}}, {3, false}, &out), Error);
  EXPECT_THROW(batch_distances({{a.data(), 2, nullptr, 2}}, {3, false}, &out), Error);
  EXPECT_THROW(batch_distances({{a.data(), 2, a.data(), 2}}, {-1, false}, &out), Error);
  LaneBlock empty, block;
  const float* seqs[1] = {a.data()};
  block.pack(seqs, 1, 2);
  const LaneBlock* refs[1] = {&block};
  LaneWorkspace ws;
  std::vector<float> lanes(kBlockLanes);
  EXPECT_THROW(lane_distances(empty, refs, 1, {3, false}, ws, lanes.data()), Error);
  EXPECT_THROW(lane_distances(block, refs, 1, {-1, false}, ws, lanes.data()), Error);
  EXPECT_THROW(lane_distances(block, refs, -1, {3, false}, ws, lanes.data()), Error);
  const LaneBlock* empty_ref[1] = {&empty};
  EXPECT_THROW(lane_distances(block, empty_ref, 1, {3, false}, ws, lanes.data()), Error);
  lane_distances(block, refs, 1, {3, false}, ws, lanes.data());
  EXPECT_FLOAT_EQ(lanes[0], 0.0f);
}

}  // namespace
}  // namespace motiongen::dtw
