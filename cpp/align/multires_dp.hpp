#pragma once
/// \file multires_dp.hpp
/// Multi-resolution banded DP: the optimal warp of elastic_dp.hpp in O(N w) time and memory
/// instead of O(N1 N2), after FastDTW (Salvador & Chan 2007: coarsen, solve, project the path,
/// refine inside a band of radius r) with a band that widens where the path hugs its edge.
///
/// Method (uniform grids; other grids fall back to the exact solve_dp):
///  1. Pyramid: level 0 is (q1, q2); level L+1 halves the segment counts (ceil(n / 2)) by the L2
///     projection of the piecewise-constant SRVTs onto the coarser uniform grid (cell averages).
///     Coarsening stops once both counts are <= `coarsest`.
///  2. The coarsest level is searched over its full band (in `precision`). Its near-optimal
///     corridor (dp_corridor.hpp: the nodes through which some path is within `slack` of its
///     optimum, from one more solve on the reversed curves) goes to the next level with the path,
///     so that a near tie between two basins is decided at the finer level, not by the coarse one.
///  3. Each finer level: the coarser path (and, below the coarsest, its corridor), scaled to the
///     finer index space, is widened by `radius` columns on either side of every row (the band),
///     made monotone, and the recursion (3.29) runs inside it (banded_dp.hpp).
///  4. Band widening: if a node of the banded optimum lies within `margin` columns of a band
///     edge that is not the grid's own boundary (the band constrained the path there), the
///     radius of the rows around it is doubled and the level is solved again, up to
///     `max_widenings` times. A re-solve recomputes only the rows from the first row whose band
///     changed (BandedResolver); the result is that of a full solve on the widened band.
///  4b. Convergence: the level is then solved again with every row's radius doubled while that
///     lowers its optimum by more than `converged` (relative), up to `max_doublings` times and
///     within the table limit. Widening (4) sees a path pressed against the band; this sees a
///     better path the band did not reach (a random walk's optimum wanders off the coarse one).
///  5. The levels above search in `precision` (single by default: twice the SIMD lanes, half
///     the memory). The energy reported is double: the recursion is solved once more in double
///     inside a band of `polish_radius` columns around the nodes of the finest level's path, so
///     the result is the double-precision optimum over a band that holds that path.
///  Pairs with both counts <= `exact_below` are solved by the exact DP (the 130-frame windows
///  of the thesis's study are, so their results are unchanged); pairs with both counts <=
///  `full_below` skip steps 1-4: one full-band search in `precision`, then step 5. So do longer
///  pairs of a rough curve (`rough_below`: one that loses much of its SRVT energy to the first
///  halving, whose coarse levels misrepresent it) where their full band fits the table limit.
///
/// Error behaviour (stated, and tested against the exact DP in tests/cpp/test_multires_dp.cpp):
///  - The result is a path of the same DP (same steps, energy, regulariser), so its energy is an
///    upper bound of the exact optimum A*(N1, N2): E_multires >= E_exact, with equality whenever
///    the exact optimal path lies inside the final band (up to the single-precision search: the
///    path found is then optimal within about 1.2e-7 (path steps) of E, banded_dp.hpp, and step 5
///    recovers the double optimum near it). No a-priori bound holds in general (as for FastDTW):
///    a better path far outside the projected coarse path is not seen. The band widening removes
///    the common failure, a fine path pressed against the band edge.
///  - Measured (bench/multires_accuracy.cpp, docs/benchmarks.md), default preset, relative
///    difference of the aligned distance to the exact DP's:
///    - the 595 pairs of the 35 shared whole CMU clips (at most 1,357 samples at 30 samples per
///      second, so one full-band search each): median 2.5e-10, p90 4.5e-10, max 2.9e-3;
///    - the same at 120 samples per second (pairs up to 5,424 samples; 134 run coarse to fine):
///      median 0, p90 1.6e-5, max 5.8e-3 (the objective p90 4.3e-8, max 2.5e-4), for 1.5x the CPU
///      of the search without step 4b (p90 9.2e-5; no clip is rough at 120 samples per second);
///    - recordings over 68 s (clips of one subject joined, 2,295 to 2,828 samples, against the
///      others), with the corridor: p90 1.2e-6 (tuning) / 2.0e-5 (held out), max 1.8e-4 /
///      1.5e-3, the DP objective within 5.5e-6 of the optimum (without it, slack 0: max 2.3e-2 /
///      2.0e-2, near ties: a clip against a recording that contains it, where the coarse level
///      picked the other basin).
///    - random curves (2 to 20,000 samples, 11 families: smooth, random walks, piecewise
///      constant with jumps, still stretches, near-antipodal steps, warped copies, length ratios
///      up to 1:6,667; SO(3)^1, SO(3)^5, SE(3)^2; 312 pairs made by an adversarial tester, not
///      used to choose the parameters): pairs of at least 2,050 samples median 1.0e-7, p90
///      2.0e-6, max 9.3e-5 (the objective within 3.8e-5); before steps 4b and rough_below the
///      walks and jumps gave p90 3.4e-3, max 3.1e-2 (2026-12-24, docs/benchmarks.md).
///    The differences above 1e-3 are near ties: paths whose objectives agree closely while their
///    distances d_S* (not the DP's objective) differ. (With the sum-of-norms energy the distance
///    can differ by up to 7e-2 while the objective is within 3e-3: that energy's optimum is
///    flatter still.)
///  - Cost: levels sum to < 2x the finest; the finest costs about N (2 radius + slope) |steps|
///    depth operations; memory is dp_table_bytes(..., all_rows, precision) of the band (uint16
///    parent + float A per node; rolling rows of A where that exceeds the limit, BandedResolver).
///    The corridor costs a second full-band solve of the coarsest level and a wider band at the
///    level below it, at most that level's full band (4 coarsest^2 nodes), whatever N; the levels
///    below stay O(N w). Measured: 2.0x the CPU on the recordings over 68 s, 1.5x at 120 samples
///    per second on the shared clips; none at the default rate on clips up to 68 s (one level).
#include "align/banded_dp.hpp"
#include "align/elastic_dp.hpp"

namespace lieshape::align {

struct MultiresOptions {
  /// Band half-width in columns around the projected path (>= 1).
  int radius = 16;
  /// Coarsening stops when both segment counts are at most this (>= 2); that level is searched
  /// over its full band. 2048 (2026-12-23), the full-band budget of `full_below`: a pair too long
  /// for one full-band search is halved only until it fits one. Chosen among 256 (before), 512,
  /// 1024 and 2048 on whole recordings over 68 s at 30 samples per second (subjects 13 and 14,
  /// their clips joined, against the 35 shared clips), then measured on held-out ones (subjects
  /// 16 and 35): maximum relative difference 1.01e-1 -> 2.3e-2 on the tuning pairs, 2.9e-2 ->
  /// 2.0e-2 held out (p90 9.0e-3 -> 4.1e-3), for 1.6x the CPU of those pairs, a fifth of the
  /// exact DP's (docs/benchmarks.md, "Recordings over 68 s").
  int coarsest = 2048;
  /// Pairs whose segment counts are both at most this are solved exactly.
  int exact_below = 256;
  /// Pairs above exact_below whose segment counts are both at most this are searched over the
  /// full band (one level, no coarsening) in `precision`, then polished in double (step 5): the
  /// exact optimum up to the single-precision search. 2048 (2026-12-22, with the default preset's
  /// 30 samples per second: every whole clip up to 68 s, all 35 shared ones): coarse-to-fine was
  /// where the errors were, and the full band's error bound does not depend on band parameters
  /// chosen on data. Over the 595 whole-clip pairs (docs/benchmarks.md) 1.8x the CPU of 512 at
  /// 30 samples per second (W4 2.5 -> 4.1 s), maximum relative difference 2.5e-2 -> 2.9e-3; at
  /// 120, 1.4x the CPU, 1.03e-2 -> 6.6e-3.
  int full_below = 2048;
  /// A path node closer than this to a band edge (not the grid boundary) triggers widening.
  int margin = 4;
  /// Widening rounds per level (each doubles the radius around the touching nodes).
  int max_widenings = 4;
  /// Arithmetic of the levels' path search (DpPrecision); the reported energy is always double.
  DpPrecision precision = DpPrecision::Single;
  /// The coarsest level passes to the next, besides its path, the nodes within this relative
  /// slack of its optimum (dp_corridor.hpp, step 2), so that a near tie of two basins is decided
  /// at the finer level (in [0, 1]; 0 = the path alone, as before 2026-12-24). 3e-3 (2026-12-24),
  /// chosen among 0, 1e-3, 3e-3, 1e-2 and 3e-2 on the same tuning recordings as `coarsest`, the
  /// smallest tuning maximum (3e-3 and above tie; the cheapest of those), then measured held out:
  /// maximum relative difference 2.3e-2 -> 1.8e-4 tuning, 2.0e-2 -> 1.5e-3 held out, for 2.0x
  /// the CPU of those pairs (docs/benchmarks.md, "Recordings over 68 s: a corridor").
  double slack = 3e-3;
  /// A pair longer than full_below is still searched over its full band (where its tables fit the
  /// limit) when one curve keeps less than this fraction of its SRVT's energy (L2^2) through the
  /// first halving of the pyramid: 1 - O(h^2) for an SRVT smooth at the scale of two samples, 1/2
  /// for white noise (a random walk, jumps between still stretches), whose coarse optimum does
  /// not locate the fine one. 0.75, the midpoint, not tuned on data; whole CMU clips at 120
  /// samples per second keep 0.86 to 0.99 and so still run coarse to fine.
  double rough_below = 0.75;
  /// Convergence rounds per level (step 4b): the radius is doubled everywhere and the level
  /// solved again while that lowers its optimum by more than `converged` (relative), at most this
  /// many times, within the table limit (0 = off).
  int max_doublings = 6;
  double converged = 1e-6;
  /// Columns on either side of the found path's nodes in the final double-precision solve (>= 0;
  /// 0 = the path's own nodes, so the result is at most the path's double energy).
  int polish_radius = 1;

  /// Throws InvalidArgument naming the field when out of range.
  void validate() const;
};

/// The multi-resolution DP described above. Same inputs, checks, limits and result layout as
/// solve_dp (the grids of the result are the input grids).
DpSolution solve_dp_multires(const srvt::Srvt& q1, const srvt::Srvt& q2, const DpOptions& options,
                             const MultiresOptions& multires = {});

/// Statistics of the last solve_dp_multires call on this thread (for benchmarks and tests).
struct MultiresStats {
  int levels = 0;          ///< pyramid levels used (1 = solved exactly)
  int widenings = 0;       ///< band-widening re-solves over all levels
  double retained = 1.0;          ///< the smaller retained_energy of the two curves (rough_below; pairs above full_below)
  bool rough_full_band = false;  ///< searched over the full band for its roughness (rough_below)
  int doublings = 0;       ///< convergence re-solves (step 4b) over all levels
  int corridors = 0;       ///< 1 when the coarsest level passed a near-optimal corridor on (MultiresOptions::slack)
  double finest_nodes = 0; ///< band nodes at level 0
  double peak_table_bytes = 0;
};
const MultiresStats& last_multires_stats();

/// The options as one token ("radius=16,coarsest=2048,..."): part of a batch job's identity
/// (cli/distances_job.cpp), so that results of other approximation parameters are not mixed in.
std::string identity(const MultiresOptions& mr);

}  // namespace lieshape::align
