#pragma once
/// \file subsequence_search.hpp
/// Subsequence search: where does a query curve occur inside a long recording? Open-begin /
/// open-end elastic alignment of the whole query against a window [start, end) of the recording.
///
/// Definitions (tested in tests/cpp/test_subsequence_search.cpp):
///  - A window [start, end) (zero-based, end-exclusive samples of the recording, end - start >= 2)
///    is compared as its own clip: `cut_window` rescales its grid to [0, 1]; with `unit_length`
///    both the query and the cut window are rescaled to unit SRVT length (srvt/unit_length.hpp).
///  - The reported `distance` of a window IS the pairwise shape distance
///    align_prepared(query', window', alignment).distance (dp_alignment.hpp) of the curves at
///    their own samples -- the same number `lieshape distances` would give for the two clips
///    when the resolution policy keeps their samples (search_resolution.hpp applies the policy to
///    clips of known duration) -- and `phi` is that alignment's warp.
///  - Which windows: an open-begin/open-end DP (thesis 3.29 with A(0, l) = 0 for every l and the
///    minimum taken over the last row) over the recording's SRVT in its own parameter, always with
///    the squared-L2 energy (lambda 0, no quirks): the sum-of-norms energy counts edges, so with a
///    free end it prefers windows reachable in a few long steps (measured: windows of query/depth
///    frames on the CMU jumps); the preset's energy enters only the final distance. The SRVT
///    of a window on [0, 1] is sqrt(L) q(start + L u) (L: the window's share of the recording's
///    parameter), and the local energy (3.26) is invariant under that rescaling, so the open DP's
///    energy of a path equals the pairwise squared-L2 DP energy of the cut window with that path.
///    Without unit length the open DP therefore finds the window of minimal pairwise DP energy
///    exactly (brute-force test). With unit length the window's own scale 1/||q_window|| is not
///    known in advance, but the path term int |q2|^2 dt of a window does not depend on the path,
///    so the unit-length energy is |q1|^2 + 1 - 2 C / sqrt(L) (C: the best path's cross term,
///    L = ||q_window||^2) and an open DP with the recording scaled by alpha yields C of each end's
///    best window. A ladder of alpha (factor 2, up to 12 rungs) covering every window's own scale
///    finds candidates; each is then refined Dinkelbach-style (alpha = C / L, open DP around the
///    window, repeat; the score never gets worse) until it stops moving (at most `refinements`
///    passes).
///  - Candidates are taken in order of score, never overlapping an accepted window; the
///    best `top + extra_candidates` are refined and evaluated and the `top` of smallest distance
///    are returned, best first.
///  - Threads (`threads`, core/parallel_for.hpp): the ladder's rungs run in parallel, and so do the
///    refinements of the next candidates that no window taken so far excludes (speculatively: one
///    that a refined window then overlaps is dropped as the serial loop drops it). Each DP is
///    computed as the serial search computes it and the results are combined in the serial order,
///    so the windows, scores and distances do not depend on the thread count (tested).
///  - Memory is O(depth * recording samples) plus the query: the DP keeps depth + 1 rows of its
///    table and depth rows of the query-recording Gram matrix, and carries each node's window
///    start instead of back pointers. Time is O(query segments * recording segments * sum over
///    the depth's steps of (di + dj)).
///  - Views (`compared_as`, `searched_as`): a preset that removes each clip's heading at its first
///    frame compares the query with each window so (compared_as), and the open DP, which cannot
///    know where a window starts, sees both curves with every increment in the root's heading
///    frame of its own sample (searched_as = mocap::heading_frame_curve), so a copy facing
///    elsewhere scores as one facing the same way. With views, `distance` stays the pairwise
///    distance of the viewed query and window; the brute-force exactness above holds for the
///    searched_as curves (whose windows need not compare as the compared_as ones do).
/// Both curves must be on uniform grids (every motion curve is) and in the same group.
#include <functional>
#include <string>
#include <vector>

#include "align/dp_alignment.hpp"
#include "curve/discrete_curve.hpp"

namespace lieshape::align {

/// A view of a curve, e.g. the curve with its heading removed (mocap/heading.hpp).
using CurveView = std::function<curve::DiscreteCurve(const curve::DiscreteCurve&)>;

/// Told what a search has done so far, e.g. "open DP 5 of 12" (may be called from any of the
/// search's threads, one call at a time).
using SearchProgress = std::function<void(const std::string&)>;

struct SubsequenceOptions {
  /// The pairwise comparison (SRVT, DP depth and energy) of query and window.
  AlignmentOptions alignment;
  /// Compare unit-SRVT-length clips (the `default` motion-study preset does).
  bool unit_length = false;
  /// Number of non-overlapping windows to return (>= 1).
  int top = 1;
  /// Further candidates evaluated beyond `top`, of which the best `top` are kept.
  int extra_candidates = 2;
  /// Maximal refinement passes per candidate under unit_length.
  int refinements = 4;
  /// Applied to the query and to each cut window before their pairwise comparison, as `distances`
  /// treats each clip (before unit_length). Empty: the curves as they are.
  CurveView compared_as;
  /// Applied to the query and to the recording before the open DP looks for windows. It must
  /// commute with cutting windows up to a constant right factor (which the SRVT ignores), since
  /// the DP does not know where a window begins. Empty: the curves as they are.
  CurveView searched_as;
  /// Worker threads of one search (core/parallel_for.hpp; 0 = every core). The results do not
  /// depend on it. 1: the calling thread alone (and always so without threads, e.g. wasm).
  int threads = 1;
  /// Empty: no progress reports.
  SearchProgress progress;
};

/// Under unit_length, a query, recording or window whose squared SRVT length (for a rotation
/// curve about its total rotation in radians) is at most this does not move: bit-identical frames
/// still give increments of about 1e-16 per step from rounding (R R^T is not exactly I), which
/// the native build rescaled to unit length and compared as a shape (an all-still recording at
/// 1.226) while wasm, whose libm rounds them to 0, refused it.
inline constexpr double kNoMotionSrvtLength = 1e-9;

/// `view(c)`, or c when the view is empty.
curve::DiscreteCurve viewed(const CurveView& view, const curve::DiscreteCurve& c);

/// A query or cut window as its pairwise comparison takes it: through options.compared_as, then
/// rescaled to unit SRVT length under options.unit_length (InvalidArgument for a curve that does
/// not move: kNoMotionSrvtLength).
curve::DiscreteCurve compared_curve(const curve::DiscreteCurve& c, const SubsequenceOptions& options);

struct SubsequenceMatch {
  int start = 0;  ///< first sample of the window in the recording
  int end = 0;    ///< one past its last sample
  /// Pairwise shape distance of query and cut window (see the file comment).
  double distance = 0.0;
  /// The open DP's score of the window (smaller is better). Raw: its pairwise squared-L2 DP energy
  /// E. Unit length: -C / sqrt(L), i.e. (E' - |q_query|^2 - 1) / 2 with E' the pairwise squared-L2
  /// DP energy of the unit-length query and window (see the file comment).
  double score = 0.0;
  /// The query's grid and phi there, phi mapping the query's [0, 1] onto the window's [0, 1].
  VectorXd grid, phi;
};

/// The samples [start, end) of `c` as a curve of their own, grid rescaled to [0, 1] (exactly
/// uniform, k / (end - start - 1), when it is uniform to 1e-12).
curve::DiscreteCurve cut_window(const curve::DiscreteCurve& c, int start, int end);

/// The best `options.top` non-overlapping windows of `recording` matching `query`, best first
/// (fewer if fewer fit). Throws InvalidArgument / DimensionMismatch for bad options, different
/// groups, non-uniform grids, a recording too short for the query at the DP depth, or a query or
/// recording that does not move under unit_length.
std::vector<SubsequenceMatch> search_subsequence(const curve::DiscreteCurve& query,
                                                 const curve::DiscreteCurve& recording,
                                                 const SubsequenceOptions& options);

}  // namespace lieshape::align
