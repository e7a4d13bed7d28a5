#pragma once
/// \file dp_trace.hpp
/// The exact DP of elastic_dp.hpp on a small pair, recorded node by node for teaching: for every
/// node (i, j) its candidates (k, l) from the neighbourhood N(i, j) of (3.30), each with the local
/// energy of the step (3.26) and the total A(k, l) + E, the minimum (3.29) and the backtracked
/// path. The numbers are the recursion's own (banded_dp.hpp's DpObserver), not a second copy
/// of the formulas, so A(N1, N2) and the path equal solve_dp's bit for bit (tested).
#include <array>
#include <vector>

#include "align/elastic_dp.hpp"

namespace lieshape::align {

/// Pairs with more segments per curve are refused: the trace keeps every candidate, about
/// N1 N2 |N(i, j)| of them.
inline constexpr int kMaxTraceSegments = 64;

struct DpCandidate {
  int k = 0, l = 0;    ///< the predecessor node
  double edge = 0.0;   ///< local energy of (k, l) -> (i, j): E^2 (squared) or E (sum of norms), plus lambda Psi
  double total = 0.0;  ///< A(k, l) + edge; +inf when (k, l) cannot be reached
};

struct DpTraceNode {
  std::vector<DpCandidate> candidates;  ///< in the recursion's step order (dp_steps)
  int chosen = -1;   ///< index of the minimum (ties: the first, as the recursion); -1 without candidates
  double value = 0;  ///< A(i, j); +inf when unreachable
};

struct DpTrace {
  int n1 = 0, n2 = 0;
  /// Row-major (n1 + 1) x (n2 + 1); node (0, 0) has A = 0 and no candidates.
  std::vector<DpTraceNode> nodes;
  std::vector<std::array<int, 2>> path;  ///< (0, 0) ... (n1, n2), read back through `chosen`
  double energy = 0.0;                   ///< A(n1, n2)
  const DpTraceNode& at(int i, int j) const { return nodes[static_cast<size_t>(i) * (n2 + 1) + j]; }
};

/// Same checks as solve_dp; also InvalidArgument for more than kMaxTraceSegments segments, for
/// non-uniform grids, and for thesis quirks on different grids (solve_dp merges those grids).
DpTrace trace_dp(const srvt::Srvt& q1, const srvt::Srvt& q2, const DpOptions& options);

}  // namespace lieshape::align
