#include "align/window_refinement.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/parallel_for.hpp"

namespace lieshape::align {

Alignment align_window(const PreparedCurve& query, const curve::DiscreteCurve& recording, double recording_seconds,
                       int start, int end, const SubsequenceOptions& options) {
  const srvt::SrvtOptions& so = options.alignment.srvt;
  const curve::DiscreteCurve cut = compared_curve(cut_window(recording, start, end), options);
  const double seconds = recording_seconds * (end - start - 1) / (recording.size() - 1.0);
  return align_prepared(query, prepare_curve(cut, so, seconds), options.alignment);
}

SubsequenceMatch refine_window(const PreparedCurve& query, const curve::DiscreteCurve& recording,
                               double recording_seconds, const SubsequenceMatch& found, int reach, int lo, int hi,
                               const SubsequenceOptions& options, int rounds) {
  // Distances of the windows tried; a window that cannot be compared (one that does not move
  // under unit_length, say) is no candidate.
  std::map<std::pair<int, int>, std::optional<Alignment>> seen;
  const auto at = [&](int s, int e) -> const std::optional<Alignment>& {
    auto it = seen.find({s, e});
    if (it == seen.end()) {
      std::optional<Alignment> al;
      try {
        al = align_window(query, recording, recording_seconds, s, e, options);
      } catch (const InvalidArgument&) {
      } catch (const ResourceLimit&) {  // a slightly longer window over the table limit
      }
      it = seen.emplace(std::make_pair(s, e), std::move(al)).first;
    }
    return it->second;
  };
  // The windows of a step's candidates not compared yet, compared together (options.threads)
  // before the step looks at them in order. A window whose comparison throws anything but the two
  // errors above is left to `at`, which throws it where the serial step meets it.
  const auto prefetch = [&](const std::vector<std::pair<int, int>>& windows) {
    if (options.threads == 1) return;
    std::vector<std::pair<int, int>> missing;
    for (const auto& w : windows)
      if (!seen.count(w) && std::find(missing.begin(), missing.end(), w) == missing.end()) missing.push_back(w);
    if (missing.size() < 2) return;
    std::vector<std::optional<Alignment>> al(missing.size());
    std::vector<char> known(missing.size(), 0);
    parallel_for(missing.size(), options.threads, [&](size_t k) {
      try {
        al[k] = align_window(query, recording, recording_seconds, missing[k].first, missing[k].second, options);
        known[k] = 1;
      } catch (const InvalidArgument&) {
        known[k] = 1;
      } catch (const ResourceLimit&) {
        known[k] = 1;
      } catch (...) {
      }
    });
    for (size_t k = 0; k < missing.size(); ++k)
      if (known[k]) seen.emplace(missing[k], std::move(al[k]));
  };
  const auto distance = [&](int s, int e) {
    const std::optional<Alignment>& al = at(s, e);
    return al ? al->distance : std::numeric_limits<double>::infinity();
  };
  int s = found.start, e = found.end;
  double best = found.distance;  // rule 3's comparison of this very window
  // Step 1: the search again, in the region around the window at the recording's own samples.
  const int margin = std::max(2 * reach, (found.end - found.start) / 4);
  const int a = std::max(lo, found.start - margin), b = std::min(hi, found.end + margin);
  if (b - a >= 2 && static_cast<double>(query.translated.size()) * (b - a) <= kLocalSearchNodes) {
    SubsequenceOptions local = options;
    local.top = 1;
    local.extra_candidates = 0;
    local.compared_as = nullptr;  // `query` is viewed already, and only the window is taken
    local.progress = nullptr;
    std::vector<SubsequenceMatch> hit;
    try {
      hit = search_subsequence(query.translated, cut_window(recording, a, b), local);
    } catch (const InvalidArgument&) {  // a region too short for the query at the depth, say
    } catch (const ResourceLimit&) {
    }
    if (!hit.empty() && distance(a + hit[0].start, a + hit[0].end) < best) {
      s = a + hit[0].start;
      e = a + hit[0].end;
      best = distance(s, e);
    }
  }
  // Step 2: held frames. Where the recording holds a pose (samples equal to kStillStep), the
  // open DP scores every window that trims or extends the hold alike (the SRVT is 0 there), but
  // the distance does not: an exact copy of a query whose ends are held was found 3 to 36 frames
  // short at 0.13-0.19. Each end also tries both ends of the holds it touches, jointly.
  const auto is_still = [&](int k) {  // samples k and k + 1 are the same pose
    if (k < 0 || k + 1 >= recording.size()) return false;
    return (recording.point(k + 1) * recording.point(k).inverse()).log().lpNorm<Eigen::Infinity>() <= kStillStep;
  };
  // The samples where the hold around sample x (if any) and the holds just before / after it
  // begin and end: first and last sample of each.
  const auto hold_bounds = [&](int x) {
    std::vector<int> out;
    const auto run = [&](int y) {
      if (y < lo || y >= hi || !(is_still(y - 1) || is_still(y))) return;
      int u = y, v = y;
      while (u > lo && is_still(u - 1)) --u;
      while (v + 1 < hi && is_still(v)) ++v;
      out.push_back(u);
      out.push_back(v);
    };
    run(x - 1);
    run(x);
    run(x + 1);
    return out;
  };
  {
    std::vector<int> starts{s}, ends{e};
    for (int u : hold_bounds(s)) starts.push_back(u);
    for (int u : hold_bounds(e - 1)) ends.push_back(u + 1);
    std::vector<std::pair<int, int>> windows;
    for (int cs : starts)
      for (int ce : ends)
        if (!(cs < lo || ce > hi || ce - cs < 2)) windows.push_back({cs, ce});
    prefetch(windows);
    int bs = s, be = e;
    for (int cs : starts)
      for (int ce : ends) {
        if (cs < lo || ce > hi || ce - cs < 2) continue;
        const double dist = distance(cs, ce);
        if (dist < best) best = dist, bs = cs, be = ce;
      }
    s = bs;
    e = be;
  }
  // Step 3. One end within reach of where step 2 left it: the least distance, ties to the smaller
  // move from where it is (then the earlier sample).
  const int found_start = s, found_end = e;
  const auto move = [&](bool start_end) {
    const int here = start_end ? s : e, origin = start_end ? found_start : found_end;
    int chosen = here;
    const auto window = [&](int c) -> std::optional<std::pair<int, int>> {
      const int ns = start_end ? c : s, ne = start_end ? e : c;
      if (std::abs(c - origin) > reach || ns < lo || ne > hi || ne - ns < 2) return std::nullopt;
      return std::pair{ns, ne};
    };
    // Each end position of `cs` in order (the windows compared first, together).
    const auto consider = [&](const std::vector<int>& cs) {
      std::vector<std::pair<int, int>> windows;
      for (int c : cs)
        if (const auto w = window(c)) windows.push_back(*w);
      prefetch(windows);
      for (int c : cs)
        if (const auto w = window(c)) {
          const double dist = distance(w->first, w->second);
          if (dist < best) best = dist, chosen = c;
        }
    };
    if (reach <= kExhaustiveReach) {
      std::vector<int> cs;
      for (int d = 0; d <= 2 * reach; ++d)
        for (int c : {here - d, here + d}) cs.push_back(c);
      consider(cs);
    } else {
      // Coarse to fine: every stride-th sample of the reach, then a quarter of the stride around
      // the best so far, down to one sample.
      int stride = (reach + kExhaustiveReach - 1) / kExhaustiveReach;
      std::vector<int> cs;
      for (int c = origin - reach; c <= origin + reach; c += stride) cs.push_back(c);
      consider(cs);
      while (stride > 1) {
        const int finer = std::max(1, stride / 4), center = chosen;
        cs.clear();
        for (int c = center - stride; c <= center + stride; c += finer) cs.push_back(c);
        consider(cs);
        stride = finer;
      }
    }
    if (chosen == here) return false;
    (start_end ? s : e) = chosen;
    return true;
  };
  // Both ends at once, each within kJointRadius of where they are: from a noisy copy's [201, 329)
  // every single end move was worse while [200, 330) was 21% closer.
  const auto joint = [&] {
    std::vector<std::pair<int, int>> windows;
    for (int ds = -kJointRadius; ds <= kJointRadius; ++ds)
      for (int de = -kJointRadius; de <= kJointRadius; ++de) {
        const int cs = s + ds, ce = e + de;
        if (!((ds == 0 && de == 0) || cs < lo || ce > hi || ce - cs < 2)) windows.push_back({cs, ce});
      }
    prefetch(windows);
    int bs = s, be = e;
    for (int ds = -kJointRadius; ds <= kJointRadius; ++ds)
      for (int de = -kJointRadius; de <= kJointRadius; ++de) {
        const int cs = s + ds, ce = e + de;
        if ((ds == 0 && de == 0) || cs < lo || ce > hi || ce - cs < 2) continue;
        const double dist = distance(cs, ce);
        if (dist < best) best = dist, bs = cs, be = ce;
      }
    if (bs == s && be == e) return false;
    s = bs;
    e = be;
    return true;
  };
  for (int round = 0; round < rounds; ++round) {
    const bool moved_start = move(true);
    const bool moved_end = move(false);
    const bool moved_both = joint();
    if (!moved_start && !moved_end && !moved_both) break;
  }
  SubsequenceMatch m = found;
  if (s == found.start && e == found.end) return m;
  const Alignment& al = *at(s, e);
  m.start = s;
  m.end = e;
  m.distance = al.distance;
  m.grid = al.grid;
  m.phi = al.phi;
  return m;
}

}  // namespace lieshape::align
