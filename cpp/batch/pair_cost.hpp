#pragma once
/// \file pair_cost.hpp
/// The estimated work of one pair of a study, the one place that models it. Sharding
/// (pair_partition.hpp) balances shards and blocks by this estimate rather than by pair count,
/// since whole clips differ up to 40x in length and the DP's work grows with both lengths.
///
/// Model (units are arbitrary but must be additive), with M the pair's common sample count of
/// the resolution policy (align/resolution_policy.hpp: the finer of the two effective counts,
/// capped; callers pass each curve's effective count) and S = M - 1 segments:
///  - exact DP (`exact`, or S <= multires.exact_below, which multires_dp.hpp solves exactly): the
///    full S x S grid, S^2; the neighbourhood size (depth) is the same for every pair and drops out;
///  - one full-band single-precision search (S <= multires.full_below): S^2 / 2 (twice the SIMD
///    lanes of the exact DP's double);
///  - multi-resolution DP: the finest band, S (2 radius + 1), twice (the coarser levels sum to
///    less than the finest), plus the full-band single-precision search of its coarsest level
///    (C segments, C <= coarsest), C^2 / 2, and as much again for its corridor when slack > 0;
///  - log-signature: 1 per pair (a difference of two precomputed vectors).
/// Nothing else depends on the formula.
#include <cstdint>

#include "study/motion_study.hpp"

namespace lieshape::batch {

/// Estimated cost of the pair of curves with effective sample counts `samples_i` and `samples_j`
/// (>= 1 each; align::effective_samples).
std::uint64_t estimated_pair_cost(const study::StudyOptions& options, int samples_i, int samples_j);

}  // namespace lieshape::batch
