#include "align/banded_dp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "core/error.hpp"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__EMSCRIPTEN__)
#include <immintrin.h>
#endif

namespace lieshape::align {

namespace {

// The hot loops of the recursion (one step's local energies into row i, a Gram row), compiled three
// times on x86-64 GCC -- AVX-512 (x86-64-v4), AVX2 and baseline -- and picked at load time. No FMA
// (-ffp-contract=off for this file) and no reduction across lanes: every lane sums in the same
// order as on any target (wasm, other CPUs), so results stay bit-identical across machines.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__EMSCRIPTEN__)
#define LIESHAPE_MULTIVERSION __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define LIESHAPE_MULTIVERSION
#endif

// The energy kernel runs whole 256-bit vectors past the end of a row (the lanes are independent;
// the extra values are never read), so the buffers it reads and writes -- the Gram ring, the
// p2 differences and the energies -- end in this many spare elements.
constexpr int kPad = 8;

template <class Real>
struct StepEnergyArgs {
  int len;                      // nodes j = jlo .. jlo + len - 1
  int cells;                    // crossed cells
  const Real* const* gram;      // per cell: Gram row pointer at column jlo - dj + db
  const Real* lengths;          // per cell: crossing length
  Real s1, cross_coef;          // (3.26): s1 + (p2[j] - p2[j - dj]) - cross_coef * cross
  const Real* p2_diff;          // prefix2[j] - prefix2[j - dj] from j = jlo
  bool sum_of_norms;
  double lambda, alpha0, alpha1, beta;  // Psi (3.28): sum_{r=1..di} (alpha0 + alpha1 l + beta r)^2
  int di, l0;                   // l = l0 + t
};

template <class Real>
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
inline void step_energies_body(Real* __restrict e, const StepEnergyArgs<Real>& a) {
  constexpr int lanes = 32 / static_cast<int>(sizeof(Real));
  static_assert(lanes <= kPad);
  const int len = (a.len + lanes - 1) / lanes * lanes;
  if (a.cells > 0) {
    {
      const Real* __restrict g = a.gram[0];
      const Real w = a.lengths[0];
      for (int t = 0; t < len; ++t) e[t] = Real(0) + w * g[t];
    }
    // Up to four cells per pass, summed in cell order as one at a time would.
    int c = 1;
    for (; c + 3 < a.cells; c += 4) {
      const Real* __restrict g0 = a.gram[c];
      const Real* __restrict g1 = a.gram[c + 1];
      const Real* __restrict g2 = a.gram[c + 2];
      const Real* __restrict g3 = a.gram[c + 3];
      const Real w0 = a.lengths[c], w1 = a.lengths[c + 1], w2 = a.lengths[c + 2], w3 = a.lengths[c + 3];
      for (int t = 0; t < len; ++t) e[t] = (((e[t] + w0 * g0[t]) + w1 * g1[t]) + w2 * g2[t]) + w3 * g3[t];
    }
    for (; c + 1 < a.cells; c += 2) {
      const Real* __restrict g0 = a.gram[c];
      const Real* __restrict g1 = a.gram[c + 1];
      const Real w0 = a.lengths[c], w1 = a.lengths[c + 1];
      for (int t = 0; t < len; ++t) e[t] = (e[t] + w0 * g0[t]) + w1 * g1[t];
    }
    if (c < a.cells) {
      const Real* __restrict g = a.gram[c];
      const Real w = a.lengths[c];
      for (int t = 0; t < len; ++t) e[t] += w * g[t];
    }
    const Real s1 = a.s1, coef = a.cross_coef;
    const Real* __restrict p2 = a.p2_diff;
    for (int t = 0; t < len; ++t) e[t] = s1 + p2[t] - coef * e[t];
  }
  if (a.sum_of_norms) {
    for (int t = 0; t < len; ++t) e[t] = std::sqrt(std::max(e[t], Real(0)));
  } else {
    for (int t = 0; t < len; ++t) e[t] = std::max(e[t], Real(0));
  }
  if (a.lambda > 0.0) {
    // In double for either Real: alpha grows with k and l under the thesis's quirks.
    const int n = a.di;
    const double r1 = 0.5 * n * (n + 1.0), r2 = n * (n + 1.0) * (2.0 * n + 1.0) / 6.0;
    for (int t = 0; t < len; ++t) {
      const double alpha = a.alpha0 + a.alpha1 * (a.l0 + t);
      e[t] = static_cast<Real>(e[t] + a.lambda * (n * alpha * alpha + 2.0 * alpha * a.beta * r1 + a.beta * a.beta * r2));
    }
  }
}

LIESHAPE_MULTIVERSION
void step_energies(double* __restrict e, const StepEnergyArgs<double>& a) { step_energies_body(e, a); }
LIESHAPE_MULTIVERSION
void step_energies(float* __restrict e, const StepEnergyArgs<float>& a) { step_energies_body(e, a); }

// One Gram row in single precision: out[t] = <q1_a, q2_(lo + t)> for t < len, from q2 stored
// transposed (q2t[k * stride + b]); the lanes run over columns and each sums over k in order, so
// the result does not depend on the vector width.
LIESHAPE_MULTIVERSION
void gram_row_single(float* __restrict out, const float* __restrict q1a, const float* __restrict q2t, long stride,
                     int lo, int len, int dimension) {
  const float* __restrict col = q2t + lo;
  const float w0 = q1a[0];
  for (int t = 0; t < len; ++t) out[t] = 0.0f + w0 * col[t];
  for (int k = 1; k < dimension; ++k) {
    const float* __restrict c = q2t + k * stride + lo;
    const float w = q1a[k];
    for (int t = 0; t < len; ++t) out[t] += w * c[t];
  }
}

// The relaxation (3.29) of one step into row i: a = min(a, a_prev + e), with the step index kept
// as a Real in `best` (exact: indices below 2^24) and narrowed once per row. Ties keep the
// earlier step.
template <class Real>
void relax_portable(Real* __restrict a, Real* __restrict best, const Real* __restrict a_prev,
                    const Real* __restrict e, int len, Real step) {
  for (int t = 0; t < len; ++t) {
    const Real cand = a_prev[t] + e[t], old = a[t], old_best = best[t];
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
__attribute__((target("avx2"))) void relax_avx2(float* __restrict a, float* __restrict best,
                                                const float* __restrict a_prev, const float* __restrict e,
                                                int len, float step) {
  const __m256 s = _mm256_set1_ps(step);
  int t = 0;
  for (; t + 8 <= len; t += 8) {
    const __m256 cand = _mm256_add_ps(_mm256_loadu_ps(a_prev + t), _mm256_loadu_ps(e + t));
    const __m256 old = _mm256_loadu_ps(a + t);
    const __m256 better = _mm256_cmp_ps(cand, old, _CMP_LT_OQ);
    _mm256_storeu_ps(a + t, _mm256_blendv_ps(old, cand, better));
    _mm256_storeu_ps(best + t, _mm256_blendv_ps(_mm256_loadu_ps(best + t), s, better));
  }
  relax_portable(a + t, best + t, a_prev + t, e + t, len - t, step);
}

// AVX-512: the same comparison and selects on twice the lanes, with mask registers.
__attribute__((target("avx512f"))) void relax_avx512(double* __restrict a, double* __restrict best,
                                                     const double* __restrict a_prev, const double* __restrict e,
                                                     int len, double step) {
  const __m512d s = _mm512_set1_pd(step);
  int t = 0;
  for (; t + 8 <= len; t += 8) {
    const __m512d cand = _mm512_add_pd(_mm512_loadu_pd(a_prev + t), _mm512_loadu_pd(e + t));
    const __m512d old = _mm512_loadu_pd(a + t);
    const __mmask8 better = _mm512_cmp_pd_mask(cand, old, _CMP_LT_OQ);
    _mm512_storeu_pd(a + t, _mm512_mask_blend_pd(better, old, cand));
    _mm512_storeu_pd(best + t, _mm512_mask_blend_pd(better, _mm512_loadu_pd(best + t), s));
  }
  relax_avx2(a + t, best + t, a_prev + t, e + t, len - t, step);
}
__attribute__((target("avx512f"))) void relax_avx512(float* __restrict a, float* __restrict best,
                                                     const float* __restrict a_prev, const float* __restrict e,
                                                     int len, float step) {
  const __m512 s = _mm512_set1_ps(step);
  int t = 0;
  for (; t + 16 <= len; t += 16) {
    const __m512 cand = _mm512_add_ps(_mm512_loadu_ps(a_prev + t), _mm512_loadu_ps(e + t));
    const __m512 old = _mm512_loadu_ps(a + t);
    const __mmask16 better = _mm512_cmp_ps_mask(cand, old, _CMP_LT_OQ);
    _mm512_storeu_ps(a + t, _mm512_mask_blend_ps(better, old, cand));
    _mm512_storeu_ps(best + t, _mm512_mask_blend_ps(better, _mm512_loadu_ps(best + t), s));
  }
  relax_avx2(a + t, best + t, a_prev + t, e + t, len - t, step);
}

template <class Real>
void relax(Real* a, Real* best, const Real* a_prev, const Real* e, int len, Real step) {
  static const int level = __builtin_cpu_supports("avx512f") ? 2 : __builtin_cpu_supports("avx2") ? 1 : 0;
  if (level == 2) relax_avx512(a, best, a_prev, e, len, step);
  else if (level == 1) relax_avx2(a, best, a_prev, e, len, step);
  else relax_portable(a, best, a_prev, e, len, step);
}
#else
template <class Real>
void relax(Real* a, Real* best, const Real* a_prev, const Real* e, int len, Real step) {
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

template <class Parent, class Real>
struct BandedRecursion {
  using MatrixR = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  using VectorR = Eigen::Matrix<Real, Eigen::Dynamic, 1>;
  static constexpr Real kInf = std::numeric_limits<Real>::infinity();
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
  std::vector<Real> a_store, g_ring, energy, best;
  std::vector<int> g_lo;        // gram column origin per ring slot
  std::vector<const Real*> cell_rows;
  std::vector<int> cell_begin;       // per step: its first entry in cell_gram_row, cell_column, cell_length
  std::vector<int> cell_gram_row;    // per crossed cell: d with Gram row i - d (index into row_gram)
  std::vector<int> cell_column;      // per crossed cell: db - dj (its column relative to the node's)
  std::vector<Real> cell_length;     // per crossed cell: the crossing length
  std::vector<double> step_c;             // per step: c = sqrt(phi') of (3.26)
  std::vector<StepEnergyArgs<Real>> step_args;  // per step: the kernel's row-independent arguments
  std::vector<const Real*> row_gram;      // per row i: Gram row i - d at index d = 1..depth
  const DpObserver* observer = nullptr;
  VectorXd norm1, norm2, prefix1, prefix2;
  std::vector<Real> p2_diff;    // (depth + 1) x (n2 + 1): prefix2[j] - prefix2[j - dj] at dj (n2 + 1) + j
  MatrixR q1_single, q2t_single; // q1 and q2 transposed, rounded to Real (empty when Real is double)
  static constexpr Parent kNone = std::numeric_limits<Parent>::max();

  BandedRecursion(const RowMatrix& a, const RowMatrix& b, const DpOptions& o, const std::vector<DpStep>& st,
                  bool keep_all_rows)
      : q1(a), q2(b), opt(o), steps(st), all_rows(keep_all_rows), n1(static_cast<int>(a.rows())),
        n2(static_cast<int>(b.rows())), depth(o.depth), ring(o.depth + 1) {
    offset.assign(static_cast<size_t>(n1) + 2, 0);
    size_t max_cells = 0;
    for (const DpStep& step : steps) max_cells = std::max(max_cells, step.cells.size());
    cell_rows.assign(max_cells, nullptr);
    cell_begin.push_back(0);
    for (const DpStep& step : steps) {
      for (const CellCrossing& cell : step.cells) {
        cell_gram_row.push_back(step.di - cell.da);
        cell_column.push_back(cell.db - step.dj);
        cell_length.push_back(static_cast<Real>(cell.length));
      }
      cell_begin.push_back(static_cast<int>(cell_gram_row.size()));
    }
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
    step_args.resize(steps.size());
    for (size_t si = 0; si < steps.size(); ++si) {
      const DpStep& st = steps[si];
      StepEnergyArgs<Real>& a = step_args[si];
      const bool diagonal_quirk = opt.thesis_quirks && st.di == 1 && st.dj == 1;
      a.cells = diagonal_quirk ? 0 : cell_begin[si + 1] - cell_begin[si];
      a.gram = cell_rows.data();
      a.lengths = cell_length.data() + cell_begin[si];
      a.cross_coef = static_cast<Real>(2.0 * step_c[si] * h1);
      a.sum_of_norms = opt.energy == DpEnergy::SumOfNorms;
      a.lambda = opt.lambda;
      // Psi (3.28) as alpha(l) + beta r, r = m - k = 1..di; alpha0 depends on the row.
      const double ratio = static_cast<double>(st.dj) / st.di;
      a.beta = opt.thesis_quirks ? h1 * (ratio - 1.0) : st.dj * h2 / st.di - h1;
      a.alpha1 = opt.thesis_quirks ? 1.0 : h2;
      a.di = st.di;
    }
    p2_diff.assign(static_cast<size_t>(depth + 1) * static_cast<size_t>(n2 + 1) + kPad, Real(0));
    for (int dj = 1; dj <= depth; ++dj)
      for (int j = dj; j <= n2; ++j)
        p2_diff[static_cast<size_t>(dj) * static_cast<size_t>(n2 + 1) + static_cast<size_t>(j)] =
            static_cast<Real>(prefix2[j] - prefix2[j - dj]);
    if constexpr (!std::is_same_v<Real, double>) {
      q1_single = q1.template cast<Real>();
      q2t_single = q2.transpose().template cast<Real>();
    }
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
    g_ring.assign(static_cast<size_t>(ring) * static_cast<size_t>(std::max(1, widths.gram)) + kPad, Real(0));
    g_lo.assign(static_cast<size_t>(ring), 0);
    energy.assign(static_cast<size_t>(widths.a) + kPad, Real(0));
    best.assign(static_cast<size_t>(widths.a), 0.0);
  }

  // Row i of A, index 0 at column band.lo[i].
  Real* a_row(int i) {
    return all_rows ? &a_store[offset[static_cast<size_t>(i)]]
                    : &a_store[static_cast<size_t>(i % ring) * static_cast<size_t>(widths.a)];
  }
  // Gram row a, indexed by the absolute column b.
  const Real* g_row(int a) const {
    const size_t slot = static_cast<size_t>(a % ring);
    return &g_ring[slot * static_cast<size_t>(widths.gram)] - g_lo[slot];
  }
  void compute_gram_row(int a) {
    const GramRange g = gram_range(band, a, n2, depth);
    const size_t slot = static_cast<size_t>(a % ring);
    g_lo[slot] = g.lo;
    if (g.hi <= g.lo) return;
    Eigen::Map<VectorR> out(&g_ring[slot * static_cast<size_t>(widths.gram)], g.hi - g.lo);
    if constexpr (std::is_same_v<Real, double>)
      out.noalias() = q2.middleRows(g.lo, g.hi - g.lo) * q1.row(a).transpose();
    else
      gram_row_single(out.data(), q1_single.row(a).data(), q2t_single.data(), q2t_single.cols(), g.lo, g.hi - g.lo,
                      static_cast<int>(q1_single.cols()));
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
    const double h1 = 1.0 / n1;
    if (from == 0) {
      Real* a0 = a_row(0);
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
      Real* Ai = a_row(i) - lo_i;
      std::fill(Ai + lo_i, Ai + hi_i + 1, kInf);
      Real* Bi = best.data() - lo_i;
      std::fill(Bi + lo_i, Bi + hi_i + 1, static_cast<Real>(kNone));
      for (int d = 1; d <= std::min(depth, i); ++d) row_gram[static_cast<size_t>(d)] = g_row(i - d);
      for (size_t si = 0; si < steps.size(); ++si) {
        const DpStep& st = steps[si];
        const int k = i - st.di;
        if (k < 0) continue;
        const int lo_k = band.lo[static_cast<size_t>(k)], hi_k = band.hi[static_cast<size_t>(k)];
        const int jlo = std::max(lo_i, lo_k + st.dj), jhi = std::min(hi_i, hi_k + st.dj);
        if (jlo > jhi) continue;
        const int len = jhi - jlo + 1;
        const Real* Ak = a_row(k) - lo_k;
        Real* e = energy.data() - jlo;  // e[j], j in [jlo, jhi]
        StepEnergyArgs<Real>& args = step_args[si];  // the step's constants, filled in the constructor
        args.len = len;
        if (args.cells == 0) {  // quirk (a)
          for (int j = jlo; j <= jhi; ++j) e[j] = static_cast<Real>(quirk_diagonal_energy2(k, j - st.dj, step_c[si]));
        } else {
          // Cross term of (3.26): sum over the crossed cells of length * <q1_a, q2_b>.
          const int c0 = cell_begin[si];
          const int* rows = &cell_gram_row[static_cast<size_t>(c0)];
          const int* columns = &cell_column[static_cast<size_t>(c0)];
          for (int ci = 0; ci < args.cells; ++ci)
            cell_rows[static_cast<size_t>(ci)] = row_gram[static_cast<size_t>(rows[ci])] + columns[ci] + jlo;
        }
        args.s1 = static_cast<Real>(prefix1[i] - prefix1[k]);
        args.p2_diff = &p2_diff[static_cast<size_t>(st.dj) * static_cast<size_t>(n2 + 1) + static_cast<size_t>(jlo)];
        const double ratio = static_cast<double>(st.dj) / st.di;
        args.alpha0 = opt.thesis_quirks ? -k * ratio + k * h1 * (ratio - 1.0) : -k * h1;
        args.l0 = jlo - st.dj;
        step_energies(e + jlo, args);
        if constexpr (std::is_same_v<Real, double>)
          if (observer) (*observer)(i, static_cast<int>(si), jlo, len, e + jlo, Ak - st.dj + jlo);
        relax(Ai + jlo, Bi + jlo, Ak - st.dj + jlo, e + jlo, len, static_cast<Real>(si));
      }
      Parent* Pi = parent.data() + offset[static_cast<size_t>(i)] - lo_i;
      for (int j = lo_i; j <= hi_i; ++j) Pi[j] = static_cast<Parent>(Bi[j]);
    }
  }

  BandedSolution finish(const std::string& what) {
    BandedSolution sol;
    const double end = static_cast<double>(a_row(n1)[n2 - band.lo[static_cast<size_t>(n1)]]);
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

DpBand DpBand::around(const std::vector<std::array<int, 2>>& path, int radius, int n1, int n2) {
  DpBand b;
  b.lo.assign(static_cast<size_t>(n1) + 1, n2);
  b.hi.assign(static_cast<size_t>(n1) + 1, 0);
  for (const auto& node : path) {
    const size_t r = static_cast<size_t>(node[0]);
    b.lo[r] = std::min(b.lo[r], std::max(0, node[1] - radius));
    b.hi[r] = std::max(b.hi[r], std::min(n2, node[1] + radius));
  }
  for (int i = n1 - 1; i >= 0; --i) b.lo[static_cast<size_t>(i)] = std::min(b.lo[static_cast<size_t>(i)], b.lo[static_cast<size_t>(i) + 1]);
  for (int i = 1; i <= n1; ++i) b.hi[static_cast<size_t>(i)] = std::max(b.hi[static_cast<size_t>(i)], b.hi[static_cast<size_t>(i) - 1]);
  for (int i = 0; i <= n1; ++i) b.hi[static_cast<size_t>(i)] = std::max(b.hi[static_cast<size_t>(i)], b.lo[static_cast<size_t>(i)]);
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

namespace {
// The parents of the wide layout (int32) do not round-trip through a float step index.
bool uses_single_precision(DpPrecision precision, size_t steps) {
  return precision == DpPrecision::Single && !uses_wide_parents(steps);
}
}  // namespace

double dp_table_bytes(const DpBand& band, int n2, int depth, long dimension, bool all_rows, DpPrecision precision) {
  const Widths w = band_widths(band, n2, depth);
  const size_t steps = static_cast<size_t>(dp_step_count(depth));
  const double parent = uses_wide_parents(steps) ? 4.0 : 2.0;
  const double real = uses_single_precision(precision, steps) ? 4.0 : 8.0;
  const double n1 = band.rows();
  const double a = all_rows ? band.nodes() * real : (depth + 1.0) * w.a * real;
  const double copies = real == 4.0 ? (n1 + n2) * static_cast<double>(dimension) * real : 0.0;
  return band.nodes() * parent + (band.rows() + 2.0) * 8.0                    // parents, offsets
         + a + (depth + 1.0) * std::max(1, w.gram) * real + 2.0 * w.a * real  // A, Gram ring, energies
         + 2.0 * (n1 + n2 + 2.0) * 8.0 + (depth + 1.0) * (n2 + 1.0) * real    // norms, prefix sums
         + copies + 3.0 * kPad * real;                                        // inputs in float, padding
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
                       DpPrecision precision, const std::string& what) {
  const double bytes = dp_table_bytes(band, n2, options.depth, dimension, all_rows, precision);
  if (bytes > options.max_table_bytes)
    throw ResourceLimit("DP " + what + " needs " + format_bytes(bytes) + " of tables (" +
                        std::to_string(static_cast<long long>(band.nodes())) + " nodes), above the limit of " +
                        format_bytes(options.max_table_bytes) +
                        "; use fewer samples (--samples-per-second) or a higher limit (--max-table-mib, npm "
                        "maxTableMiB); the exact DP (--exact, npm exact: true) needs far more than the default "
                        "multi-resolution DP");
}
}  // namespace

BandedSolution solve_banded(const RowMatrix& q1, const RowMatrix& q2, const DpOptions& options,
                            const std::vector<DpStep>& steps, const DpBand& band, const std::string& what,
                            const DpObserver* observer, DpPrecision precision) {
  const int n1 = static_cast<int>(q1.rows()), n2 = static_cast<int>(q2.rows());
  band.validate(n1, n2);
  if (observer && precision != DpPrecision::Double)
    throw InvalidArgument("a DP observer sees double-precision energies only");
  check_table_bytes(band, n2, options, q1.cols(), false, precision, what);
  const auto solve = [&](auto parent_type, auto real_type) {
    BandedRecursion<decltype(parent_type), decltype(real_type)> rec(q1, q2, options, steps, false);
    rec.observer = observer;
    rec.layout(band, 0);
    rec.run(0);
    return rec.finish(what);
  };
  if (uses_wide_parents(steps.size())) return solve(std::int32_t{}, double{});
  return uses_single_precision(precision, steps.size()) ? solve(std::uint16_t{}, float{})
                                                        : solve(std::uint16_t{}, double{});
}

struct BandedResolver::Impl {
  std::unique_ptr<BandedRecursion<std::uint16_t, double>> narrow;
  std::unique_ptr<BandedRecursion<std::int32_t, double>> wide;
  std::unique_ptr<BandedRecursion<std::uint16_t, float>> single;
  const RowMatrix& q1;
  const RowMatrix& q2;
  const DpOptions& options;
  const std::vector<DpStep>& steps;
  std::string what;
  DpPrecision precision;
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
                               const std::vector<DpStep>& steps, std::string what, DpPrecision precision)
    : impl_(new Impl{nullptr, nullptr, nullptr, q1, q2, options, steps, std::move(what), precision}) {
  if (uses_wide_parents(steps.size()))
    impl_->wide = std::make_unique<BandedRecursion<std::int32_t, double>>(q1, q2, options, steps, true);
  else if (uses_single_precision(precision, steps.size()))
    impl_->single = std::make_unique<BandedRecursion<std::uint16_t, float>>(q1, q2, options, steps, true);
  else
    impl_->narrow = std::make_unique<BandedRecursion<std::uint16_t, double>>(q1, q2, options, steps, true);
}

BandedResolver::~BandedResolver() = default;

namespace {
bool keeps_rows(const DpBand& band, int n2, const DpOptions& options, long dimension, DpPrecision precision) {
  return dp_table_bytes(band, n2, options.depth, dimension, true, precision) <= options.max_table_bytes;
}
}  // namespace

double BandedResolver::table_bytes(const DpBand& band) const {
  const int n2 = static_cast<int>(impl_->q2.rows());
  const long d = impl_->q1.cols();
  const DpPrecision p = impl_->precision;
  return dp_table_bytes(band, n2, impl_->options.depth, d, keeps_rows(band, n2, impl_->options, d, p), p);
}

BandedSolution BandedResolver::solve(const DpBand& band) {
  const int n1 = static_cast<int>(impl_->q1.rows()), n2 = static_cast<int>(impl_->q2.rows());
  band.validate(n1, n2);
  if (!keeps_rows(band, n2, impl_->options, impl_->q1.cols(), impl_->precision)) {
    // Too large to keep A at every node: a full solve with rolling rows (which checks its own limit).
    impl_->solved = false;
    impl_->from = 0;
    return solve_banded(impl_->q1, impl_->q2, impl_->options, impl_->steps, band, impl_->what, nullptr,
                        impl_->precision);
  }
  if (impl_->single) return impl_->solve(*impl_->single, band);
  return impl_->narrow ? impl_->solve(*impl_->narrow, band) : impl_->solve(*impl_->wide, band);
}

int BandedResolver::resumed_from() const { return impl_->from; }

}  // namespace lieshape::align
