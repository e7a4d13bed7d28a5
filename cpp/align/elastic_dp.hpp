#pragma once
/// \file elastic_dp.hpp
/// Dynamic programming for the optimal warp between two piecewise-constant SRVTs
/// (thesis 3.3, Algorithm 2, after Bauer et al.).
///
/// Conventions (tested in tests/cpp/test_elastic_dp.cpp against a brute-force DP):
///  - Nodes (i, j), 0 <= i <= N1, 0 <= j <= N2, mean phi(s_i) = t_j (s: grid of q1, t: grid of q2).
///  - A step (k, l) -> (i, j) makes phi linear on [s_k, s_i] (3.24), slope phi' = (t_j-t_l)/(s_i-s_k)
///    (3.25). Its local energy is E^2 = int_{s_k}^{s_i} ||q1(s) - sqrt(phi') q2(phi(s))||^2 ds (3.26),
///    computed exactly from the Gram matrix <q1_a, q2_b>, prefix sums of ||q||^2 and the step's
///    cell crossings, in O(di + dj) scalar work independent of the dimension d.
///  - Energy SumOfNorms (the thesis's code): A_ij = min (A_kl + E + lambda Psi), (3.29).
///    Energy SquaredL2 (the direct discretisation of 2.18): A_ij = min (A_kl + E^2 + lambda Psi).
///  - Psi = sum_{k < m <= i} (phi(s_m) - s_m)^2, (3.28), in parameter units.
///  - thesis_quirks reproduces the thesis's code (../shared/reference/README.md):
///    (a) a unit diagonal step also counts the next segment,
///        E^2 = ds_k (||q1_k - c q2_l||^2 + ||q1_k' - c q2_l'||^2), k' = min(k+1, N1-1), l' likewise
///        (numpy broadcasting at the last row/column; only one term into (N1, N2)), c = sqrt(phi');
///    (b) Psi is evaluated with the warp in index units on parameter values,
///        sum_{m=k+1..i} (l + (s_m - k)(j - l)/(i - k) - s_m)^2.
///    With quirks, two different grids are first merged into a shared grid, as that code does.
#include <array>
#include <vector>

#include "align/dp_neighbourhood.hpp"
#include "align/dp_options.hpp"
#include "srvt/srvt.hpp"

namespace lieshape::align {

struct DpSolution {
  /// Path nodes from (0, 0) to (N1, N2) as (i, j) indices into the grids of the solution.
  std::vector<std::array<int, 2>> path;
  /// Grids the path indices refer to (the input grids, or the shared grid under thesis quirks).
  VectorXd grid1, grid2;
  /// Minimal accumulated energy A(N1, N2).
  double energy = 0.0;
};

/// Algorithm 2 plus backtracking: the exact DP over all nodes. Uniform grids -- and, without the
/// thesis's quirks and with lambda = 0, any grid of q1 with q2's uniform (the elastic mean's moved
/// grid) -- run the banded recursion of banded_dp.hpp with the full band (O(N1 N2) parents,
/// rolling rows of A and Gram); other grids an O(N1 N2) general recursion. Throws InvalidArgument / DimensionMismatch for bad
/// options, mismatched SRVTs, or sample counts too different for the depth (needs N2 <= depth*N1
/// and N1 <= depth*N2; align_dp's resolution policy never asks for such a pair), ResourceLimit
/// (before allocating) when the tables would exceed options.max_table_bytes.
DpSolution solve_dp(const srvt::Srvt& q1, const srvt::Srvt& q2, const DpOptions& options);

/// The checks solve_dp and solve_dp_multires share (options, groups, dimensions, finiteness,
/// the depth's length ratio). Returns the steps of the depth.
std::vector<DpStep> checked_dp_steps(const srvt::Srvt& q1, const srvt::Srvt& q2, const DpOptions& options);

/// True when `grid` is i / N within 1e-12.
bool is_uniform_grid(const VectorXd& grid);

/// phi at the non-decreasing values `at` (within [0, 1]) by linear interpolation through the path's
/// (grid1[i], grid2[j]) nodes.
VectorXd warp_from_path(const DpSolution& solution, const VectorXd& at);

}  // namespace lieshape::align
