#pragma once
/// \file kmedoids.hpp
/// k-medoids clustering of a distance matrix (5.2, 5.3.2): FasterPAM (Schubert & Rousseeuw 2021,
/// the seed's ref. [68]) and, as an oracle for small n, exhaustive PAM.
///
/// Loss: TD = sum_o min_m d(o, m). Labels are the index (0..k-1) of a point's medoid in
/// `medoids`; a point is assigned to its nearest medoid, the first one in `medoids` on ties.
///
/// FasterPAM (their Algorithm "FasterPAM"): keep for every point its nearest and second-nearest
/// medoid and the removal losses Delta_m = sum_{o: nearest(o) = m} (d_second(o) - d_nearest(o));
/// visit the non-medoids x_c in index order, cyclically; for each, compute in O(n) the best
/// change Delta TD(m, x_c) over all medoids m and perform the swap at once if it is negative
/// ("eager" swapping); stop when a full cycle since the last swap brings no improvement or after
/// `max_iterations` passes. The result is deterministic given the options (its own RNG use is
/// mt19937_64 with a partial Fisher-Yates shuffle written here, identical on every platform).
#include <cstdint>
#include <vector>

#include "core/types.hpp"

namespace lieshape::analysis {

enum class KMedoidsInit {
  /// PAM's BUILD: the point of least total distance, then greedily the point that lowers TD most.
  Build,
  /// k distinct points drawn with `seed`.
  Random,
};

struct KMedoidsOptions {
  int k = 5;
  KMedoidsInit init = KMedoidsInit::Build;
  std::uint64_t seed = 0;
  int max_iterations = 100;
};

struct KMedoidsResult {
  /// Medoid point indices.
  std::vector<int> medoids;
  /// Per point: index into `medoids`.
  std::vector<int> labels;
  /// Total deviation TD = sum of each point's distance to its medoid.
  double loss = 0.0;
  /// Swaps performed and passes over the data (0 for exhaustive PAM).
  int swaps = 0;
  int iterations = 0;
};

/// Throws InvalidArgument for a matrix validate_distance_matrix rejects, k < 1, k > n, or
/// max_iterations < 0.
KMedoidsResult fasterpam(const RowMatrix& D, const KMedoidsOptions& options);

/// PAM's BUILD initialisation alone (medoids in the order chosen).
std::vector<int> pam_build(const RowMatrix& D, int k);

/// The globally optimal medoid set by enumerating all C(n, k) subsets: the first in lexicographic
/// order on ties, a loss within kTieTolerance (relative) of the best being a tie (sums of the same
/// distances in another order differ in their last bits). Throws ResourceLimit when C(n, k)
/// exceeds `max_subsets`.
inline constexpr double kTieTolerance = 1e-12;
KMedoidsResult exhaustive_pam(const RowMatrix& D, int k, std::uint64_t max_subsets = 20'000'000);

/// Assignment of every point to its nearest medoid and the resulting loss.
KMedoidsResult assign_to_medoids(const RowMatrix& D, const std::vector<int>& medoids);

}  // namespace lieshape::analysis
