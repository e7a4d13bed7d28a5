#pragma once
/// \file window_refinement.hpp
/// Rule 4 of search_resolution.hpp: a window found at a coarser rate than the recording's own is
/// moved, end by end, to the recording's own samples where the pairwise distance of the query and
/// the cut window (rule 3) is least. The searched rate decides where a match is; the recording's
/// samples decide where exactly it begins and ends. (At 30 samples per second a 120 Hz window's
/// ends would otherwise be known to 4 frames, and an exact copy of the query would be reported at
/// the resampling noise floor, docs/evaluation.md, instead of at distance 0.)
///
/// 1. The search again (search_subsequence), in the recording's own samples of the region
///    [start - m, end + m) around the window, m = max(2 reach, (end - start) / 4), within [lo, hi):
///    where the query's start or end stands still, the coarse search cannot tell where the window
///    begins (compressing a still part costs nothing), and the window it found can be off by more
///    than one cell (measured: 7 frames at 30 per second, 121 frames for 130, so an exact copy came
///    out at 0.22). At the own rate an exact copy has energy 0 and is found. Its window is taken
///    when its distance is smaller. Skipped when query samples x region samples exceeds
///    kLocalSearchNodes.
/// 2. Held frames: where the recording holds a pose (consecutive samples equal to kStillStep) at
///    or next to an end, that end also tries the first and the last sample of the hold, every
///    start with every end (the open DP cannot tell these windows apart, the SRVT being 0 in a
///    hold, but their distances differ: an exact copy of a query whose first and last frames are
///    held was found 3 to 36 frames short at 0.13-0.19). Taken when its distance is smaller.
/// 3. A local search, in rounds: the start moves to the sample of least distance within `reach`
///    of where step 2 left it, then the end likewise (ties: the smaller move), then both ends at
///    once to the best of the (2 kJointRadius + 1)^2 windows around (a noisy copy's [201, 329):
///    every move of one end was worse, [200, 330) 21% closer), until a round moves nothing or
///    after `rounds` rounds. Windows already compared are not compared again.
/// So the window keeps >= 2 samples and stays inside [lo, hi) (the room between its neighbouring
/// windows, so windows that did not overlap still do not). The distance never increases; when the
/// search stops before `rounds`, no single end move within reach and no joint move within
/// kJointRadius lowers it.
#include "align/dp_alignment.hpp"
#include "align/subsequence_search.hpp"

namespace lieshape::align {

/// Up to this reach each end tries every sample within reach (2 reach + 1 windows; at the default
/// 30 samples per second of a 120 Hz recording the reach is 4). Beyond it (lower search rates) an
/// end tries every ceil(reach / 8)-th sample, then a quarter of that stride around the best, down
/// to one sample: about 17 + 9 log4(reach / 8) windows instead of 2 reach + 1 (reach 1,200 at 0.1
/// per second took minutes), a local rather than the least distance within reach.
inline constexpr int kExhaustiveReach = 8;

/// Step 1's limit: query samples x region samples. A 130-frame query in its 200-frame region is
/// 26,000 (search CPU 1.55x without step 1 on 3,000-frame recordings); a 1,500-frame query's
/// region, 3.4e6, is beyond it (with it, --top 10 in a 20,000-frame recording took 28 s instead
/// of 5.4 s), so long queries keep the coordinate descent alone.
inline constexpr double kLocalSearchNodes = 1e6;

/// Step 2's test of a hold: consecutive samples whose quotient's logarithm is at most this (in
/// radians, every coordinate). Repeated frames of a file give 0; a person standing still moves
/// far more.
inline constexpr double kStillStep = 1e-10;

/// Step 3's joint moves: both ends within this many samples of where they are.
inline constexpr int kJointRadius = 2;

/// Rule 3: the pairwise comparison of the prepared query and the samples [start, end) of
/// `recording` cut out as a clip of their own, with the window's share of the recording's duration
/// (`recording_seconds`, 0 = unknown) and unit SRVT length when options.unit_length.
Alignment align_window(const PreparedCurve& query, const curve::DiscreteCurve& recording, double recording_seconds,
                       int start, int end, const SubsequenceOptions& options);

/// The window `found` (its distance, grid and phi those of align_window) refined as above (start,
/// end, distance, grid and phi; score unchanged). Windows that cannot be compared are skipped.
/// With options.threads != 1 the windows a step will look at are compared in parallel first, and
/// the step then takes them in its order: the same window as on one thread.
SubsequenceMatch refine_window(const PreparedCurve& query, const curve::DiscreteCurve& recording,
                               double recording_seconds, const SubsequenceMatch& found, int reach, int lo, int hi,
                               const SubsequenceOptions& options, int rounds = 4);

}  // namespace lieshape::align
