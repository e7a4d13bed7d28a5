#include "study/motion_search.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>

#include "core/error.hpp"
#include "mocap/heading.hpp"

namespace lieshape::study {

namespace {

// The search rescales the query and each window itself (SubsequenceOptions::unit_length) and
// removes each one's heading (search_heading): removing the heading of the recording's first
// frame would refer its windows to that frame, not to their own. The wasm search
// (js/mocap.ts searchCurve) builds the same curves.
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
  if (options.heading != mocap::Heading::Keep) {  // (build_curves refuses it for the thesis's slots)
    if (options.joints.empty())
      throw InvalidArgument("search: removing the heading needs the curves' joints listed (the root's factor)");
    const auto root = std::find(options.joints.begin(), options.joints.end(), "root");
    search_heading(o, root == options.joints.end() ? -1 : static_cast<int>(root - options.joints.begin()),
                   options.heading);
  }
  return o;
}

void search_heading(align::SubsequenceOptions& o, int root, mocap::Heading heading) {
  if (root < 0 || heading == mocap::Heading::Keep) {
    o.compared_as = nullptr;
    o.searched_as = nullptr;
    return;
  }
  o.compared_as = [root, heading](const curve::DiscreteCurve& c) { return mocap::remove_heading(c, root, heading); };
  if (heading == mocap::Heading::RemovePerFrame)
    o.searched_as = o.compared_as;  // each sample's own frame: cutting a window commutes with it
  else
    o.searched_as = [root](const curve::DiscreteCurve& c) { return mocap::heading_frame_curve(c, root); };
}

SearchQuery search_query(const MotionSource& query, const StudyOptions& options) {
  std::vector<double> seconds;
  curve::DiscreteCurve c = build_curves({query}, search_curve_options(options), &seconds).front();
  return {std::move(c), seconds.front(), query.amc_file, query.range};
}

std::pair<std::string, std::string> search_pair_names(const SearchQuery& query, const std::string& recording_file,
                                                      int start, int end) {
  namespace fs = std::filesystem;
  std::string q = fs::path(query.amc_file).filename().string(), w = fs::path(recording_file).filename().string();
  if (query.amc_file == recording_file) {
    const mocap::FrameRange& r = query.range;
    q += r.whole_file() ? std::string(":all") : ":" + std::to_string(r.start) + "-" + std::to_string(r.end);
    w += ":" + std::to_string(start) + "-" + std::to_string(end);
  } else if (q == w) {
    q = query.amc_file;
    w = recording_file;
  }
  return {q, w};
}

RecordingMatches search_recording(const SearchQuery& query, const MotionSource& recording, const StudyOptions& options,
                                  int top, int threads, const align::SearchProgress& progress) {
  align::SubsequenceOptions so = search_options(options, top);
  so.threads = threads;
  so.progress = progress;
  RecordingMatches out;
  try {
    // One copy of the source (`{whole}` copied its texts twice: 0.2 s of a 62,000-frame file's 4 s).
    std::vector<MotionSource> whole(1, recording);
    whole[0].range = {};  // the whole file
    std::vector<double> seconds;
    const curve::DiscreteCurve c = build_curves(whole, search_curve_options(options), &seconds).front();
    // The whole file is searched, but a range the manifest gives must still be one of its frames
    // (as `distances` requires): a wrong range is a wrong manifest row.
    const mocap::FrameRange& r = recording.range;
    if (!r.whole_file() && !(r.start >= 0 && r.end <= c.size() && r.end - r.start >= 2))
      throw InvalidArgument(recording.amc_file + ": frames [" + std::to_string(r.start) + ", " + std::to_string(r.end) +
                            ") are not a range of >= 2 of its " + std::to_string(c.size()) +
                            " frames (search reads the whole file of every row but the query, yet the row's "
                            "range must be one of the file's; give - - for the whole file)");
    out.windows = align::search_at_resolution(query.curve, query.seconds, c, seconds.front(), so);
    if (options.first_curve_by_name) {
      // `distances` takes the clip whose name sorts first as the first curve (the thesis's code).
      const srvt::SrvtOptions& srvt = so.alignment.srvt;
      std::optional<align::PreparedCurve> pq;
      for (align::SubsequenceMatch& m : out.windows) {
        const auto [qname, wname] = search_pair_names(query, recording.amc_file, m.start, m.end);
        if (!(wname < qname)) continue;
        if (!pq) pq = align::prepare_curve(align::compared_curve(query.curve, so), srvt, query.seconds);
        const double window_seconds = seconds.front() * (m.end - m.start - 1) / (c.size() - 1.0);
        const align::PreparedCurve pw = align::prepare_curve(
            align::compared_curve(align::cut_window(c, m.start, m.end), so), srvt, window_seconds);
        m.distance = align::align_prepared(pw, *pq, so.alignment).distance;
      }
      std::stable_sort(out.windows.begin(), out.windows.end(),
                       [](const align::SubsequenceMatch& a, const align::SubsequenceMatch& b) {
                         return a.distance < b.distance;
                       });
    }
  } catch (const Error& e) {
    const std::string what = e.what();  // the clip's errors name its file already
    out.error = what.find(recording.amc_file) != std::string::npos ? what : recording.amc_file + ": " + what;
  }
  return out;
}

}  // namespace lieshape::study
