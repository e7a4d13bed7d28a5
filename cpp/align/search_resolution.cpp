#include "align/search_resolution.hpp"

#include <algorithm>
#include <cmath>

#include "align/resolution_policy.hpp"
#include "align/window_refinement.hpp"
#include "core/error.hpp"
#include "core/user_text.hpp"
#include "srvt/unit_length.hpp"

namespace lieshape::align {

std::vector<SubsequenceMatch> search_at_resolution(const curve::DiscreteCurve& query, double query_seconds,
                                                   const curve::DiscreteCurve& recording, double recording_seconds,
                                                   const SubsequenceOptions& options) {
  const ResolutionPolicy& policy = options.alignment.resolution;
  policy.validate();
  const int eq = effective_samples({query.size(), query_seconds, "the query"}, policy);
  const int er = effective_samples({recording.size(), recording_seconds, "the recording"}, policy);
  // The policy leaves both curves as they are: search_subsequence's own distances are rule 3's.
  if (eq == query.size() && er == recording.size()) return search_subsequence(query, recording, options);
  // Rule 1.
  const int nq = std::max(2, std::min({query.size(), eq, policy.max_samples}));
  const int nr = std::max(2, std::min({recording.size(), er, policy.max_samples}));
  std::vector<SubsequenceMatch> found;
  try {
    found = search_subsequence(curve::at_sample_count(query, nq), curve::at_sample_count(recording, nr), options);
  } catch (const InvalidArgument& e) {
    // Its sample counts are the resampled ones: say so.
    throw InvalidArgument(e.what() + std::string(" (query and recording of ") + std::to_string(query.size()) + " and " +
                          std::to_string(recording.size()) + " samples, searched at " + std::to_string(nq) + " and " +
                          std::to_string(nr) + ": the resolution policy's " +
                          format_number(policy.samples_per_second) + " samples per second)");
  }

  // Rules 2 and 3.
  const srvt::SrvtOptions& so = options.alignment.srvt;
  const PreparedCurve pq =
      prepare_curve(options.unit_length ? srvt::unit_length_curve(query, so) : query, so, query_seconds);
  const int own = recording.size();
  const double r = (own - 1.0) / (nr - 1.0);
  for (SubsequenceMatch& m : found) {
    m.start = static_cast<int>(std::lround(m.start * r));
    m.end = std::min(own, static_cast<int>(std::lround((m.end - 1) * r)) + 1);
    const Alignment al = align_window(pq, recording, recording_seconds, m.start, m.end, options);
    m.distance = al.distance;
    m.grid = al.grid;
    m.phi = al.phi;
  }
  // Rule 4, best window first, each within the room its neighbours leave.
  if (r > 1.0) {
    const int reach = static_cast<int>(std::ceil(r - 1e-9));
    std::stable_sort(found.begin(), found.end(),
                     [](const SubsequenceMatch& a, const SubsequenceMatch& b) { return a.distance < b.distance; });
    for (size_t k = 0; k < found.size(); ++k) {
      int lo = 0, hi = own;
      for (size_t l = 0; l < found.size(); ++l) {
        if (l == k) continue;
        if (found[l].end <= found[k].start) lo = std::max(lo, found[l].end);
        if (found[l].start >= found[k].end) hi = std::min(hi, found[l].start);
      }
      found[k] = refine_window(pq, recording, recording_seconds, found[k], reach, lo, hi, options);
    }
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const SubsequenceMatch& a, const SubsequenceMatch& b) { return a.distance < b.distance; });
  return found;
}

}  // namespace lieshape::align
