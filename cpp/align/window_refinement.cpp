#include "align/window_refinement.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <utility>

#include "srvt/unit_length.hpp"

namespace lieshape::align {

Alignment align_window(const PreparedCurve& query, const curve::DiscreteCurve& recording, double recording_seconds,
                       int start, int end, const SubsequenceOptions& options) {
  const srvt::SrvtOptions& so = options.alignment.srvt;
  curve::DiscreteCurve cut = cut_window(recording, start, end);
  if (options.unit_length) cut = srvt::unit_length_curve(cut, so);
  const double seconds = recording_seconds * (end - start - 1) / (recording.size() - 1.0);
  return align_prepared(query, prepare_curve(cut, so, seconds), options.alignment);
}

SubsequenceMatch refine_window(const PreparedCurve& query, const curve::DiscreteCurve& recording,
                               double recording_seconds, const SubsequenceMatch& found, int reach, int lo, int hi,
                               const SubsequenceOptions& options, int rounds) {
  std::map<std::pair<int, int>, Alignment> seen;
  const auto at = [&](int s, int e) -> const Alignment& {
    auto it = seen.find({s, e});
    if (it == seen.end()) it = seen.emplace(std::make_pair(s, e), align_window(query, recording, recording_seconds, s, e, options)).first;
    return it->second;
  };
  int s = found.start, e = found.end;
  double best = at(s, e).distance;
  // One end within reach of where it was found: the least distance, ties to the smaller move from
  // where it is (then the earlier sample).
  const auto move = [&](bool start_end) {
    const int here = start_end ? s : e, origin = start_end ? found.start : found.end;
    int chosen = here;
    for (int d = 0; d <= 2 * reach; ++d) {
      for (int c : {here - d, here + d}) {
        const int ns = start_end ? c : s, ne = start_end ? e : c;
        if (std::abs(c - origin) > reach || ns < lo || ne > hi || ne - ns < 2) continue;
        const double dist = at(ns, ne).distance;
        if (dist < best) best = dist, chosen = c;
      }
    }
    if (chosen == here) return false;
    (start_end ? s : e) = chosen;
    return true;
  };
  for (int round = 0; round < rounds; ++round) {
    const bool moved_start = move(true);
    const bool moved_end = move(false);
    if (!moved_start && !moved_end) break;
  }
  SubsequenceMatch m = found;
  const Alignment& al = at(s, e);
  m.start = s;
  m.end = e;
  m.distance = al.distance;
  m.grid = al.grid;
  m.phi = al.phi;
  return m;
}

}  // namespace lieshape::align
