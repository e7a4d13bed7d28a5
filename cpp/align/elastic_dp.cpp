#include "align/elastic_dp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "align/banded_dp.hpp"
#include "align/crossing_walk.hpp"
#include "align/dp_neighbourhood.hpp"
#include "core/error.hpp"
#include "core/user_text.hpp"

namespace lieshape::align {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Piecewise-constant rows of `q` (on `grid`) restricted to the finer grid `fine`.
RowMatrix refine(const RowMatrix& q, const VectorXd& grid, const VectorXd& fine) {
  RowMatrix out(fine.size() - 1, q.cols());
  Eigen::Index a = 0;
  for (Eigen::Index u = 0; u + 1 < fine.size(); ++u) {
    while (a + 1 < q.rows() && grid[a + 1] <= fine[u]) ++a;
    out.row(u) = q.row(a);
  }
  return out;
}

// Everything the recursion needs, computed once per pair.
struct Tables {
  VectorXd s, t;          // grids of q1, q2
  int n1 = 0, n2 = 0;     // segment counts
  RowMatrix gram;         // <q1_a, q2_b>, n1 x n2
  VectorXd norm1, norm2;  // ||q1_a||^2, ||q2_b||^2
  VectorXd prefix1, prefix2;  // prefix sums of ||q||^2 * segment length
};

Tables make_tables(VectorXd s, VectorXd t, const RowMatrix& q1, const RowMatrix& q2) {
  Tables T;
  T.s = std::move(s);
  T.t = std::move(t);
  T.n1 = static_cast<int>(q1.rows());
  T.n2 = static_cast<int>(q2.rows());
  T.gram.noalias() = q1 * q2.transpose();
  T.norm1 = q1.rowwise().squaredNorm();
  T.norm2 = q2.rowwise().squaredNorm();
  T.prefix1 = VectorXd::Zero(T.n1 + 1);
  T.prefix2 = VectorXd::Zero(T.n2 + 1);
  for (int a = 0; a < T.n1; ++a) T.prefix1[a + 1] = T.prefix1[a] + T.norm1[a] * (T.s[a + 1] - T.s[a]);
  for (int b = 0; b < T.n2; ++b) T.prefix2[b + 1] = T.prefix2[b] + T.norm2[b] * (T.t[b + 1] - T.t[b]);
  return T;
}

// Quirk (a): E^2 of a unit diagonal step (k, l) -> (k+1, l+1) with c = sqrt(phi').
double quirk_diagonal_energy2(const Tables& T, int k, int l, double c) {
  const double ds = T.s[k + 1] - T.s[k];
  double e2 = T.norm1[k] + c * c * T.norm2[l] - 2.0 * c * T.gram(k, l);
  if (!(k + 1 == T.n1 && l + 1 == T.n2)) {
    const int a = std::min(k + 1, T.n1 - 1), b = std::min(l + 1, T.n2 - 1);
    e2 += T.norm1[a] + c * c * T.norm2[b] - 2.0 * c * T.gram(a, b);
  }
  return ds * e2;
}

struct Recursion {
  const Tables& T;
  const DpOptions& opt;
  const std::vector<DpStep>& steps;
  std::vector<double> A;       // (n1+1) x (n2+1), row-major
  std::vector<int> parent;     // index into steps, -1 at the start

  Recursion(const Tables& tables, const DpOptions& options, const std::vector<DpStep>& st)
      : T(tables), opt(options), steps(st),
        A(static_cast<size_t>(T.n1 + 1) * (T.n2 + 1), kInf),
        parent(A.size(), -1) {
    A[0] = 0.0;
  }

  double local(double e2) const {
    e2 = std::max(e2, 0.0);
    return opt.energy == DpEnergy::SumOfNorms ? std::sqrt(e2) : e2;
  }

  // Any grids: crossings merged per edge.
  void run_general() {
    const int n1 = T.n1, n2 = T.n2, w = n2 + 1;
    for (int i = 1; i <= n1; ++i) {
      for (size_t si = 0; si < steps.size(); ++si) {
        const DpStep& st = steps[si];
        const int k = i - st.di;
        if (k < 0) continue;
        const double span1 = T.s[i] - T.s[k];
        for (int j = st.dj; j <= n2; ++j) {
          const int l = j - st.dj;
          const double slope = (T.t[j] - T.t[l]) / span1;
          const double c = std::sqrt(slope);
          double e2;
          if (opt.thesis_quirks && st.di == 1 && st.dj == 1) {
            e2 = quirk_diagonal_energy2(T, k, l, c);
          } else {
            double cross = 0.0;
            walk_crossings(
                st.di, st.dj, T.s[k], [&](int a) { return T.s[k + a + 1]; },
                [&](int b) { return b + 1 == st.dj ? T.s[i] : T.s[k] + (T.t[l + b + 1] - T.t[l]) / slope; },
                [&](int a, int b, double length) { cross += T.gram(k + a, l + b) * length; });
            e2 = (T.prefix1[i] - T.prefix1[k]) + (T.prefix2[j] - T.prefix2[l]) - 2.0 * c * cross;
          }
          double e = local(e2);
          if (opt.lambda > 0.0) {
            double psi = 0.0;
            for (int m = k + 1; m <= i; ++m) {
              const double warped = opt.thesis_quirks
                                        ? l + (T.s[m] - k) * st.dj / static_cast<double>(st.di)
                                        : T.t[l] + (T.s[m] - T.s[k]) * slope;
              psi += (warped - T.s[m]) * (warped - T.s[m]);
            }
            e += opt.lambda * psi;
          }
          const size_t at = static_cast<size_t>(i) * w + j;
          const double cand = A[static_cast<size_t>(k) * w + l] + e;
          if (cand < A[at]) {
            A[at] = cand;
            parent[at] = static_cast<int>(si);
          }
        }
      }
    }
  }
};

}  // namespace

bool is_uniform_grid(const VectorXd& grid) {
  const double n = static_cast<double>(grid.size() - 1);
  for (Eigen::Index k = 0; k < grid.size(); ++k)
    if (std::abs(grid[k] - static_cast<double>(k) / n) > 1e-12) return false;
  return true;
}

std::vector<DpStep> checked_dp_steps(const srvt::Srvt& q1, const srvt::Srvt& q2, const DpOptions& options) {
  check_dp_options(options);
  std::vector<DpStep> steps = checked_steps_of_depth(options.depth, options.max_table_bytes);
  if (q1.group != q2.group)
    throw DimensionMismatch("DP between SRVTs in " + q1.group.name() + " and " + q2.group.name());
  if (q1.q.cols() != q2.q.cols() || q1.options.metric.rotation_weight != q2.options.metric.rotation_weight)
    throw DimensionMismatch("DP between SRVTs of different dimension or metric");
  if (!q1.q.allFinite() || !q2.q.allFinite()) throw InvalidArgument("DP input SRVT is not finite");
  const long n1 = q1.q.rows(), n2 = q2.q.rows();
  if (n1 < 1 || n2 < 1) throw InvalidArgument("DP needs curves with at least 2 samples");
  if (n2 > options.depth * n1 || n1 > options.depth * n2)
    throw InvalidArgument("curves with " + std::to_string(n1 + 1) + " and " + std::to_string(n2 + 1) +
                          " samples cannot be aligned at depth " + std::to_string(options.depth) +
                          " (the longer may have at most depth times the other's segments)");
  return steps;
}

DpSolution solve_dp(const srvt::Srvt& q1, const srvt::Srvt& q2, const DpOptions& options) {
  const std::vector<DpStep> steps = checked_dp_steps(q1, q2, options);
  const long n1 = q1.q.rows(), n2 = q2.q.rows();
  const std::string what = "between curves of " + std::to_string(n1 + 1) + " and " + std::to_string(n2 + 1) + " samples";
  const bool merge = options.thesis_quirks && (q1.grid.size() != q2.grid.size() || q1.grid != q2.grid);
  // The banded recursion takes q1 on any grid where no quirk or Psi needs its index (3.28).
  const bool uniform1 = is_uniform_grid(q1.grid);
  const bool banded = uniform1 || (!options.thesis_quirks && options.lambda == 0.0);
  if (!merge && banded && is_uniform_grid(q2.grid)) {
    BandedSolution b = solve_banded(q1.q, q2.q, options, steps, DpBand::full(static_cast<int>(n1), static_cast<int>(n2)),
                                    what, nullptr, DpPrecision::Double, uniform1 ? nullptr : &q1.grid);
    if (b.path.empty()) throw InvalidArgument("DP " + what + " found no admissible path (non-finite energy)");
    DpSolution sol;
    sol.path = std::move(b.path);
    sol.energy = b.energy;
    sol.grid1 = q1.grid;
    sol.grid2 = q2.grid;
    return sol;
  }

  // The general recursion keeps the n1 x n2 Gram matrix, A and parents: check before allocating.
  const double shared = merge ? static_cast<double>(q1.grid.size() + q2.grid.size()) : 0.0;
  const double r1 = merge ? shared : static_cast<double>(n1 + 1), r2 = merge ? shared : static_cast<double>(n2 + 1);
  const double bytes = r1 * r2 * (8.0 + 8.0 + 4.0);
  if (bytes > options.max_table_bytes)
    throw ResourceLimit(
        "DP " + what +
        (merge ? " on the union of their grids (the thesis's quirks merge grids that differ, even in their last bits: " +
                     std::to_string(static_cast<long long>(shared)) + " samples)"
               : std::string(" on non-uniform grids")) +
        " needs " + format_bytes(bytes) + " of tables, above the limit of " + format_bytes(options.max_table_bytes) +
        (merge ? "; give both curves the same grid, or leave out the thesis's quirks"
               : "; resample the curves to fewer samples or a uniform grid"));
  DpSolution sol;
  Tables tables;
  if (merge) {
    // The thesis's create_shared_parameterization: both SRVTs on the union of the grids.
    std::vector<double> u(q1.grid.data(), q1.grid.data() + q1.grid.size());
    u.insert(u.end(), q2.grid.data(), q2.grid.data() + q2.grid.size());
    std::sort(u.begin(), u.end());
    u.erase(std::unique(u.begin(), u.end()), u.end());
    const VectorXd shared_grid = Eigen::Map<VectorXd>(u.data(), static_cast<Eigen::Index>(u.size()));
    tables = make_tables(shared_grid, shared_grid, refine(q1.q, q1.grid, shared_grid), refine(q2.q, q2.grid, shared_grid));
  } else {
    tables = make_tables(q1.grid, q2.grid, q1.q, q2.q);
  }

  Recursion rec(tables, options, steps);
  rec.run_general();

  const int w = tables.n2 + 1;
  const size_t end = static_cast<size_t>(tables.n1) * w + tables.n2;
  if (!std::isfinite(rec.A[end])) throw InvalidArgument("DP found no admissible path (non-finite energy)");
  sol.energy = rec.A[end];
  int i = tables.n1, j = tables.n2;
  sol.path.push_back({i, j});
  while (i > 0 || j > 0) {
    const int si = rec.parent[static_cast<size_t>(i) * w + j];
    i -= steps[static_cast<size_t>(si)].di;
    j -= steps[static_cast<size_t>(si)].dj;
    sol.path.push_back({i, j});
  }
  std::reverse(sol.path.begin(), sol.path.end());
  sol.grid1 = std::move(tables.s);
  sol.grid2 = std::move(tables.t);
  return sol;
}

VectorXd warp_from_path(const DpSolution& solution, const VectorXd& at) {
  VectorXd phi(at.size());
  size_t p = 0;
  for (Eigen::Index m = 0; m < at.size(); ++m) {
    const double x = at[m];
    while (p + 2 < solution.path.size() && solution.grid1[solution.path[p + 1][0]] < x) ++p;
    const double x0 = solution.grid1[solution.path[p][0]], x1 = solution.grid1[solution.path[p + 1][0]];
    const double y0 = solution.grid2[solution.path[p][1]], y1 = solution.grid2[solution.path[p + 1][1]];
    phi[m] = x <= x0 ? y0 : x >= x1 ? y1 : y0 + (x - x0) * (y1 - y0) / (x1 - x0);
  }
  return phi;
}

}  // namespace lieshape::align
