#include "motiongen/discriminator/k_medoids.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "motiongen/mocap/error.h"

namespace motiongen::discriminator {

Clustering k_medoids(const std::vector<double>& dist, int n, int k, int max_iterations) {
  if (n < 1 || k < 1) throw Error("k-medoids needs at least one item and one cluster");
  if (dist.size() != static_cast<std::size_t>(n) * static_cast<std::size_t>(n))
    throw Error("k-medoids: distance matrix size");
  k = std::min(k, n);
  auto distance = [&](int i, int j) {
    return dist[static_cast<std::size_t>(i) * static_cast<std::size_t>(n) + static_cast<std::size_t>(j)];
  };
  // BUILD (PAM): the overall medoid, then greedily the item that lowers the
  // total distance to the nearest medoid most.
  std::vector<double> nearest(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  std::vector<int> medoids;
  std::vector<char> is_medoid(static_cast<std::size_t>(n), 0);
  for (int m = 0; m < k; ++m) {
    int pick = -1;
    double best_gain = -1;
    for (int c = 0; c < n; ++c) {
      if (is_medoid[static_cast<std::size_t>(c)]) continue;
      double gain = 0;
      for (int i = 0; i < n; ++i) {
        const double cur = nearest[static_cast<std::size_t>(i)];
        const double dc = distance(i, c);
        gain += std::isinf(cur) ? -dc : std::max(0.0, cur - dc);
      }
      if (pick < 0 || gain > best_gain) {
        pick = c;
        best_gain = gain;
      }
    }
    medoids.push_back(pick);
    is_medoid[static_cast<std::size_t>(pick)] = 1;
    for (int i = 0; i < n; ++i)
      nearest[static_cast<std::size_t>(i)] = std::min(nearest[static_cast<std::size_t>(i)], distance(i, pick));
  }
  Clustering out;
  out.cluster.assign(static_cast<std::size_t>(n), 0);
  // Every item to its nearest medoid (sorted, so clusters are numbered by
  // their medoid's position); a medoid always keeps its own cluster.
  auto assign = [&] {
    std::sort(medoids.begin(), medoids.end());
    for (int i = 0; i < n; ++i) {
      int best = 0;
      for (int g = 1; g < k; ++g)
        if (distance(i, medoids[static_cast<std::size_t>(g)]) < distance(i, medoids[static_cast<std::size_t>(best)]))
          best = g;
      out.cluster[static_cast<std::size_t>(i)] = best;
    }
    for (int g = 0; g < k; ++g) out.cluster[static_cast<std::size_t>(medoids[static_cast<std::size_t>(g)])] = g;
  };
  for (int iter = 0; iter < max_iterations; ++iter) {
    assign();
    bool changed = false;
    for (int g = 0; g < k; ++g) {
      int best = medoids[static_cast<std::size_t>(g)];
      // Start from the current medoid, so a tie keeps it (no drift, no extra rounds).
      double best_sum = 0;
      for (int i = 0; i < n; ++i)
        if (out.cluster[static_cast<std::size_t>(i)] == g) best_sum += distance(best, i);
      for (int c = 0; c < n; ++c) {
        if (out.cluster[static_cast<std::size_t>(c)] != g) continue;
        double sum = 0;
        for (int i = 0; i < n; ++i)
          if (out.cluster[static_cast<std::size_t>(i)] == g) sum += distance(c, i);
        if (sum < best_sum - 1e-12) {
          best_sum = sum;
          best = c;
        }
      }
      if (best != medoids[static_cast<std::size_t>(g)]) {
        medoids[static_cast<std::size_t>(g)] = best;
        changed = true;
      }
    }
    if (!changed) break;
  }
  assign();  // to the final medoids
  out.medoids = medoids;
  return out;
}

}  // namespace motiongen::discriminator
