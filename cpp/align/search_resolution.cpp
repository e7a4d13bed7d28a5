#include "align/search_resolution.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <utility>

#include "align/resolution_policy.hpp"
#include "align/window_refinement.hpp"
#include "core/error.hpp"
#include "core/user_text.hpp"

namespace lieshape::align {

namespace {

bool by_distance(const SubsequenceMatch& a, const SubsequenceMatch& b) { return a.distance < b.distance; }

}  // namespace

std::vector<SubsequenceMatch> search_at_resolution(const curve::DiscreteCurve& query, double query_seconds,
                                                   const curve::DiscreteCurve& recording, double recording_seconds,
                                                   const SubsequenceOptions& options) {
  const ResolutionPolicy& policy = options.alignment.resolution;
  policy.validate();
  const int eq = effective_samples({query.size(), query_seconds, "the query"}, policy);
  const int er = effective_samples({recording.size(), recording_seconds, "the recording"}, policy);
  // Rule 1. When the policy leaves both curves as they are, search_subsequence's own distances
  // are rule 3's.
  const bool as_they_are = eq == query.size() && er == recording.size();
  const int nq = as_they_are ? query.size() : std::max(2, std::min({query.size(), eq, policy.max_samples}));
  const int nr = as_they_are ? recording.size() : std::max(2, std::min({recording.size(), er, policy.max_samples}));
  const curve::DiscreteCurve searched_query = as_they_are ? query : curve::at_sample_count(query, nq);
  const curve::DiscreteCurve searched = as_they_are ? recording : curve::at_sample_count(recording, nr);
  const srvt::SrvtOptions& so = options.alignment.srvt;
  std::optional<PreparedCurve> pq;  // the query at its own samples, for rules 3 and 4
  const int own = recording.size();
  const double r = (own - 1.0) / (nr - 1.0);
  const int reach = std::max(1, static_cast<int>(std::ceil(r - 1e-9)));

  std::vector<SubsequenceMatch> result;          // in the recording's own samples
  std::vector<std::pair<int, int>> stretches{{0, nr}};  // searched samples [a, b) still to search
  std::set<std::pair<int, int>> searched_stretches;
  for (int pass = 0; pass < kMaxSearchPasses && !stretches.empty(); ++pass) {
    // Rule 5: after the first pass, each stretch as a recording of its own, for as many windows as
    // are still missing (at least one, which may beat one found).
    SubsequenceOptions stretch_options = options;
    if (pass > 0) stretch_options.top = std::max(1, options.top - static_cast<int>(result.size()));
    std::vector<SubsequenceMatch> found;
    const auto tell = [&](const std::string& what) {
      if (options.progress) options.progress(pass == 0 ? what : "pass " + std::to_string(pass + 1) + ": " + what);
    };
    for (size_t k = 0; k < stretches.size(); ++k) {
      const auto [a, b] = stretches[k];
      if (pass > 0 && options.progress)
        stretch_options.progress = [&, k](const std::string& what) {
          tell("stretch " + std::to_string(k + 1) + " of " + std::to_string(stretches.size()) + ", " + what);
        };
      searched_stretches.insert({a, b});
      if (pass == 0) {
        try {
          found = search_subsequence(searched_query, searched, options);
        } catch (const InvalidArgument& e) {
          if (as_they_are) throw;
          // Its sample counts are the resampled ones: say so.
          throw InvalidArgument(e.what() + std::string(" (query and recording of ") + std::to_string(query.size()) +
                                " and " + std::to_string(recording.size()) + " samples, searched at " +
                                std::to_string(nq) + " and " + std::to_string(nr) + ": the resolution policy's " +
                                format_number(policy.samples_per_second) + " samples per second)");
        }
        continue;
      }
      std::vector<SubsequenceMatch> hits;
      try {
        hits = search_subsequence(searched_query, cut_window(searched, a, b), stretch_options);
      } catch (const InvalidArgument&) {  // a stretch too short for the query, or one that does not move
        continue;
      }
      for (SubsequenceMatch& m : hits) {
        m.start += a;
        m.end += a;
        found.push_back(std::move(m));
      }
    }
    if (!pq) pq = prepare_curve(compared_curve(query, options), so, query_seconds);
    {
      // Rules 2 and 3 (search_subsequence's own windows and distances when the policy leaves
      // both curves as they are).
      for (SubsequenceMatch& m : found) {
        if (as_they_are) break;
        m.start = static_cast<int>(std::lround(m.start * r));
        m.end = std::min(own, static_cast<int>(std::lround((m.end - 1) * r)) + 1);
        const Alignment al = align_window(*pq, recording, recording_seconds, m.start, m.end, options);
        m.distance = al.distance;
        m.grid = al.grid;
        m.phi = al.phi;
      }
      // Rule 4, best window first, each within the room its neighbours (of this pass and the
      // earlier ones) leave. Also at r = 1: the window of least open-DP score need not be the one
      // of least distance (a 30 Hz recording of an exact copy: 2 frames off at 0.18 without it).
      {
        std::stable_sort(found.begin(), found.end(), by_distance);
        const auto room = [&](size_t k) {
          int lo = 0, hi = own;
          const auto bound = [&](const SubsequenceMatch& other) {
            if (other.end <= found[k].start) lo = std::max(lo, other.end);
            if (other.start >= found[k].end) hi = std::min(hi, other.start);
          };
          for (size_t l = 0; l < found.size(); ++l)
            if (l != k) bound(found[l]);
          for (const SubsequenceMatch& other : result) bound(other);
          return std::pair{lo, hi};
        };
        const std::vector<SubsequenceMatch> mapped = found;
        std::vector<std::pair<int, int>> used(found.size());
        for (size_t k = 0; k < found.size(); ++k) {
          tell("refining window " + std::to_string(k + 1) + " of " + std::to_string(found.size()));
          used[k] = room(k);
          found[k] = refine_window(*pq, recording, recording_seconds, found[k], reach, used[k].first, used[k].second, options);
        }
        // A window refined while a neighbour still had its coarse extent is refined again from
        // its mapped window in the room the neighbour's refinement left, and kept when closer
        // (touching copies: one frame off at 10 samples per second).
        for (size_t k = 0; k < found.size(); ++k) {
          const auto [lo, hi] = room(k);
          if (std::pair{lo, hi} == used[k] || mapped[k].start < lo || mapped[k].end > hi) continue;
          SubsequenceMatch again = refine_window(*pq, recording, recording_seconds, mapped[k], reach, lo, hi, options);
          if (again.distance < found[k].distance) found[k] = std::move(again);
        }
      }
    }
    // A window of a stretch cannot overlap an earlier one unless it is shorter than r samples
    // around a window of a few samples; such a window is dropped.
    std::vector<SubsequenceMatch> fresh;
    for (SubsequenceMatch& m : found) {
      bool clash = false;
      for (const SubsequenceMatch& other : result) clash = clash || (m.start < other.end && other.start < m.end);
      if (!clash) fresh.push_back(std::move(m));
    }
    if (fresh.empty()) break;
    // Better than the top-th so far by more than rounding (exact copies tie at 1e-14); any window
    // while fewer than `top` are found.
    const bool full = static_cast<int>(result.size()) >= options.top;
    const double worst_kept = full ? result[static_cast<size_t>(options.top) - 1].distance : 0.0;
    bool improves = !full;
    for (const SubsequenceMatch& m : fresh)
      improves = improves || m.distance < worst_kept - kSearchImprovement * std::max(1.0, worst_kept);
    result.insert(result.end(), std::make_move_iterator(fresh.begin()), std::make_move_iterator(fresh.end()));
    std::stable_sort(result.begin(), result.end(), by_distance);
    // Without refinement (windows at the recording's own samples) no pass frees room: further
    // passes only for windows still missing.
    const bool refined = !as_they_are && r > 1.0;
    if (!improves || options.top == 1 || (!refined && static_cast<int>(result.size()) >= options.top)) break;

    // The stretches of searched samples no window (in the recording's own samples) reaches.
    std::vector<char> blocked(static_cast<size_t>(nr), 0);
    for (const SubsequenceMatch& m : result)
      for (int k = std::max(0, static_cast<int>(std::floor(m.start / r)) - 1); k < nr; ++k) {
        const long at = std::lround(k * r);
        if (at >= m.end) break;
        if (at >= m.start) blocked[static_cast<size_t>(k)] = 1;
      }
    std::vector<std::pair<int, int>> next;
    for (int a = 0; a < nr;) {
      if (blocked[static_cast<size_t>(a)]) {
        ++a;
        continue;
      }
      int b = a;
      while (b < nr && !blocked[static_cast<size_t>(b)]) ++b;
      if (b - a >= 2 && !searched_stretches.count({a, b})) next.push_back({a, b});
      a = b;
    }
    stretches = std::move(next);
  }
  if (static_cast<int>(result.size()) > options.top) result.resize(static_cast<size_t>(options.top));
  return result;
}

}  // namespace lieshape::align
