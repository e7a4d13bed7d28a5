#pragma once
/// \file dp_corridor.hpp
/// The near-optimal corridor of the DP (3.29) in a band: every node through which some path has
/// energy within a relative `slack` of the band's optimum. The multi-resolution DP passes it from
/// one level to the next (multires_dp.hpp, step 3), so that a finer level still sees a second
/// basin that its coarser level found almost as good (a near tie) instead of the coarse optimum's
/// alone.
///
/// Through-energy of node (i, j): T(i, j) = A(i, j) + B(i, j), with A the recursion (3.29) from
/// (0, 0) and B the same recursion run on both SRVTs reversed (rows n1 - 1 .. 0 and n2 - 1 .. 0),
/// read at node (n1 - i, n2 - j): the least energy from (i, j) to (n1, n2). The local energies
/// (3.26) of a step and of its reversal are equal (the segment's integrand, mirrored), so with
/// lambda = 0 and without the thesis's quirks T(i, j) is the least energy of a path through
/// (i, j), and T = A(n1, n2) on the optimal path. With a regulariser or the quirks B only
/// approximates the cost to go; the corridor then only guides the band (the result of the DP
/// that uses it is still a path of the DP, with its own energy).
///
/// Conventions: the corridor of row i is the column range [jmin[i], jmax[i]] of its nodes with
/// T(i, j) <= (1 + slack) A(n1, n2) (the hull of those nodes; empty rows have jmin > jmax).
#include <optional>
#include <string>
#include <vector>

#include "align/banded_dp.hpp"

namespace lieshape::align {

struct DpCorridor {
  std::vector<int> jmin, jmax;  ///< per row i = 0..n1; jmin[i] > jmax[i] when no node qualifies
};

/// Bytes near_optimal_corridor allocates beside `forward`'s tables (the reversed solve's tables and
/// the reversed SRVTs), for d-dimensional SRVTs.
double corridor_bytes(const DpBand& band, int n2, const DpOptions& options, long dimension, DpPrecision precision);

/// The corridor of `band` (whose optimum `forward` has just solved: its node_energies() are A).
/// Returns nothing when corridor_bytes and `forward`'s tables together exceed
/// options.max_table_bytes, or when
/// `forward` kept rolling rows only (the caller then uses its path alone); throws as solve_banded
/// otherwise. `slack` >= 0.
std::optional<DpCorridor> near_optimal_corridor(const RowMatrix& q1, const RowMatrix& q2, const DpOptions& options,
                                                const std::vector<DpStep>& steps, const DpBand& band,
                                                const BandedResolver& forward, double slack,
                                                const std::string& what, DpPrecision precision);

}  // namespace lieshape::align
