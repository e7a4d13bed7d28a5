#include "align/multires_dp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "align/banded_dp.hpp"
#include "align/dp_corridor.hpp"
#include "core/error.hpp"
#include "core/user_text.hpp"

namespace lieshape::align {

namespace {

thread_local MultiresStats g_stats;

// L2 projection of the piecewise-constant rows of q (n segments on i / n) onto m uniform segments.
RowMatrix coarsen(const RowMatrix& q, int m) {
  const int n = static_cast<int>(q.rows());
  RowMatrix out = RowMatrix::Zero(m, q.cols());
  // Work in units of 1 / (n m): fine cell f = [f m, (f+1) m), coarse cell c = [c n, (c+1) n).
  int f = 0;
  for (int c = 0; c < m; ++c) {
    const long long c0 = static_cast<long long>(c) * n, c1 = c0 + n;
    while (f < n && static_cast<long long>(f + 1) * m <= c0) ++f;
    for (int g = f; g < n; ++g) {
      const long long f0 = static_cast<long long>(g) * m, f1 = f0 + m;
      if (f0 >= c1) break;
      const long long overlap = std::min(c1, f1) - std::max(c0, f0);
      if (overlap > 0) out.row(c) += (static_cast<double>(overlap) / n) * q.row(g);
    }
  }
  return out;
}

// ||coarsen(q, ceil(n / 2))||^2 / ||q||^2 (L2 norms on the uniform grids): about 1 for an SRVT
// that is smooth over two samples, 1/2 for white noise; 1 for q = 0.
double retained_energy(const RowMatrix& q) {
  const double fine = q.squaredNorm() / static_cast<double>(q.rows());
  if (!(fine > 0.0) || q.rows() < 2) return 1.0;
  const RowMatrix c = coarsen(q, static_cast<int>((q.rows() + 1) / 2));
  return c.squaredNorm() / static_cast<double>(c.rows()) / fine;
}

struct PathExtent {
  std::vector<int> jmin, jmax;
};

// Columns the coarse path occupies in each fine row (rows i-1..i+1 of each segment's line).
PathExtent project_path(const std::vector<std::array<int, 2>>& coarse, int n1c, int n2c, int n1, int n2) {
  PathExtent e;
  e.jmin.assign(static_cast<size_t>(n1) + 1, std::numeric_limits<int>::max());
  e.jmax.assign(static_cast<size_t>(n1) + 1, std::numeric_limits<int>::min());
  const double sx = static_cast<double>(n1) / n1c, sy = static_cast<double>(n2) / n2c;
  for (size_t p = 0; p + 1 < coarse.size(); ++p) {
    const double x0 = coarse[p][0] * sx, x1 = coarse[p + 1][0] * sx;
    const double y0 = coarse[p][1] * sy, y1 = coarse[p + 1][1] * sy;
    const double slope = (y1 - y0) / (x1 - x0);  // every step has di, dj >= 1
    const int i0 = std::max(0, static_cast<int>(std::floor(x0))), i1 = std::min(n1, static_cast<int>(std::ceil(x1)));
    for (int i = i0; i <= i1; ++i) {
      const double ya = y0 + (std::clamp(i - 1.0, x0, x1) - x0) * slope;
      const double yb = y0 + (std::clamp(i + 1.0, x0, x1) - x0) * slope;
      const size_t r = static_cast<size_t>(i);
      e.jmin[r] = std::min(e.jmin[r], static_cast<int>(std::floor(ya)));
      e.jmax[r] = std::max(e.jmax[r], static_cast<int>(std::ceil(yb)));
    }
  }
  return e;
}

// Adds to `e` the fine rows and columns of the coarse corridor's nodes (as project_path does for
// a path's nodes: the rows i - 1 .. i + 1 of coarse row i, scaled).
void add_corridor(PathExtent& e, const DpCorridor& c, int n1c, int n2c, int n1, int n2) {
  const double sx = static_cast<double>(n1) / n1c, sy = static_cast<double>(n2) / n2c;
  for (int i = 0; i <= n1c; ++i) {
    const size_t r = static_cast<size_t>(i);
    if (c.jmin[r] > c.jmax[r]) continue;
    const int jlo = std::max(0, static_cast<int>(std::floor((c.jmin[r] - 1) * sy)));
    const int jhi = std::min(n2, static_cast<int>(std::ceil((c.jmax[r] + 1) * sy)));
    const int i0 = std::max(0, static_cast<int>(std::floor((i - 1) * sx)));
    const int i1 = std::min(n1, static_cast<int>(std::ceil((i + 1) * sx)));
    for (int f = i0; f <= i1; ++f) {
      e.jmin[static_cast<size_t>(f)] = std::min(e.jmin[static_cast<size_t>(f)], jlo);
      e.jmax[static_cast<size_t>(f)] = std::max(e.jmax[static_cast<size_t>(f)], jhi);
    }
  }
}

DpBand make_band(const PathExtent& e, const std::vector<int>& radius, int n1, int n2) {
  DpBand b;
  b.lo.resize(static_cast<size_t>(n1) + 1);
  b.hi.resize(static_cast<size_t>(n1) + 1);
  for (int i = 0; i <= n1; ++i) {
    const size_t r = static_cast<size_t>(i);
    const int jmin = e.jmin[r] == std::numeric_limits<int>::max() ? 0 : e.jmin[r];
    const int jmax = e.jmax[r] == std::numeric_limits<int>::min() ? n2 : e.jmax[r];
    b.lo[r] = std::clamp(jmin - radius[r], 0, n2);
    b.hi[r] = std::clamp(jmax + radius[r], 0, n2);
  }
  b.lo[0] = 0;
  b.hi[static_cast<size_t>(n1)] = n2;
  for (int i = n1 - 1; i >= 0; --i) b.lo[static_cast<size_t>(i)] = std::min(b.lo[static_cast<size_t>(i)], b.lo[static_cast<size_t>(i) + 1]);
  for (int i = 1; i <= n1; ++i) b.hi[static_cast<size_t>(i)] = std::max(b.hi[static_cast<size_t>(i)], b.hi[static_cast<size_t>(i) - 1]);
  for (int i = 0; i <= n1; ++i) b.hi[static_cast<size_t>(i)] = std::max(b.hi[static_cast<size_t>(i)], b.lo[static_cast<size_t>(i)]);
  return b;
}

// Rows whose path node comes within `margin` of an edge of the band that is not the grid boundary.
std::vector<int> touching_rows(const std::vector<std::array<int, 2>>& path, const DpBand& b, int n2, int margin) {
  std::vector<int> rows;
  for (const auto& node : path) {
    const size_t r = static_cast<size_t>(node[0]);
    const bool low = b.lo[r] > 0 && node[1] - b.lo[r] < margin;
    const bool high = b.hi[r] < n2 && b.hi[r] - node[1] < margin;
    if (low || high) rows.push_back(node[0]);
  }
  return rows;
}

}  // namespace

void MultiresOptions::validate() const {
  if (radius < 1) throw InvalidArgument("multires radius must be >= 1, got " + std::to_string(radius));
  if (coarsest < 2) throw InvalidArgument("multires coarsest must be >= 2, got " + std::to_string(coarsest));
  if (exact_below < 0) throw InvalidArgument("multires exact_below must be >= 0, got " + std::to_string(exact_below));
  if (margin < 0) throw InvalidArgument("multires margin must be >= 0, got " + std::to_string(margin));
  if (full_below < 0) throw InvalidArgument("multires full_below must be >= 0, got " + std::to_string(full_below));
  if (!(rough_below >= 0.0 && rough_below <= 1.0))
    throw InvalidArgument("multires rough_below must be in [0, 1], got " + format_number(rough_below));
  if (max_doublings < 0)
    throw InvalidArgument("multires max_doublings must be >= 0, got " + std::to_string(max_doublings));
  if (!(converged >= 0.0 && converged < 1.0))
    throw InvalidArgument("multires converged must be in [0, 1), got " + format_number(converged));
  if (max_widenings < 0)
    throw InvalidArgument("multires max_widenings must be >= 0, got " + std::to_string(max_widenings));
  if (polish_radius < 0)
    throw InvalidArgument("multires polish_radius must be >= 0, got " + std::to_string(polish_radius));
  if (!(slack >= 0.0 && slack <= 1.0))
    throw InvalidArgument("multires slack must be in [0, 1], got " + format_number(slack));
}

const MultiresStats& last_multires_stats() { return g_stats; }

std::string identity(const MultiresOptions& mr) {
  return "radius=" + std::to_string(mr.radius) + ",coarsest=" + std::to_string(mr.coarsest) +
         ",exact_below=" + std::to_string(mr.exact_below) + ",full_below=" + std::to_string(mr.full_below) +
         ",margin=" + std::to_string(mr.margin) + ",max_widenings=" + std::to_string(mr.max_widenings) +
         ",precision=" + (mr.precision == DpPrecision::Single ? "single" : "double") +
         ",polish_radius=" + std::to_string(mr.polish_radius) + ",slack=" + format_number(mr.slack) +
         ",max_doublings=" + std::to_string(mr.max_doublings) + ",converged=" + format_number(mr.converged) +
         ",rough_below=" + format_number(mr.rough_below);
}

DpSolution solve_dp_multires(const srvt::Srvt& q1, const srvt::Srvt& q2, const DpOptions& options,
                             const MultiresOptions& mr) {
  mr.validate();
  g_stats = {};
  const std::vector<DpStep> steps = checked_dp_steps(q1, q2, options);
  const int n1 = static_cast<int>(q1.q.rows()), n2 = static_cast<int>(q2.q.rows());
  const bool uniform = is_uniform_grid(q1.grid) && is_uniform_grid(q2.grid);
  const bool merge = options.thesis_quirks && (q1.grid.size() != q2.grid.size() || q1.grid != q2.grid);
  if (!uniform || merge || std::max(n1, n2) <= mr.exact_below) {
    g_stats.levels = 1;
    return solve_dp(q1, q2, options);
  }
  const std::string what = "between curves of " + std::to_string(n1 + 1) + " and " + std::to_string(n2 + 1) + " samples";

  // 1. The pyramid (level 0 = the inputs, not copied), down to a level that fits one full-band
  // search: at most `coarsest` segments (unless the pair is within full_below), and tables within
  // the limit (a lower --max-table-mib coarsens further instead of refusing the pair).
  // Bytes of one full-band search of m1 x m2 segments (what step 2 allocates).
  const auto full_band_bytes = [&](int m1, int m2) {
    return dp_table_bytes(DpBand::full(m1, m2), m2, options.depth, q1.q.cols(), false, mr.precision);
  };
  std::vector<RowMatrix> p1, p2;
  // A rough curve (white-noise-like SRVT: a random walk, jumps between still stretches) loses
  // much of its energy to the first halving, and its coarse optimum says little about the fine
  // one: such a pair is searched over its full band, like a short one, where that fits.
  const bool longer = std::max(n1, n2) > mr.full_below;
  if (longer) g_stats.retained = std::min(retained_energy(q1.q), retained_energy(q2.q));
  const bool full =
      !longer || (g_stats.retained < mr.rough_below && full_band_bytes(n1, n2) <= options.max_table_bytes);
  g_stats.rough_full_band = full && longer;
  {
    int m1 = n1, m2 = n2;
    const RowMatrix* a = &q1.q;
    const RowMatrix* b = &q2.q;
    while ((std::max(m1, m2) > mr.coarsest && !full) || full_band_bytes(m1, m2) > options.max_table_bytes) {
      const int c1 = (m1 + 1) / 2, c2 = (m2 + 1) / 2;
      if (c2 > options.depth * c1 || c1 > options.depth * c2 || std::min(c1, c2) < 1) break;
      if (c1 == m1 && c2 == m2) break;  // one segment each: nothing left to halve (the solve below reports the limit)
      p1.push_back(coarsen(*a, c1));
      p2.push_back(coarsen(*b, c2));
      a = &p1.back();
      b = &p2.back();
      m1 = c1;
      m2 = c2;
    }
  }
  const int levels = static_cast<int>(p1.size()) + 1;
  g_stats.levels = levels;
  const auto level_q = [&](int L, int which) -> const RowMatrix& {
    if (L == 0) return which == 1 ? q1.q : q2.q;
    return which == 1 ? p1[static_cast<size_t>(L - 1)] : p2[static_cast<size_t>(L - 1)];
  };

  // 2. The coarsest level, over its full band.
  int L = levels - 1;
  {
    const RowMatrix& a = level_q(L, 1);
    const RowMatrix& b = level_q(L, 2);
    const DpBand full = DpBand::full(static_cast<int>(a.rows()), static_cast<int>(b.rows()));
    const std::string at = what + " (coarsest level)";
    BandedSolution s;
    // The near-optimal nodes of a coarsest level that has a finer one, passed to it with the path
    // (kept in the resolver's tables, which are freed before refining).
    std::optional<DpCorridor> corridor;
    if (mr.slack > 0.0 && levels > 1) {
      BandedResolver coarsest(a, b, options, steps, at, mr.precision);
      g_stats.peak_table_bytes = coarsest.table_bytes(full);
      s = coarsest.solve(full);
      if (!s.path.empty()) corridor = near_optimal_corridor(a, b, options, steps, full, coarsest, mr.slack, what, mr.precision);
      if (corridor) {
        g_stats.corridors = 1;
        g_stats.peak_table_bytes += corridor_bytes(full, static_cast<int>(b.rows()), options, a.cols(), mr.precision);
      }
    } else {
      g_stats.peak_table_bytes = full_band_bytes(static_cast<int>(a.rows()), static_cast<int>(b.rows()));
      s = solve_banded(a, b, options, steps, full, at, nullptr, mr.precision);
    }
    if (s.path.empty()) throw InvalidArgument("DP " + what + " found no admissible path at its coarsest level");
    std::vector<std::array<int, 2>> path = std::move(s.path);
    double energy = s.energy;

    // 3.-4. Refine level by level.
    for (L = levels - 2; L >= 0; --L) {
      const RowMatrix& fa = level_q(L, 1);
      const RowMatrix& fb = level_q(L, 2);
      const int f1 = static_cast<int>(fa.rows()), f2 = static_cast<int>(fb.rows());
      const int c1 = static_cast<int>(level_q(L + 1, 1).rows()), c2 = static_cast<int>(level_q(L + 1, 2).rows());
      PathExtent extent = project_path(path, c1, c2, f1, f2);
      std::vector<int> radius(static_cast<size_t>(f1) + 1, mr.radius);
      if (corridor) {
        // The corridor's band, unless its tables exceed the limit (then the path's alone).
        PathExtent wide = extent;
        add_corridor(wide, *corridor, c1, c2, f1, f2);
        if (dp_table_bytes(make_band(wide, radius, f1, f2), f2, options.depth, fa.cols(), false, mr.precision) <=
            options.max_table_bytes)
          extent = std::move(wide);
        corridor.reset();  // the coarsest level's, for the next level only
      }
      BandedSolution best;
      BandedResolver resolver(fa, fb, options, steps, what, mr.precision);
      for (int round = 0;; ++round) {
        const DpBand band = make_band(extent, radius, f1, f2);
        g_stats.peak_table_bytes = std::max(g_stats.peak_table_bytes, resolver.table_bytes(band));
        if (L == 0) g_stats.finest_nodes = band.nodes();
        best = resolver.solve(band);
        std::vector<int> touch;
        if (best.path.empty()) {
          // No path inside the band (cannot happen for radius >= depth; be safe): widen everywhere.
          for (int i = 0; i <= f1; ++i) touch.push_back(i);
        } else {
          touch = touching_rows(best.path, band, f2, mr.margin);
        }
        if (touch.empty() || round >= mr.max_widenings) break;
        ++g_stats.widenings;
        std::vector<int> widened = radius;
        for (int row : touch) {
          const int reach = 2 * radius[static_cast<size_t>(row)] + options.depth;
          for (int i = std::max(0, row - reach); i <= std::min(f1, row + reach); ++i)
            widened[static_cast<size_t>(i)] = std::max(widened[static_cast<size_t>(i)], 2 * radius[static_cast<size_t>(row)]);
        }
        radius = std::move(widened);
      }
      if (best.path.empty()) throw InvalidArgument("DP " + what + " found no admissible path in the band");
      // 4b. Convergence: the band's radius is doubled everywhere while that lowers the optimum by
      // more than `converged` (relative); a wider band can only lower it.
      for (int round = 0; round < mr.max_doublings; ++round) {
        std::vector<int> doubled = radius;
        for (int& r : doubled) r *= 2;
        const DpBand band = make_band(extent, doubled, f1, f2);
        if (resolver.table_bytes(band) > options.max_table_bytes) break;
        g_stats.peak_table_bytes = std::max(g_stats.peak_table_bytes, resolver.table_bytes(band));
        if (L == 0) g_stats.finest_nodes = band.nodes();
        ++g_stats.doublings;
        BandedSolution wider = resolver.solve(band);
        radius = std::move(doubled);
        const bool better = !wider.path.empty() && wider.energy < best.energy * (1.0 - mr.converged);
        if (!wider.path.empty() && wider.energy <= best.energy) best = std::move(wider);
        if (!better || band.nodes() >= DpBand::full(f1, f2).nodes()) break;
      }
      path = std::move(best.path);
      energy = best.energy;
    }

    // 5. The energy in double, around the path found (which lies in this band, so its double
    // energy bounds the result's from above).
    if (mr.precision != DpPrecision::Double) {
      const DpBand band = DpBand::around(path, mr.polish_radius, n1, n2);
      g_stats.peak_table_bytes = std::max(g_stats.peak_table_bytes, dp_table_bytes(band, n2, options.depth, q1.q.cols()));
      BandedSolution exact = solve_banded(q1.q, q2.q, options, steps, band, what + " (double precision)");
      if (exact.path.empty()) throw std::logic_error("DP " + what + ": the found path left its own band");
      path = std::move(exact.path);
      energy = exact.energy;
    }
    DpSolution sol;
    sol.path = std::move(path);
    sol.energy = energy;
    sol.grid1 = q1.grid;
    sol.grid2 = q2.grid;
    return sol;
  }
}

}  // namespace lieshape::align
