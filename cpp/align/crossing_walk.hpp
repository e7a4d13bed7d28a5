#pragma once
/// \file crossing_walk.hpp
/// The walk along one DP step's straight segment through the cells it crosses: the cell
/// crossings behind the cross term of the local energy (3.26), on any pair of grids.
///
/// Convention: the step (k, l) -> (k + di, l + dj) is a segment in the first curve's parameter;
/// next_a(a) is where the segment leaves the first curve's cell a (a = 0..di-1 from k; a = di-1
/// gives the segment's end), next_b(b) where it leaves the second curve's cell b (b = 0..dj-1 from
/// l, b = dj-1 again the end). Each crossed cell (k + da, l + db) is reported once, in order, with
/// the length of its crossing in those parameter units. Where both boundaries coincide the walk
/// steps over both (on index grids, gcd(di, dj) = 1 means that happens only at the end).

#include <algorithm>

namespace lieshape::align {

template <class NextA, class NextB, class Cell>
inline void walk_crossings(int di, int dj, double start, const NextA& next_a, const NextB& next_b, const Cell& cell) {
  int a = 0, b = 0;
  double pos = start;
  while (a < di && b < dj) {
    const double na = next_a(a), nb = next_b(b);
    const double next = std::min(na, nb);
    cell(a, b, next - pos);
    pos = next;
    if (na <= next) ++a;
    if (nb <= next) ++b;
  }
}

}  // namespace lieshape::align
