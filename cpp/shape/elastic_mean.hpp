#pragma once
/// \file elastic_mean.hpp
/// The elastic (Karcher / Frechet) mean and the elastic median of a set of curves in G^n under
/// the SRVT metric, with the multiple alignment of every curve to it (Srivastava & Klassen 2016,
/// ch. 8-9; fdasrsf's curve_karcher_mean), on the product group with the metric of
/// options.alignment.srvt.
///
/// Conventions (stated once; tested in tests/cpp/test_shape_mean.cpp):
///  - d(mu, c) = align::align_prepared(mu, c).distance = ||q_mu - R(c o phi)||_L2 with phi the
///    DP's warp (thesis 2.18 as its code reports d_S*). The DP minimises its own energy
///    (options.alignment.dp), so d is the distance at the DP's warp, not a minimum over all warps.
///  - Frechet function: F(mu) = (1/n) sum_i d(mu, c_i)^2 (Mean), F(mu) = (1/n) sum_i d(mu, c_i)
///    (Median).
///  - Resolution: every curve is resampled (3.1) to the set's common sample count, the finest
///    effective count of align::common_samples with the curves' `seconds`, before anything else.
///  - Start: the input minimising F (the medoid, which needs the n(n-1) alignments c_i -> c_j),
///    unless `initial` names one. The mean lives on that curve's grid.
///  - One iteration from mu_k, whose alignment (phi_i, q_i = R(c_i o phi_i) on mu_k's grid, by
///    the DP) is known: centre, mu_k o phibar^{-1} with phibar = (1/n) sum phi_i, so that the
///    warps phi_i o phibar^{-1} average to the identity (see Centring); average the centred q_i:
///    q = (1/n) sum q_i (Mean) or the Weiszfeld step sum w_i q_i / sum w_i, w_i = 1 / d_i, in
///    Vardi & Zhang's form where inputs coincide with mu_k (Median); inverse SRVT (3.10-3.14): the
///    candidate mu_{k+1}, to which every c_i is aligned afresh by the DP. Its own warps average to the
///    identity up to one iteration's change (reported as warp_deviation).
///  - Centring (the resolution policy of the mean): up to a common count of
///    alignment.multires.full_below + 1 samples (2,049: whole clips up to 68 s at 30 samples per
///    second), exactly, by moving the grid (s_k -> phibar(s_k)), which carries the alignment along
///    with every distance unchanged; the mean then lives on a non-uniform grid, aligned by the full
///    DP. Above that, where the full DP's O(N^2) tables and time are out of reach, on the uniform
///    grid t_k = k/N: mu_k sampled at phibar^{-1}(t_k) by (3.1) and each input c_i sampled (from its
///    own samples) at phi_i(phibar^{-1}(t_k)) -- the shape distance is reparameterisation invariant
///    (2.18), so this changes the curves only by the corner-cutting of (3.1) -- and the
///    multi-resolution DP aligns to it as in `distances`. The uniform grid gives up the moved grid's
///    placement of samples: on the shared whole Run, Walk and Jump clips it ended 1 to 6 % higher in F.
///  - Stopping: the candidate mu_{k+1} is evaluated (all inputs aligned to it). If F(mu_{k+1}) >=
///    F(mu_k) the candidate is discarded and the iteration stops (F stopped decreasing); if it
///    decreased by less than relative_tolerance * F(mu_k) it is kept and the iteration stops;
///    at max_iterations it stops unconverged. The result is the last kept curve, so F(result) <=
///    F(start) <= F(c_j) for every input c_j when started at the medoid.
///  - Start point: the curve is built from the exponential barycentre of the inputs' first
///    samples (start_point_mean.hpp); the shape (SRVT) is right-translation invariant, so the mean
///    of {c_i g} is mean{c_i} g.
#include <optional>
#include <vector>

#include "shape/multiple_alignment.hpp"

namespace lieshape::shape {

enum class Statistic { Mean, Median };

struct ElasticMeanOptions {
  align::AlignmentOptions alignment;
  Statistic statistic = Statistic::Mean;
  int max_iterations = 20;
  /// Stop when F decreases by less than this fraction of its value.
  double relative_tolerance = 1e-3;
  /// Centre the mean's parameterisation (mean warp = identity) in every iteration.
  bool centre = true;
  /// Index of the starting curve; unset: the medoid.
  std::optional<int> initial;
  /// The curves' durations for the resolution policy (align/resolution_policy.hpp), one per
  /// curve; empty: unknown (each curve counts its own samples).
  std::vector<double> seconds;
  /// Worker threads and cancellation of the alignments (parallel.progress is ignored: see below).
  ParallelOptions parallel;
  /// Called after each alignment with (iteration, done, total): iteration -1 is the medoid
  /// search (total n^2), iteration k >= 0 the alignment of the inputs to the k-th candidate.
  std::function<void(int iteration, std::size_t done, std::size_t total)> progress;
};

struct MeanIteration {
  /// F at the candidate of this iteration (iteration 0: the start curve).
  double frechet = 0.0;
  /// ||q_candidate - q_previous||_L2 (0 for iteration 0).
  double step = 0.0;
  /// max |phibar - id| of the warps aligning the inputs to the previous mean (what its centring
  /// removed).
  double warp_deviation = 0.0;
  /// False for a candidate discarded because F did not decrease.
  bool accepted = true;
};

struct ElasticMean {
  Statistic statistic;
  /// The mean (or median) curve, starting at `start` (on the grid the centring gives once an update
  /// was kept, see Centring; the start curve's grid otherwise).
  curve::DiscreteCurve curve;
  /// Its SRVT (options.alignment.srvt).
  srvt::Srvt q;
  lie::ProductElement start;
  /// The starting curve's index and F at every input (when started at the medoid; empty otherwise).
  int initial;
  std::vector<double> input_frechet;
  /// F(curve).
  double frechet;
  std::vector<MeanIteration> history;
  /// True if the iteration stopped by the criterion, false if it hit max_iterations.
  bool converged;
  /// Every input aligned to `curve` by the DP: phi_i, d_i, c_i o phi_i and its SRVT -- exactly
  /// what align::align_dp(curve, c_i, options.alignment) returns.
  MultipleAlignment alignment;
};

/// F(mu) = (1/n) sum d_i^2 (Mean) or (1/n) sum d_i (Median) for the distances of an alignment.
double frechet_function(const MultipleAlignment& a, Statistic statistic);

/// The elastic mean or median of >= 1 curves of one group. Throws InvalidArgument for an empty
/// set or bad options, DimensionMismatch for mixed groups, what the DP throws (sample counts too
/// different for the depth ...) and analysis::Cancelled.
ElasticMean elastic_mean(const std::vector<curve::DiscreteCurve>& curves, const ElasticMeanOptions& options = {});

}  // namespace lieshape::shape
