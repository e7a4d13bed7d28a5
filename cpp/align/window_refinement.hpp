#pragma once
/// \file window_refinement.hpp
/// Rule 4 of search_resolution.hpp: a window found at a coarser rate than the recording's own is
/// moved, end by end, to the recording's own samples where the pairwise distance of the query and
/// the cut window (rule 3) is least. The searched rate decides where a match is; the recording's
/// samples decide where exactly it begins and ends. (At 30 samples per second a 120 Hz window's
/// ends would otherwise be known to 4 frames, and an exact copy of the query would be reported at
/// the resampling noise floor, docs/evaluation.md, instead of at distance 0.)
///
/// Coordinate descent: the start moves to the sample of least distance within `reach` of where the
/// search found it, then the end likewise (ties: the smaller move), until a round moves neither end
/// or after `rounds` rounds. So each end stays within `reach` of the found one (the searched
/// resolution's cell), the window keeps >= 2 samples and stays inside [lo, hi) (the room between
/// its neighbouring windows, so windows that did not overlap still do not). The distance never
/// increases; when the descent stops before `rounds`, no single end move inside those limits
/// lowers it.
#include "align/dp_alignment.hpp"
#include "align/subsequence_search.hpp"

namespace lieshape::align {

/// Up to this reach each end tries every sample within reach (2 reach + 1 windows; at the default
/// 30 samples per second of a 120 Hz recording the reach is 4). Beyond it (lower search rates) an
/// end tries every ceil(reach / 8)-th sample, then a quarter of that stride around the best, down
/// to one sample: about 17 + 9 log4(reach / 8) windows instead of 2 reach + 1 (reach 1,200 at 0.1
/// per second took minutes), a local rather than the least distance within reach.
inline constexpr int kExhaustiveReach = 8;

/// Rule 3: the pairwise comparison of the prepared query and the samples [start, end) of
/// `recording` cut out as a clip of their own, with the window's share of the recording's duration
/// (`recording_seconds`, 0 = unknown) and unit SRVT length when options.unit_length.
Alignment align_window(const PreparedCurve& query, const curve::DiscreteCurve& recording, double recording_seconds,
                       int start, int end, const SubsequenceOptions& options);

/// The window `found` (its distance, grid and phi those of align_window) refined as above (start,
/// end, distance, grid and phi; score unchanged). Windows that cannot be compared are skipped.
SubsequenceMatch refine_window(const PreparedCurve& query, const curve::DiscreteCurve& recording,
                               double recording_seconds, const SubsequenceMatch& found, int reach, int lo, int hi,
                               const SubsequenceOptions& options, int rounds = 4);

}  // namespace lieshape::align
