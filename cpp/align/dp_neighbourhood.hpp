#pragma once
/// \file dp_neighbourhood.hpp
/// The DP's predecessor set (thesis 3.30) and the cell-crossing pattern of each step.
///
/// Convention: a step (di, dj) leads from node (k, l) = (i - di, j - dj) to node (i, j), with
/// 1 <= di <= m, 1 <= dj <= m and gcd(di, dj) = 1. (3.30 as printed has j - m < l, which would
/// leave depth 1 without any step; the thesis's code uses j - m <= l, as we do.) Steps are listed
/// in the order the thesis's code visits predecessors -- k ascending, then l ascending, i.e. di
/// descending, then dj descending -- and ties keep the first, so results match it exactly.
#include <cstdint>
#include <vector>

namespace lieshape::align {

/// One cell (k + da, l + db) that the straight segment of a step crosses, and the length of the
/// crossing measured along the first curve's index axis (the lengths of a step sum to di).
struct CellCrossing {
  int da;
  int db;
  double length;
};

struct DpStep {
  int di;
  int dj;
  /// Crossed cells, in order along the segment (di + dj - 1 of them).
  std::vector<CellCrossing> cells;
};

/// All steps of depth `depth` (>= 1; throws InvalidArgument otherwise).
std::vector<DpStep> dp_steps(int depth);

/// Bytes that the steps of a depth take, here and in the recursion's per-cell tables
/// (banded_dp.cpp): ~0.6 depth^3 crossed cells of 72 bytes (depth 10: 0.1 MiB, 100: 42 MiB,
/// 200: 0.33 GiB, 300: 1.1 GiB).
double dp_step_bytes(int depth);

/// The least memory the step tables may take, whatever DpOptions::max_table_bytes says (its
/// default, 512 MiB: depths up to ~220).
inline constexpr double kMinStepTableBytes = 512.0 * 1024 * 1024;

/// dp_steps(depth), after checking dp_step_bytes(depth) against max(`max_table_bytes`,
/// kMinStepTableBytes): raising the table limit raises it for the steps too; lowering it (to bound
/// the n1 x n2 tables) leaves every depth that fits the default usable. Throws ResourceLimit
/// naming the depth, the bytes and the limit.
std::vector<DpStep> checked_steps_of_depth(int depth, double max_table_bytes);

/// The checks of checked_steps_of_depth without building the steps (front ends validate their
/// options with it before any work).
void check_step_memory(int depth, double max_table_bytes);

/// Number of steps of a depth (|N| in 3.30): the count of coprime pairs in [1, m]^2.
int dp_step_count(int depth);

}  // namespace lieshape::align
