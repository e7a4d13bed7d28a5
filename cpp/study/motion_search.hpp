#pragma once
/// \file motion_search.hpp
/// Searching one motion clip inside whole recordings (align/subsequence_search.hpp) with the
/// curves and comparison of a motion-study preset: the query is its clip's frame range, each
/// recording its whole file, both at the preset's resolution (align/search_resolution.hpp); the
/// distance of a found window is the preset's pairwise DP distance between the query and the
/// window cut out as its own clip (what `lieshape distances` reports for a manifest row with that
/// range).
#include <string>
#include <utility>
#include <vector>

#include "align/search_resolution.hpp"
#include "study/motion_study.hpp"

namespace lieshape::study {

/// The search options of a DP study preset: its alignment, unit length, heading (search_heading,
/// through the factor of the root among options.joints) and `top` windows. Throws for a heading
/// removal on curves of every joint (options.joints empty), whose root factor is not known here.
align::SubsequenceOptions search_options(const StudyOptions& options, int top);

/// Sets the views of `o` (align/subsequence_search.hpp) for `heading` of the root factor `root`:
/// RemoveInitial compares the query and each window each with its own initial heading removed,
/// as `distances` compares clips, and searches mocap::heading_frame_curve of both curves;
/// RemovePerFrame compares and searches the curves with it removed at every sample; Keep (or
/// root < 0, curves without the root) leaves them as they are. The CLI (search_options) and the
/// wasm search (wasm/bind_search.cpp) both set them here.
void search_heading(align::SubsequenceOptions& o, int root, mocap::Heading heading);

/// One recording's result: its windows (frames of the whole file, best first), or the reason it
/// could not be searched (e.g. shorter than the query allows at the DP depth).
struct RecordingMatches {
  std::vector<align::SubsequenceMatch> windows;
  std::string error;
};

/// The query's curve without the unit-length rescaling and with its heading (the search applies
/// both to the query and each window alike), and its duration for the resolution policy.
struct SearchQuery {
  curve::DiscreteCurve curve;
  double seconds = 0.0;
  /// Its clip's file (MotionSource::amc_file) and frames, for StudyOptions::first_curve_by_name.
  std::string amc_file;
  mocap::FrameRange range;
};

/// The names `distances` gives a query and a window [start, end) of `recording_file` in a
/// manifest of those two rows (mocap::ManifestEntry::name): the files' names without folders;
/// windows of one file add their frames ("16_05.amc:0-20", "16_05.amc:90-220"; a whole file
/// ":all"). Files of one name in different folders keep their paths. {query's, window's}.
std::pair<std::string, std::string> search_pair_names(const SearchQuery& query, const std::string& recording_file,
                                                      int start, int end);

/// Builds the query of a clip. Throws for a clip that cannot be built.
SearchQuery search_query(const MotionSource& query, const StudyOptions& options);

/// Searches the query (from search_query) in the whole file of `recording` (its range is
/// ignored). Under first_curve_by_name (the thesis preset) a window whose name (search_pair_names)
/// sorts before the query's has its distance computed with the window as the first curve, as
/// `distances` would (the DP is not symmetric); the windows are found, and refined, by
/// d(query, window), then sorted by the distances reported. Never throws for the recording's own problems: they go to `error`, naming its AMC
/// file. `threads` and `progress`: align::SubsequenceOptions's (the windows do not depend on them).
RecordingMatches search_recording(const SearchQuery& query, const MotionSource& recording, const StudyOptions& options,
                                  int top, int threads = 1, const align::SearchProgress& progress = {});

}  // namespace lieshape::study
