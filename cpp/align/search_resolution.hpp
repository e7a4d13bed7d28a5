#pragma once
/// \file search_resolution.hpp
/// Subsequence search (subsequence_search.hpp) under the resolution policy (resolution_policy.hpp),
/// so that a search compares clips as `distances` and align_prepared do.
///
/// The rule:
///  1. Each curve of known duration (seconds > 0) is searched at
///     min(its own samples, effective_samples, max_samples) samples: resampled by geodesic
///     interpolation (3.1) onto a uniform grid when the policy's rate is below the curve's own.
///     A rate above it adds no sample a window could start at, so curves are never upsampled for
///     the search. Curves of unknown duration keep their samples. So a curve resampled here may
///     have any grid; every other must be uniform (search_subsequence refuses it otherwise).
///  2. Each window found, [a, b) in the searched recording's samples, is mapped back to the
///     recording's own samples: start = round(a r), end = round((b - 1) r) + 1 with
///     r = (own - 1) / (searched - 1) >= 1. Windows that did not overlap do not overlap after the
///     mapping (r >= 1), and every window keeps >= 2 samples.
///  3. A mapped window's `distance`, grid and phi are recomputed as the pairwise comparison of
///     the query and the window cut out of the recording at its own samples (both seen through
///     options.compared_as, e.g. each with its initial heading removed), with their durations
///     (the window's: its share of the recording's), so the resolution policy decides their
///     common count. That is the number `distances` gives for the two clips. `score` stays the
///     search's, at the searched resolution (of the searched_as curves).
///  4. Each window's ends are then refined in the recording's own samples, best window first, to
///     the least distance of rule 3 nearby (window_refinement.hpp; reach max(1, ceil(r)) samples),
///     also when the search ran at the recording's own samples (r = 1: a 30 Hz recording, or the
///     policy's rate at or above the curves' own), where the window of least open-DP score still
///     need not be the one of least distance (an exact copy in a 30 Hz BVH was found 2 frames short
///     at 0.18, one with held ends 1 to 36 frames short). Within the room its neighbours
///     leave; a window whose room grew when a neighbour was refined after it is refined once
///     more. The result is sorted by distance again.
///  5. Further passes, when fewer than `top` windows were found, or when a window's refinement
///     freed searched samples its window as found had covered (copies next to each other: the
///     first one's coarse window spilled into the next, which it then hid). The stretches of
///     searched samples whose own-sample positions no window found so far reaches are searched
///     again, each as a recording of its own (rules 1 to 4, for the windows still missing, at
///     least one), when windows are missing or the stretch holds freed samples. All windows found
///     are kept, sorted by distance, and the best `top` returned. Passes stop when one finds no
///     window better than the `top`-th found so far (by more than kSearchImprovement), when no
///     window was refined (r = 1) and `top` windows are found, and after kMaxSearchPasses. With
///     top = 1 the first pass decides.
/// options.threads runs each search's DPs and each refinement's comparisons in parallel (the
/// windows do not depend on it); options.progress is told of each open DP of the passes' searches
/// ("open DP 3 of 7", "pass 2: stretch 1 of 4, open DP 3 of 7") and of each window's refinement
/// ("refining window 2 of 3").
#include <vector>

#include "align/subsequence_search.hpp"

namespace lieshape::align {

/// Rule 5's limit on passes: each costs at most one search of the whole recording.
inline constexpr int kMaxSearchPasses = 4;
/// Rule 5's margin: a window counts as better than the `top`-th by more than this times
/// max(1, that distance) (exact copies tie at about 1e-14).
inline constexpr double kSearchImprovement = 1e-9;

/// The best `options.top` windows of `recording` matching `query` (rules above; `seconds`: the
/// curves' durations, 0 = unknown), in the recording's own samples, best first. Throws as
/// search_subsequence does, and for a bad duration.
std::vector<SubsequenceMatch> search_at_resolution(const curve::DiscreteCurve& query, double query_seconds,
                                                   const curve::DiscreteCurve& recording, double recording_seconds,
                                                   const SubsequenceOptions& options);

}  // namespace lieshape::align
