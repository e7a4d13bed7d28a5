#include "align/subsequence_search.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <optional>
#include <string>

#include "align/dp_neighbourhood.hpp"
#include "core/error.hpp"
#include "core/parallel_for.hpp"
#include "srvt/unit_length.hpp"

namespace lieshape::align {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool is_uniform(const VectorXd& grid) {
  const double n = static_cast<double>(grid.size() - 1);
  for (Eigen::Index k = 0; k < grid.size(); ++k)
    if (std::abs(grid[k] - static_cast<double>(k) / n) > 1e-12) return false;
  return true;
}

// The last row of the open-begin/open-end DP: for every end node j of the recording part q2,
// the minimal energy of a path from some (0, l) to (n1, j) and that l.
struct OpenRow {
  std::vector<double> energy;
  std::vector<int> start;
};

// q1: the query's SRVT (segment length h1 = 1/n1); q2: consecutive recording segments, already
// scaled, each of length h2 in the recording's parameter. Local energy (3.26) of a step as in
// elastic_dp.cpp: E^2 = int |q1|^2 + int |q2|^2 dt - 2 c h1 sum_cells len <q1_a, q2_b>,
// c = sqrt(phi'). Rows of A and of the Gram matrix are kept in rings of depth + 1 / depth rows.
OpenRow open_dp(const RowMatrix& q1, const RowMatrix& q2, double alpha, double h2, const DpOptions& opt,
                const std::vector<DpStep>& steps) {
  // Always the squared-L2 energy: a sum of norms counts edges, and an open end lets the path
  // pick a window reachable by a few long steps (it chose windows of length query/depth).
  const int n1 = static_cast<int>(q1.rows()), N = static_cast<int>(q2.rows()), W = N + 1;
  const int D = opt.depth;
  const double h1 = 1.0 / n1;
  VectorXd prefix1 = VectorXd::Zero(n1 + 1);
  for (int a = 0; a < n1; ++a) prefix1[a + 1] = prefix1[a] + h1 * q1.row(a).squaredNorm();
  std::vector<double> prefix2(static_cast<size_t>(W), 0.0);
  for (int b = 0; b < N; ++b) prefix2[static_cast<size_t>(b) + 1] = prefix2[static_cast<size_t>(b)] + alpha * alpha * h2 * q2.row(b).squaredNorm();

  std::vector<double> A(static_cast<size_t>(D + 1) * W, kInf);
  std::vector<int> S(A.size(), 0);
  std::vector<double> gram(static_cast<size_t>(D) * N);
  std::vector<double> cross(static_cast<size_t>(W));
  auto row_a = [&](int i) { return &A[static_cast<size_t>(i % (D + 1)) * W]; };
  auto row_s = [&](int i) { return &S[static_cast<size_t>(i % (D + 1)) * W]; };
  auto row_g = [&](int a) { return &gram[static_cast<size_t>(a % D) * N]; };
  std::fill(row_a(0), row_a(0) + W, 0.0);
  std::iota(row_s(0), row_s(0) + W, 0);

  for (int i = 1; i <= n1; ++i) {
    Eigen::Map<VectorXd>(row_g(i - 1), N).noalias() = alpha * (q2 * q1.row(i - 1).transpose());
    double* Ai = row_a(i);
    int* Si = row_s(i);
    std::fill(Ai, Ai + W, kInf);
    for (const DpStep& st : steps) {
      const int k = i - st.di;
      if (k < 0 || st.dj > N) continue;
      const double* Ak = row_a(k);
      const int* Sk = row_s(k);
      std::fill(cross.begin() + st.dj, cross.end(), 0.0);
      for (const CellCrossing& cell : st.cells) {
        const double* g = row_g(k + cell.da) + cell.db - st.dj;
        for (int j = st.dj; j <= N; ++j) cross[static_cast<size_t>(j)] += cell.length * g[j];
      }
      const double c = std::sqrt((st.dj * h2) / (st.di * h1));
      const double s1 = prefix1[i] - prefix1[k], coef = 2.0 * c * h1;
      for (int j = st.dj; j <= N; ++j) {
        double e = std::max(s1 + (prefix2[static_cast<size_t>(j)] - prefix2[static_cast<size_t>(j - st.dj)]) -
                                coef * cross[static_cast<size_t>(j)],
                            0.0);
        const double cand = Ak[j - st.dj] + e;
        if (cand < Ai[j]) {
          Ai[j] = cand;
          Si[j] = Sk[j - st.dj];
        }
      }
    }
  }
  OpenRow out;
  out.energy.assign(row_a(n1), row_a(n1) + W);
  out.start.assign(row_s(n1), row_s(n1) + W);
  return out;
}

struct Window {
  int start, end;  // segment nodes of the recording: samples start..end, end > start
  double energy;  // the score (smaller = better)
};

bool overlaps(int a0, int a1, int b0, int b1) { return a0 < b1 && b0 < a1; }  // [a0,a1) vs [b0,b1)

}  // namespace

curve::DiscreteCurve cut_window(const curve::DiscreteCurve& c, int start, int end) {
  if (!(0 <= start && start + 2 <= end && end <= c.size()))
    throw InvalidArgument("window [" + std::to_string(start) + ", " + std::to_string(end) + ") of a curve with " +
                          std::to_string(c.size()) + " samples: needs 0 <= start, start + 2 <= end <= samples");
  const VectorXd& g = c.grid();
  const double s0 = g[start], span = g[end - 1] - s0;
  VectorXd grid(end - start);
  for (int k = start; k < end; ++k) grid[k - start] = (g[k] - s0) / span;
  grid[0] = 0.0;
  grid[grid.size() - 1] = 1.0;
  // A uniform window gets the grid a clip of its frames has, to the bit: the rescaled one differs
  // in the last bits, which can tip the DP between near-tied warps (an exact copy came out at
  // 3.8e-9 instead of `distances`' 2.9e-14).
  if (is_uniform(grid)) grid = curve::uniform_grid(end - start);
  std::vector<lie::ProductElement> points(c.points().begin() + start, c.points().begin() + end);
  return curve::DiscreteCurve::from_trusted(c.group(), std::move(grid), std::move(points));
}

curve::DiscreteCurve viewed(const CurveView& view, const curve::DiscreteCurve& c) { return view ? view(c) : c; }

curve::DiscreteCurve compared_curve(const curve::DiscreteCurve& c, const SubsequenceOptions& options) {
  curve::DiscreteCurve v = viewed(options.compared_as, c);
  if (!options.unit_length) return v;
  const srvt::Srvt q = srvt::srvt(v, options.alignment.srvt);
  double length = 0.0;
  for (Eigen::Index k = 0; k < q.q.rows(); ++k) length += (q.grid[k + 1] - q.grid[k]) * q.q.row(k).squaredNorm();
  if (!(length > kNoMotionSrvtLength)) throw InvalidArgument("unit-length rescaling: the curve does not move");
  return srvt::unit_length_curve(v, options.alignment.srvt);
}

std::vector<SubsequenceMatch> search_subsequence(const curve::DiscreteCurve& query,
                                                 const curve::DiscreteCurve& recording,
                                                 const SubsequenceOptions& options) {
  const DpOptions& dp = options.alignment.dp;
  const std::vector<DpStep> steps = checked_steps_of_depth(dp.depth, dp.max_table_bytes);
  if (options.top < 1) throw InvalidArgument("search: top must be >= 1, got " + std::to_string(options.top));
  if (options.extra_candidates < 0 || options.refinements < 0)
    throw InvalidArgument("search: extra_candidates and refinements must be >= 0");
  if (options.threads < 0) throw InvalidArgument("search: threads must be >= 0 (0 = every core), got " + std::to_string(options.threads));
  if (query.group() != recording.group())
    throw DimensionMismatch("search: a query in " + query.group().name() + " and a recording in " +
                            recording.group().name());
  if (!is_uniform(query.grid()) || !is_uniform(recording.grid()))
    throw InvalidArgument("search: query and recording must be sampled on uniform grids");
  const int n1 = query.segments(), N2 = recording.segments();
  if (static_cast<long>(N2) * dp.depth < n1)
    throw InvalidArgument("search: a recording of " + std::to_string(N2 + 1) + " samples is too short for a query of " +
                          std::to_string(n1 + 1) + " samples at depth " + std::to_string(dp.depth) +
                          " (a window may be at most depth times shorter than the query)");

  const srvt::SrvtOptions& so = options.alignment.srvt;
  const PreparedCurve pq = prepare_curve(compared_curve(query, options), so);
  // The open DP's query: the compared one unless the search sees the curves otherwise.
  const RowMatrix q1 = [&]() -> RowMatrix {
    if (!options.searched_as) return pq.q.q;
    const curve::DiscreteCurve searched = options.searched_as(query);
    return srvt::srvt(options.unit_length ? srvt::unit_length_curve(searched, so) : searched, so).q;
  }();
  const RowMatrix q2 = srvt::srvt(viewed(options.searched_as, recording), so).q;
  const double h2 = 1.0 / N2;
  std::vector<double> P(static_cast<size_t>(N2) + 1, 0.0);  // prefix of ||q2||^2 h2
  for (int b = 0; b < N2; ++b) P[static_cast<size_t>(b) + 1] = P[static_cast<size_t>(b)] + h2 * q2.row(b).squaredNorm();
  const auto length = [&](int a, int b) { return P[static_cast<size_t>(b)] - P[static_cast<size_t>(a)]; };

  // Scores of windows (smaller = better). Raw: the squared-L2 open-DP energy E. Unit length:
  // the path term int |q2|^2 of a window does not depend on the path, so with
  // C = max_path int sqrt(phi') <q1, q2 o phi> and L = ||q_window||^2 the unit-length energy is
  // |q1|^2 + 1 - 2 C / sqrt(L); an open DP with q2 scaled by alpha returns for each end
  // E = |q1|^2 + alpha^2 L - 2 alpha C of its best start, so C and the score -C/sqrt(L) follow.
  const double q1_norm2 = [&] {
    double t = 0.0;
    for (Eigen::Index a = 0; a < q1.rows(); ++a) t += q1.row(a).squaredNorm() / n1;
    return t;
  }();
  const auto score = [&](int a, int b, double energy, double alpha) {
    if (!options.unit_length) return energy;
    const double L = length(a, b);
    if (!(L > kNoMotionSrvtLength)) return kInf;
    const double C = (q1_norm2 + alpha * alpha * L - energy) / (2.0 * alpha);
    return -C / std::sqrt(L);
  };
  // Passes: alpha = 1 raw; under unit length a geometric ladder of alpha (factor 2) covering
  // 1/sqrt(L) for windows of query/depth to query*depth segments anywhere in the recording
  // (max_alpha max_window (2 alpha C - alpha^2 L) = max_window C^2 / L, so some rung is near every
  // window's own scale).
  std::vector<double> alphas{1.0};
  if (options.unit_length) {
    const int w = std::min(n1, N2);
    double lo = kInf, hi = 0.0;
    for (int b = 0; b + w <= N2; ++b) {
      const double L = length(b, b + w);
      if (L > kNoMotionSrvtLength) lo = std::min(lo, L), hi = std::max(hi, L);
    }
    if (!(hi > kNoMotionSrvtLength)) throw InvalidArgument("search: the recording does not move (unit-length rescaling impossible)");
    lo = std::max(lo, hi * 1e-4);
    const double a_min = 1.0 / std::sqrt(hi * dp.depth), a_max = 1.0 / std::sqrt(lo / dp.depth);
    const int rungs = std::min(12, 1 + static_cast<int>(std::ceil(std::log2(a_max / a_min))));
    alphas.clear();
    for (int r = 0; r < rungs; ++r) alphas.push_back(a_min * std::pow(a_max / a_min, rungs == 1 ? 0.0 : r / (rungs - 1.0)));
  }
  // The rungs' DPs in parallel; their rows are combined in rung order, as one after the other.
  std::vector<OpenRow> rows(alphas.size());
  std::mutex progress_mutex;
  int rungs_done = 0;
  parallel_for(alphas.size(), options.threads, [&](size_t r) {
    rows[r] = open_dp(q1, q2, alphas[r], h2, dp, steps);
    if (!options.progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    options.progress("open DP " + std::to_string(++rungs_done) + " of " + std::to_string(alphas.size()));
  });
  std::vector<Window> best(static_cast<size_t>(N2) + 1, Window{0, 0, kInf});  // per end node, energy = score
  for (size_t r = 0; r < alphas.size(); ++r) {
    const double alpha = alphas[r];
    const OpenRow row = std::move(rows[r]);
    for (int j = 1; j <= N2; ++j) {
      const double e = row.energy[static_cast<size_t>(j)];
      if (!std::isfinite(e)) continue;
      const int a = row.start[static_cast<size_t>(j)];
      const double sc = score(a, j, e, alpha);
      if (sc < best[static_cast<size_t>(j)].energy) best[static_cast<size_t>(j)] = {a, j, sc};
    }
  }
  std::vector<Window> order;
  for (const Window& w : best)
    if (std::isfinite(w.energy)) order.push_back(w);
  std::stable_sort(order.begin(), order.end(), [](const Window& x, const Window& y) { return x.energy < y.energy; });

  // Refinement under unit length (Dinkelbach): alpha = C / L of the window maximises
  // 2 alpha C - alpha^2 L, so the best window of the open DP around it at that alpha has a score at
  // least as good; repeat until the window stops moving.
  const auto refine = [&](Window win) {
    for (int pass = 0; pass < options.refinements; ++pass) {
      const double L = length(win.start, win.end), C = -win.energy * std::sqrt(L);
      if (!(L > 0.0) || !(C > 0.0)) break;
      const double alpha = C / L;
      const int m = win.end - win.start;
      const int r0 = std::max(0, win.start - m), r1 = std::min(N2, win.end + m);
      const OpenRow row = open_dp(q1, q2.middleRows(r0, r1 - r0), alpha, h2, dp, steps);
      Window next = win;
      for (int j = 1; j <= r1 - r0; ++j) {
        const double e = row.energy[static_cast<size_t>(j)];
        if (!std::isfinite(e)) continue;
        const int a = r0 + row.start[static_cast<size_t>(j)];
        const double sc = score(a, r0 + j, e, alpha);
        if (sc < next.energy) next = {a, r0 + j, sc};
      }
      const bool same = next.start == win.start && next.end == win.end;
      win = next;
      if (same) break;
    }
    return win;
  };

  // In 64 bits: top near INT_MAX plus the extra candidates overflowed int (a negative `wanted`
  // returned no window at all).
  const long long wanted = static_cast<long long>(options.top) + options.extra_candidates;
  std::vector<Window> tried;  // candidate windows as first found (segment nodes)
  std::vector<SubsequenceMatch> accepted;
  const auto hits = [&](const Window& w, const std::vector<Window>& first_found) {
    for (const Window& t : first_found)
      if (overlaps(w.start, w.end + 1, t.start, t.end + 1)) return true;
    for (const SubsequenceMatch& m : accepted)
      if (overlaps(w.start, w.end + 1, m.start, m.end)) return true;
    return false;
  };
  // A candidate's refinement and its window's pairwise alignment depend on the candidate alone,
  // so the next ones no window so far excludes are evaluated together (options.threads) and
  // taken or dropped below in order, as one after the other; errors are thrown where the serial
  // loop meets them.
  struct Evaluated {
    Window win{0, 0, kInf};  // refined under unit length
    std::exception_ptr refine_error, align_error;
    std::optional<Alignment> al;
  };
  const auto evaluate = [&](Window win) {
    Evaluated out;
    try {
      out.win = options.unit_length ? refine(win) : win;
    } catch (...) {
      out.refine_error = std::current_exception();
      return out;
    }
    if (options.unit_length && !(length(out.win.start, out.win.end) > kNoMotionSrvtLength)) return out;
    try {
      out.al = align_prepared(
          pq, prepare_curve(compared_curve(cut_window(recording, out.win.start, out.win.end + 1), options), so),
          options.alignment);
    } catch (...) {
      out.align_error = std::current_exception();
    }
    return out;
  };
  std::map<size_t, Evaluated> evaluated;  // by index in `order`
  const long long batch = options.threads == 0 ? wanted : options.threads;
  for (size_t i = 0; i < order.size(); ++i) {
    if (static_cast<long long>(accepted.size()) >= wanted) break;
    if (hits(order[i], tried)) continue;
    if (!evaluated.count(i)) {
      std::vector<size_t> picks{i};
      std::vector<Window> first_found = tried;
      first_found.push_back(order[i]);
      for (size_t k = i + 1; k < order.size() && static_cast<long long>(picks.size()) < batch &&
                             static_cast<long long>(accepted.size() + picks.size()) < wanted;
           ++k)
        if (!hits(order[k], first_found)) picks.push_back(k), first_found.push_back(order[k]);
      std::vector<Evaluated> done(picks.size());
      parallel_for(picks.size(), options.threads, [&](size_t p) { done[p] = evaluate(order[picks[p]]); });
      for (size_t p = 0; p < picks.size(); ++p) evaluated.emplace(picks[p], std::move(done[p]));
    }
    tried.push_back(order[i]);
    const Evaluated& ev = evaluated.at(i);
    if (ev.refine_error) std::rethrow_exception(ev.refine_error);
    const Window& win = ev.win;
    if (options.unit_length) {
      bool clash = false;
      for (const SubsequenceMatch& m : accepted) clash = clash || overlaps(win.start, win.end + 1, m.start, m.end);
      if (clash) continue;
    }
    if (options.unit_length && !(length(win.start, win.end) > kNoMotionSrvtLength)) continue;  // a window that does not move
    if (ev.align_error) std::rethrow_exception(ev.align_error);
    accepted.push_back({win.start, win.end + 1, ev.al->distance, win.energy, ev.al->grid, ev.al->phi});
  }
  std::stable_sort(accepted.begin(), accepted.end(),
                   [](const SubsequenceMatch& a, const SubsequenceMatch& b) { return a.distance < b.distance; });
  if (static_cast<int>(accepted.size()) > options.top) accepted.resize(static_cast<size_t>(options.top));
  return accepted;
}

}  // namespace lieshape::align
