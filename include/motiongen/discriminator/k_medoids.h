// k-medoids clustering of template material (the template sets per style).
#pragma once

#include <vector>

namespace motiongen::discriminator {

// k-medoids on a symmetric n x n distance matrix (row-major): cluster index
// of every item (0..k-1, clusters numbered by their medoid's position) and
// the medoids. Deterministic: PAM's greedy BUILD (the overall medoid, then
// the item that lowers the total distance most), then alternating assignment
// and medoid update (not PAM's swap phase).
struct Clustering {
  std::vector<int> cluster;
  std::vector<int> medoids;
};
Clustering k_medoids(const std::vector<double>& dist, int n, int k, int max_iterations = 50);

}  // namespace motiongen::discriminator
