#include "study/motion_search.hpp"

#include "core/error.hpp"

namespace lieshape::study {

namespace {

// The search rescales the query and each window itself (SubsequenceOptions::unit_length). The
// root keeps its heading: removing the heading of a clip's first frame (the default preset)
// would refer the query to its own first frame and the recording to the recording's, not to the
// window's, and the wasm search (web/src/compute/app.worker.ts) builds the same curves.
StudyOptions search_curve_options(StudyOptions o) {
  o.unit_length = false;
  o.heading = mocap::Heading::Keep;
  return o;
}

}  // namespace

align::SubsequenceOptions search_options(const StudyOptions& options, int top) {
  if (options.method != Method::Dp) throw InvalidArgument("search needs the DP method");
  align::SubsequenceOptions o;
  o.alignment = options.dp;
  o.unit_length = options.unit_length;
  o.top = top;
  return o;
}

SearchQuery search_query(const MotionSource& query, const StudyOptions& options) {
  std::vector<double> seconds;
  curve::DiscreteCurve c = build_curves({query}, search_curve_options(options), &seconds).front();
  return {std::move(c), seconds.front()};
}

RecordingMatches search_recording(const SearchQuery& query, const MotionSource& recording, const StudyOptions& options,
                                  int top) {
  const align::SubsequenceOptions so = search_options(options, top);
  RecordingMatches out;
  try {
    MotionSource whole = recording;
    whole.range = {};  // the whole file
    std::vector<double> seconds;
    const curve::DiscreteCurve c = build_curves({whole}, search_curve_options(options), &seconds).front();
    out.windows = align::search_at_resolution(query.curve, query.seconds, c, seconds.front(), so);
  } catch (const Error& e) {
    out.error = recording.amc_file + ": " + e.what();
  }
  return out;
}

}  // namespace lieshape::study
