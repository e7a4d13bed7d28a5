#include "align/banded_dp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "core/error.hpp"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__EMSCRIPTEN__)
#include <immintrin.h>
#endif

namespace lieshape::align {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The hot loop of the recursion (one step's local energies into row i), compiled twice on x86-64
// GCC -- AVX2 and baseline -- and picked at load time. No FMA: the sums round as on any target
// (wasm, other CPUs), so results stay bit-identical across machines.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__EMSCRIPTEN__)
#define LIESHAPE_MULTIVERSION __attribute__((target_clones("avx2", "default")))
#else
#define LIESHAPE_MULTIVERSION
#endif

struct StepEnergyArgs {
  int len;                      // nodes j = jlo .. jlo + len - 1
  int cells;                    // crossed cells
  const double* const* gram;    // per cell: Gram row pointer at column jlo - dj + db
  const double* lengths;        // per cell: crossing length
  double s1, cross_coef;        // (3.26): s1 + (p2[j] - p2[j - dj]) - cross_coef * cross
  const double* p2_hi;          // prefix2 + jlo
  const double* p2_lo;          // prefix2 + jlo - dj
  bool sum_of_norms;
  double lambda, alpha0, alpha1, beta;  // Psi (3.28): sum_{r=1..di} (alpha0 + alpha1 l + beta r)^2
  int di, l0;                   // l = l0 + t
};

LIESHAPE_MULTIVERSION
void step_energies(double* __restrict e, const StepEnergyArgs& a) {
  const int len = a.len;
  if (a.cells > 0) {
    {
      const double* __restrict g = a.gram[0];
      const double w = a.lengths[0];
      for (int t = 0; t < len; ++t) e[t] = 0.0 + w * g[t];
    }
    // Up to four cells per pass, summed in cell order as one at a time would.
    int c = 1;
    for (; c + 3 < a.cells; c += 4) {
      const double* __restrict g0 = a.gram[c];
      const double* __restrict g1 = a.gram[c + 1];
      const double* __restrict g2 = a.gram[c + 2];
      const double* __restrict g3 = a.gram[c + 3];
      const double w0 = a.lengths[c], w1 = a.lengths[c + 1], w2 = a.lengths[c + 2], w3 = a.lengths[c + 3];
      for (int t = 0; t < len; ++t) e[t] = (((e[t] + w0 * g0[t]) + w1 * g1[t]) + w2 * g2[t]) + w3 * g3[t];
    }
    for (; c + 1 < a.cells; c += 2) {
      const double* __restrict g0 = a.gram[c];
      const double* __restrict g1 = a.gram[c + 1];
      const double w0 = a.lengths[c], w1 = a.lengths[c + 1];
      for (int t = 0; t < len; ++t) e[t] = (e[t] + w0 * g0[t]) + w1 * g1[t];
    }
    if (c < a.cells) {
      const double* __restrict g = a.gram[c];
      const double w = a.lengths[c];
      for (int t = 0; t < len; ++t) e[t] += w * g[t];
    }
    const double s1 = a.s1, coef = a.cross_coef;
    const double* __restrict hi = a.p2_hi;
    const double* __restrict lo = a.p2_lo;
    for (int t = 0; t < len; ++t) e[t] = s1 + (hi[t] - lo[t]) - coef * e[t];
  }
  if (a.sum_of_norms) {
    for (int t = 0; t < len; ++t) e[t] = std::sqrt(std::max(e[t], 0.0));
  } else {
    for (int t = 0; t < len; ++t) e[t] = std::max(e[t], 0.0);
  }
  if (a.lambda > 0.0) {
    const int n = a.di;
    const double r1 = 0.5 * n * (n + 1.0), r2 = n * (n + 1.0) * (2.0 * n + 1.0) / 6.0;
    for (int t = 0; t < len; ++t) {
      const double alpha = a.alpha0 + a.alpha1 * (a.l0 + t);
      e[t] += a.lambda * (n * alpha * alpha + 2.0 * alpha * a.beta * r1 + a.beta * a.beta * r2);
    }
  }
}

// The relaxation (3.29) of one step into row i: a = min(a, a_prev + e), with the step index kept
// as a double in `best` (exact) and narrowed once per row. Ties keep the earlier step.
void relax_portable(double* __restrict a, double* __restrict best, const double* __restrict a_prev,
                    const double* __restrict e, int len, double step) {
  for (int t = 0; t < len; ++t) {
    const double cand = a_prev[t] + e[t], old = a[t], old_best = best[t];
    const bool better = cand < old;
    a[t] = better ? cand : old;
    best[t] = better ? step : old_best;
  }
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__EMSCRIPTEN__)
// The same with unconditional blends: GCC vectorises the portable loop with masked stores, which
// are slow on AMD (a quarter of W1's time).
__attribute__((target("avx2"))) void relax_avx2(double* __restrict a, double* __restrict best,
                                                const double* __restrict a_prev, const double* __restrict e,
                                                int len, double step) {
  const __m256d s = _mm256_set1_pd(step);
  int t = 0;
  for (; t + 4 <= len; t += 4) {
    const __m256d cand = _mm256_add_pd(_mm256_loadu_pd(a_prev + t), _mm256_loadu_pd(e + t));
    const __m256d old = _mm256_loadu_pd(a + t);
    const __m256d better = _mm256_cmp_pd(cand, old, _CMP_LT_OQ);
    _mm256_storeu_pd(a + t, _mm256_blendv_pd(old, cand, better));
    _mm256_storeu_pd(best + t, _mm256_blendv_pd(_mm256_loadu_pd(best + t), s, better));
  }
  relax_portable(a + t, best + t, a_prev + t, e + t, len - t, step);
}

void relax(double* a, double* best, const double* a_prev, const double* e, int len, double step) {
  static const bool avx2 = __builtin_cpu_supports("avx2");
  (avx2 ? relax_avx2 : relax_portable)(a, best, a_prev, e, len, step);
}
#else
void relax(double* a, double* best, const double* a_prev, const double* e, int len, double step) {
  relax_portable(a, best, a_prev, e, len, step);
}
#endif

bool uses_wide_parents(size_t steps) { return steps >= std::numeric_limits<std::uint16_t>::max(); }

// The Gram columns row a needs: b in [glo(a), ghi(a)) (see the derivation in solve_banded).
struct GramRange {
  int lo, hi;
};
GramRange gram_range(const DpBand& band, int a, int n2, int depth) {
  const int n1 = band.rows();
  const int lo = band.lo[static_cast<size_t>(std::max(0, a - depth + 1))];
  const int hi = std::min(n2, band.hi[static_cast<size_t>(std::min(n1, a + depth))] + 1);
  return {lo, std::max(lo, hi)};
}

struct Widths {
  int a = 0, gram = 0;
};
Widths band_widths(const DpBand& band, int n2, int depth) {
  Widths w;
  const int n1 = band.rows();
  for (int i = 0; i <= n1; ++i) {
    w.a = std::max(w.a, band.hi[static_cast<size_t>(i)] - band.lo[static_cast<size_t>(i)] + 1);
    if (i < n1) {
      const GramRange g = gram_range(band, i, n2, depth);
      w.gram = std::max(w.gram, g.hi - g.lo);
    }
  }
  return w;
}

template <class Parent>
struct BandedRecursion {
  const RowMatrix& q1;
  const RowMatrix& q2;
  const DpOptions& opt;
  const std::vector<DpStep>& steps;
  DpBand band;
  bool all_rows;                // A of every band node (resumable), else a ring of depth + 1 rows
  int n1, n2, depth, ring;
  Widths widths;
  std::vector<size_t> offset;   // node offset of row i (parents, and A when all_rows)
  std::vector<Parent> parent;   // step index per band node; kNone at unreachable nodes
  std::vector<double> a_store, g_ring, energy, best;
  std::vector<int> g_lo;        // gram column origin per ring slot
  std::vector<const double*> cell_rows;
  std::vector<double> cell_lengths;
  std::vector<double> step_c;             // per step: c = sqrt(phi') of (3.26)
  std::vector<const double*> row_gram;    // per row i: Gram row i - d at index d = 1..depth
  const DpObserver* observer = nullptr;
  VectorXd norm1, norm2, prefix1, prefix2;
  static constexpr Parent kNone = std::numeric_limits<Parent>::max();

  BandedRecursion(const RowMatrix& a, const RowMatrix& b, const DpOptions& o, const std::vector<DpStep>& st,
                  bool keep_all_rows)
      : q1(a), q2(b), opt(o), steps(st), all_rows(keep_all_rows), n1(static_cast<int>(a.rows())),
        n2(static_cast<int>(b.rows())), depth(o.depth), ring(o.depth + 1) {
    offset.assign(static_cast<size_t>(n1) + 2, 0);
    size_t max_cells = 0;
    for (const DpStep& step : steps) max_cells = std::max(max_cells, step.cells.size());
    cell_rows.assign(max_cells, nullptr);
    cell_lengths.assign(max_cells, 0.0);
    row_gram.assign(static_cast<size_t>(depth) + 1, nullptr);
    step_c.resize(steps.size());
    for (size_t si = 0; si < steps.size(); ++si)
      step_c[si] = std::sqrt((steps[si].dj * (1.0 / n2)) / (steps[si].di * (1.0 / n1)));
    norm1 = q1.rowwise().squaredNorm();
    norm2 = q2.rowwise().squaredNorm();
    prefix1 = VectorXd::Zero(n1 + 1);
    prefix2 = VectorXd::Zero(n2 + 1);
    const double h1 = 1.0 / n1, h2 = 1.0 / n2;
    for (int r = 0; r < n1; ++r) prefix1[r + 1] = prefix1[r] + norm1[r] * h1;
    for (int r = 0; r < n2; ++r) prefix2[r + 1] = prefix2[r] + norm2[r] * h2;
  }

  // Lays the tables out for `bd`. With all_rows, rows below `keep` (whose band rows are
  // unchanged) keep their A and parents.
  void layout(const DpBand& bd, int keep) {
    band = bd;
    widths = band_widths(band, n2, depth);
    for (int i = keep; i <= n1; ++i)
      offset[static_cast<size_t>(i) + 1] =
          offset[static_cast<size_t>(i)] + static_cast<size_t>(band.hi[static_cast<size_t>(i)] - band.lo[static_cast<size_t>(i)] + 1);
    parent.resize(offset.back());
    if (all_rows) a_store.resize(offset.back());
    else a_store.assign(static_cast<size_t>(ring) * static_cast<size_t>(widths.a), kInf);
    g_ring.assign(static_cast<size_t>(ring) * static_cast<size_t>(std::max(1, widths.gram)), 0.0);
    g_lo.assign(static_cast<size_t>(ring), 0);
    energy.assign(static_cast<size_t>(widths.a), 0.0);
    best.assign(static_cast<size_t>(widths.a), 0.0);
  }

  // Row i of A, index 0 at column band.lo[i].
  double* a_row(int i) {
    return all_rows ? &a_store[offset[static_cast<size_t>(i)]]
                    : &a_store[static_cast<size_t>(i % ring) * static_cast<size_t>(widths.a)];
  }
  // Gram row a, indexed by the absolute column b.
  const double* g_row(int a) const {
    const size_t slot = static_cast<size_t>(a % ring);
    return &g_ring[slot * static_cast<size_t>(widths.gram)] - g_lo[slot];
  }
  void compute_gram_row(int a) {
    const GramRange g = gram_range(band, a, n2, depth);
    const size_t slot = static_cast<size_t>(a % ring);
    g_lo[slot] = g.lo;
    if (g.hi <= g.lo) return;
    Eigen::Map<VectorXd> out(&g_ring[slot * static_cast<size_t>(widths.gram)], g.hi - g.lo);
    out.noalias() = q2.middleRows(g.lo, g.hi - g.lo) * q1.row(a).transpose();
  }
  double gram(int a, int b) const { return g_row(a)[b]; }

  // Quirk (a): E^2 of a unit diagonal step (k, l) -> (k+1, l+1) with c = sqrt(phi').
  double quirk_diagonal_energy2(int k, int l, double c) const {
    const double ds = 1.0 / n1;
    double e2 = norm1[k] + c * c * norm2[l] - 2.0 * c * gram(k, l);
    if (!(k + 1 == n1 && l + 1 == n2)) {
      const int a = std::min(k + 1, n1 - 1), b = std::min(l + 1, n2 - 1);
      e2 += norm1[a] + c * c * norm2[b] - 2.0 * c * gram(a, b);
    }
    return ds * e2;
  }

  // Rows from..n1 of the recursion (rows below `from` must hold this band's values).
  void run(int from) {
    const double h1 = 1.0 / n1, h2 = 1.0 / n2;
    if (from == 0) {
      double* a0 = a_row(0);
      std::fill(a0, a0 + (band.hi[0] + 1), kInf);
      a0[0] = 0.0;  // lo[0] = 0: node (0, 0)
      std::fill(parent.begin(), parent.begin() + static_cast<std::ptrdiff_t>(offset[1]), kNone);
      compute_gram_row(0);
      from = 1;
    } else {
      for (int a = std::max(0, from - depth); a < std::min(from, n1); ++a) compute_gram_row(a);
    }
    for (int i = from; i <= n1; ++i) {
      if (i < n1) compute_gram_row(i);
      const int lo_i = band.lo[static_cast<size_t>(i)], hi_i = band.hi[static_cast<size_t>(i)];
      double* Ai = a_row(i) - lo_i;
      std::fill(Ai + lo_i, Ai + hi_i + 1, kInf);
      double* Bi = best.data() - lo_i;
      std::fill(Bi + lo_i, Bi + hi_i + 1, static_cast<double>(kNone));
      for (int d = 1; d <= std::min(depth, i); ++d) row_gram[static_cast<size_t>(d)] = g_row(i - d);
      for (size_t si = 0; si < steps.size(); ++si) {
        const DpStep& st = steps[si];
        const int k = i - st.di;
        if (k < 0) continue;
        const int lo_k = band.lo[static_cast<size_t>(k)], hi_k = band.hi[static_cast<size_t>(k)];
        const int jlo = std::max(lo_i, lo_k + st.dj), jhi = std::min(hi_i, hi_k + st.dj);
        if (jlo > jhi) continue;
        const int len = jhi - jlo + 1;
        const double* Ak = a_row(k) - lo_k;
        double* e = energy.data() - jlo;  // e[j], j in [jlo, jhi]
        const double c = step_c[si];
        const double s1 = prefix1[i] - prefix1[k];
        // Psi (3.28) as alpha(l) + beta r, r = m - k = 1..di.
        const double ratio = static_cast<double>(st.dj) / st.di;
        const double beta = opt.thesis_quirks ? h1 * (ratio - 1.0) : st.dj * h2 / st.di - h1;
        const bool diagonal_quirk = opt.thesis_quirks && st.di == 1 && st.dj == 1;
        StepEnergyArgs args;
        args.len = len;
        args.cells = 0;
        if (diagonal_quirk) {
          for (int j = jlo; j <= jhi; ++j) e[j] = quirk_diagonal_energy2(k, j - st.dj, c);
        } else {
          // Cross term of (3.26): sum over the crossed cells of length * <q1_a, q2_b>.
          args.cells = static_cast<int>(st.cells.size());
          for (size_t ci = 0; ci < st.cells.size(); ++ci) {
            const CellCrossing& cell = st.cells[ci];
            cell_rows[ci] = row_gram[static_cast<size_t>(st.di - cell.da)] + cell.db - st.dj + jlo;
            cell_lengths[ci] = cell.length;
          }
        }
        args.gram = cell_rows.data();
        args.lengths = cell_lengths.data();
        args.s1 = s1;
        args.cross_coef = 2.0 * c * h1;
        args.p2_hi = prefix2.data() + jlo;
        args.p2_lo = prefix2.data() + jlo - st.dj;
        args.sum_of_norms = opt.energy == DpEnergy::SumOfNorms;
        args.lambda = opt.lambda;
        args.alpha0 = opt.thesis_quirks ? -k * ratio + k * h1 * (ratio - 1.0) : -k * h1;
        args.alpha1 = opt.thesis_quirks ? 1.0 : h2;
        args.beta = beta;
        args.di = st.di;
        args.l0 = jlo - st.dj;
        step_energies(e + jlo, args);
        if (observer) (*observer)(i, static_cast<int>(si), jlo, len, e + jlo, Ak - st.dj + jlo);
        relax(Ai + jlo, Bi + jlo, Ak - st.dj + jlo, e + jlo, len, static_cast<double>(si));
      }
      Parent* Pi = parent.data() + offset[static_cast<size_t>(i)] - lo_i;
      for (int j = lo_i; j <= hi_i; ++j) Pi[j] = static_cast<Parent>(Bi[j]);
    }
  }

  BandedSolution finish(const std::string& what) {
    BandedSolution sol;
    const double end = a_row(n1)[n2 - band.lo[static_cast<size_t>(n1)]];
    sol.energy = end;
    if (!std::isfinite(end)) return sol;  // no path inside the band: empty path
    (void)what;
    int i = n1, j = n2;
    sol.path.push_back({i, j});
    while (i > 0 || j > 0) {
      const Parent si = parent[offset[static_cast<size_t>(i)] + static_cast<size_t>(j - band.lo[static_cast<size_t>(i)])];
      if (si == kNone) throw std::logic_error("DP " + what + ": broken path");
      i -= steps[si].di;
      j -= steps[si].dj;
      sol.path.push_back({i, j});
    }
    std::reverse(sol.path.begin(), sol.path.end());
    return sol;
  }
};

}  // namespace

DpBand DpBand::full(int n1, int n2) {
  DpBand b;
  b.lo.assign(static_cast<size_t>(n1) + 1, 0);
  b.hi.assign(static_cast<size_t>(n1) + 1, n2);
  return b;
}

double DpBand::nodes() const {
  double n = 0.0;
  for (size_t i = 0; i < lo.size(); ++i) n += hi[i] - lo[i] + 1.0;
  return n;
}

void DpBand::validate(int n1, int n2) const {
  if (static_cast<int>(lo.size()) != n1 + 1 || hi.size() != lo.size())
    throw InvalidArgument("DP band has " + std::to_string(lo.size()) + " rows, expected " + std::to_string(n1 + 1));
  if (lo[0] != 0 || hi[static_cast<size_t>(n1)] != n2)
    throw InvalidArgument("DP band must contain (0, 0) and (n1, n2)");
  for (int i = 0; i <= n1; ++i) {
    const size_t r = static_cast<size_t>(i);
    if (lo[r] < 0 || hi[r] > n2 || lo[r] > hi[r] || (i > 0 && (lo[r] < lo[r - 1] || hi[r] < hi[r - 1])))
      throw InvalidArgument("DP band row " + std::to_string(i) + " is malformed");
  }
}

double dp_table_bytes(const DpBand& band, int n2, int depth, long dimension, bool all_rows) {
  const Widths w = band_widths(band, n2, depth);
  const double parent = uses_wide_parents(static_cast<size_t>(dp_step_count(depth))) ? 4.0 : 2.0;
  const double n1 = band.rows();
  const double a = all_rows ? band.nodes() * 8.0 : (depth + 1.0) * w.a * 8.0;
  return band.nodes() * parent + (band.rows() + 2.0) * 8.0           // parents, offsets
         + a + (depth + 1.0) * std::max(1, w.gram) * 8.0 + 2.0 * w.a * 8.0  // A, Gram ring, energies
         + 2.0 * (n1 + n2 + 2.0) * 8.0                               // norms, prefix sums
         + 0.0 * static_cast<double>(dimension);
}

std::string format_bytes(double bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB"};
  int u = 0;
  while (bytes >= 1024.0 && u < 5) {
    bytes /= 1024.0;
    ++u;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.1f %s", bytes, units[u]);
  return buf;
}

namespace {
void check_table_bytes(const DpBand& band, int n2, const DpOptions& options, long dimension, bool all_rows,
                       const std::string& what) {
  const double bytes = dp_table_bytes(band, n2, options.depth, dimension, all_rows);
  if (bytes > options.max_table_bytes)
    throw ResourceLimit("DP " + what + " needs " + format_bytes(bytes) + " of tables (" +
                        std::to_string(static_cast<long long>(band.nodes())) + " nodes), above the limit of " +
                        format_bytes(options.max_table_bytes) +
                        "; use the multi-resolution DP (not --exact) or fewer samples");
}
}  // namespace

BandedSolution solve_banded(const RowMatrix& q1, const RowMatrix& q2, const DpOptions& options,
                            const std::vector<DpStep>& steps, const DpBand& band, const std::string& what,
                            const DpObserver* observer) {
  const int n1 = static_cast<int>(q1.rows()), n2 = static_cast<int>(q2.rows());
  band.validate(n1, n2);
  check_table_bytes(band, n2, options, q1.cols(), false, what);
  const auto solve = [&](auto parent_type) {
    BandedRecursion<decltype(parent_type)> rec(q1, q2, options, steps, false);
    rec.observer = observer;
    rec.layout(band, 0);
    rec.run(0);
    return rec.finish(what);
  };
  return uses_wide_parents(steps.size()) ? solve(std::int32_t{}) : solve(std::uint16_t{});
}

struct BandedResolver::Impl {
  std::unique_ptr<BandedRecursion<std::uint16_t>> narrow;
  std::unique_ptr<BandedRecursion<std::int32_t>> wide;
  const RowMatrix& q1;
  const RowMatrix& q2;
  const DpOptions& options;
  const std::vector<DpStep>& steps;
  std::string what;
  bool solved = false;
  int from = 0;

  template <class Rec>
  BandedSolution solve(Rec& rec, const DpBand& band) {
    // The first row whose band differs: rows below it keep their values.
    int keep = 0;
    if (solved) {
      const int n1 = rec.n1;
      while (keep <= n1 && rec.band.lo[static_cast<size_t>(keep)] == band.lo[static_cast<size_t>(keep)] &&
             rec.band.hi[static_cast<size_t>(keep)] == band.hi[static_cast<size_t>(keep)])
        ++keep;
      keep = std::min(keep, n1);  // an unchanged band still re-reads row n1
    }
    rec.layout(band, keep);
    rec.run(keep);
    solved = true;
    from = keep;
    return rec.finish(what);
  }
};

BandedResolver::BandedResolver(const RowMatrix& q1, const RowMatrix& q2, const DpOptions& options,
                               const std::vector<DpStep>& steps, std::string what)
    : impl_(new Impl{nullptr, nullptr, q1, q2, options, steps, std::move(what)}) {
  if (uses_wide_parents(steps.size()))
    impl_->wide = std::make_unique<BandedRecursion<std::int32_t>>(q1, q2, options, steps, true);
  else
    impl_->narrow = std::make_unique<BandedRecursion<std::uint16_t>>(q1, q2, options, steps, true);
}

BandedResolver::~BandedResolver() = default;

namespace {
bool keeps_rows(const DpBand& band, int n2, const DpOptions& options, long dimension) {
  return dp_table_bytes(band, n2, options.depth, dimension, true) <= options.max_table_bytes;
}
}  // namespace

double BandedResolver::table_bytes(const DpBand& band) const {
  const int n2 = static_cast<int>(impl_->q2.rows());
  const long d = impl_->q1.cols();
  return dp_table_bytes(band, n2, impl_->options.depth, d, keeps_rows(band, n2, impl_->options, d));
}

BandedSolution BandedResolver::solve(const DpBand& band) {
  const int n1 = static_cast<int>(impl_->q1.rows()), n2 = static_cast<int>(impl_->q2.rows());
  band.validate(n1, n2);
  if (!keeps_rows(band, n2, impl_->options, impl_->q1.cols())) {
    // Too large to keep A at every node: a full solve with rolling rows (which checks its own limit).
    impl_->solved = false;
    impl_->from = 0;
    return solve_banded(impl_->q1, impl_->q2, impl_->options, impl_->steps, band, impl_->what);
  }
  return impl_->narrow ? impl_->solve(*impl_->narrow, band) : impl_->solve(*impl_->wide, band);
}

int BandedResolver::resumed_from() const { return impl_->from; }

}  // namespace lieshape::align
