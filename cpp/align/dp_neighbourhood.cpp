#include "align/dp_neighbourhood.hpp"

#include <algorithm>
#include <numeric>
#include <string>

#include "align/crossing_walk.hpp"
#include "core/error.hpp"
#include "core/user_text.hpp"

namespace lieshape::align {

namespace {
// Crossing of the segment (0,0) -> (di,dj) in index space through unit cells. The segment meets
// the vertical lines a = 1..di-1 and the horizontal lines b = 1..dj-1 (mapped to a = b*di/dj);
// gcd(di, dj) = 1 means it never passes through an interior lattice point.
std::vector<CellCrossing> crossings(int di, int dj) {
  std::vector<CellCrossing> cells;
  walk_crossings(
      di, dj, 0.0, [](int a) { return a + 1.0; }, [&](int b) { return static_cast<double>(b + 1) * di / dj; },
      [&](int a, int b, double length) { cells.push_back({a, b, length}); });
  return cells;
}

void check_depth(int depth) {
  if (depth < 1) throw InvalidArgument("DP depth must be >= 1, got " + std::to_string(depth));
  if (depth > 1000) throw InvalidArgument("DP depth " + std::to_string(depth) + " is absurd (max 1000)");
}
}  // namespace

std::vector<DpStep> dp_steps(int depth) {
  check_depth(depth);
  std::vector<DpStep> steps;
  for (int di = depth; di >= 1; --di)
    for (int dj = depth; dj >= 1; --dj)
      if (std::gcd(di, dj) == 1) steps.push_back({di, dj, crossings(di, dj)});
  return steps;
}

double dp_step_bytes(int depth) {
  check_depth(depth);
  double cells = 0.0, steps = 0.0;
  for (int di = 1; di <= depth; ++di)
    for (int dj = 1; dj <= depth; ++dj)
      if (std::gcd(di, dj) == 1) {
        cells += di + dj - 1;
        steps += 1.0;
      }
  // Per crossed cell: a CellCrossing here and its row, column and length in each recursion
  // object, with the vectors' spare capacity: 72 bytes (measured: peak RSS grew by 68 bytes per
  // cell between depths 100 and 300, `distances` on two 160-frame clips). Per step: a DpStep,
  // its energy arguments and constants.
  return cells * 72.0 + steps * 128.0;
}

std::vector<DpStep> checked_steps_of_depth(int depth, double max_table_bytes) {
  check_step_memory(depth, max_table_bytes);
  return dp_steps(depth);
}

void check_step_memory(int depth, double max_table_bytes) {
  const double max_bytes = std::max(max_table_bytes, kMinStepTableBytes);
  const double bytes = dp_step_bytes(depth);
  if (bytes > max_bytes)
    throw ResourceLimit("DP depth " + std::to_string(depth) + " needs " + format_bytes(bytes) +
                        " for its steps alone, above the limit of " + format_bytes(max_bytes) +
                        " (the step tables grow as depth^3); use a smaller depth (the thesis uses 10)");
}

int dp_step_count(int depth) {
  if (depth < 1) throw InvalidArgument("DP depth must be >= 1, got " + std::to_string(depth));
  int count = 0;
  for (int di = 1; di <= depth; ++di)
    for (int dj = 1; dj <= depth; ++dj) count += std::gcd(di, dj) == 1;
  return count;
}

}  // namespace lieshape::align
