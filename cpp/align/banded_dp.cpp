#include "align/banded_dp.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

#if defined(__wasm_simd128__)
#include <wasm_simd128.h>
#endif

#include "align/crossing_walk.hpp"
#include "core/error.hpp"
#include "core/user_text.hpp"

namespace lieshape::align {

namespace {

// The hot loops of the recursion (one step's local energies into row i, fused with its relaxation)
// work on blocks of 64 bytes of nodes, held in registers of the target's width (Pack below). On
// x86-64 GCC they are compiled three times -- AVX-512 (x86-64-v4), AVX2 and baseline SSE2, each with
// its own register width -- and picked once at run time (kernels()). No FMA (-ffp-contract=off for
// this file) and no reduction across lanes: every lane sums in the same order as on any target
// (wasm, other CPUs), so results stay bit-identical across machines.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__EMSCRIPTEN__)
#define LIESHAPE_X86_DISPATCH 1
#define LIESHAPE_MULTIVERSION __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define LIESHAPE_X86_DISPATCH 0
#define LIESHAPE_MULTIVERSION
#endif

// The kernels compute whole 64-byte blocks past the end of a row (the lanes are independent; the
// extra values are never stored into A), so the buffers they read -- the Gram ring, the p2
// differences and the energies -- end in this many spare elements (one block of floats).
constexpr int kPad = 16;

#if defined(__GNUC__)
#define LIESHAPE_INLINE __attribute__((always_inline)) inline
#else
#define LIESHAPE_INLINE inline
#endif

template <class Real>
struct StepEnergyArgs {
  int len;                      // nodes j = jlo .. jlo + len - 1
  int cells;                    // crossed cells
  // The cells' Gram rows: a table of pointers per cell (at column jlo - dj + db, wide rows), or,
  // when `gram` is null, row_gram[cell_row[c]] + cell_col[c] + jlo.
  const Real* const* gram;
  const Real* const* row_gram;  // Gram row i - d (indexed by the absolute column) at index d
  const int* cell_row;          // per cell: d of its Gram row
  const int* cell_col;          // per cell: db - dj, its column relative to the node's
  int jlo;                      // the column of node t = 0
  const Real* lengths;          // per cell: crossing length
  Real s1, cross_coef;          // (3.26): s1 + (p2[j] - p2[j - dj]) - cross_coef * cross
  const Real* p2_diff;          // prefix2[j] - prefix2[j - dj] from j = jlo
  bool sum_of_norms;
  double lambda, alpha0, alpha1, beta;  // Psi (3.28): sum_{r=1..di} (alpha0 + alpha1 l + beta r)^2
  int di, l0;                   // l = l0 + t
  const Real* observed = nullptr;  // the final energies, already computed (for the observer)
};

// A block of 64 bytes of nodes as K GCC/Clang vectors of W bytes: one 512-bit register (W = 64),
// two 256-bit (32) or four 128-bit ones (16: SSE2, NEON, wasm SIMD128). GCC keeps a vector wider
// than the target's registers in memory, so each target gets its own W: one 64-byte vector in the
// AVX2 and SSE2 clones made them 6.6x and 4.9x slower than the AVX-512 one on W1 (15.2 and 11.4 ms
// against 2.31 ms), slower than the wasm build.
template <class Real_, int W>
struct Pack {
  using Real = Real_;
  typedef Real R __attribute__((vector_size(W)));
  typedef Real U __attribute__((vector_size(W), aligned(alignof(Real)), may_alias));  // unaligned
  static constexpr int K = 64 / W;                           // registers per block
  static constexpr int per = W / static_cast<int>(sizeof(Real));  // lanes per register
  R r[K];

  static LIESHAPE_INLINE Pack load(const Real* p) {
    Pack v;
    for (int k = 0; k < K; ++k) v.r[k] = *reinterpret_cast<const U*>(p + k * per);
    return v;
  }
  LIESHAPE_INLINE void store(Real* p) const {
    for (int k = 0; k < K; ++k) *reinterpret_cast<U*>(p + k * per) = r[k];
  }
  LIESHAPE_INLINE Real get(int l) const { return r[l / per][l % per]; }
  LIESHAPE_INLINE void set(int l, Real x) { r[l / per][l % per] = x; }
};
template <class Real>
constexpr int kBlock = 64 / static_cast<int>(sizeof(Real));
// Rows of more blocks than this address the cells' Gram rows through a table filled once per
// step and row, narrower ones directly in the kernel (same values either way; on W4, 8 was 5 %
// faster than always the table on the long clips' narrow bands, and 4 was slower on full bands).
constexpr int kTableFrom = 8;
static_assert(kBlock<float> <= kPad);

// Passing vectors by value would change the ABI between the targets; these helpers are always
// inlined inside this file, so no call passes one.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

#if defined(__wasm_simd128__)
// f on every SIMD128 register of a block (clang splits a Pack's wide vector into them), for the
// operations whose lane loops clang 14 does not turn into their wasm instructions.
template <class P, class F>
LIESHAPE_INLINE void each_v128(P& v, const F& f) {
  constexpr int parts = static_cast<int>(sizeof(typename P::R) / sizeof(v128_t));
  for (int k = 0; k < P::K; ++k) {
    v128_t part[parts];
    std::memcpy(part, &v.r[k], sizeof part);
    for (int p = 0; p < parts; ++p) part[p] = f(part[p]);
    std::memcpy(&v.r[k], part, sizeof part);
  }
}
#endif

// max(v, 0) in every lane as v < 0 ? 0 : v: a NaN stays NaN, -0 stays -0, on every target.
template <class P>
LIESHAPE_INLINE void clamp_at_zero(P& v) {
#if defined(__wasm_simd128__)
  // Clang 14 emits the select as f64x2.max / f32x4.max, whose NaN and -0 rules cost V8 several x86
  // instructions each; pmax(v, 0) is the select itself (one maxpd / maxps).
  if constexpr (std::is_same_v<typename P::Real, double>)
    each_v128(v, [](v128_t x) { return wasm_f64x2_pmax(x, wasm_f64x2_splat(0.0)); });
  else
    each_v128(v, [](v128_t x) { return wasm_f32x4_pmax(x, wasm_f32x4_splat(0.0f)); });
#else
  for (int k = 0; k < P::K; ++k) v.r[k] = v.r[k] < typename P::Real(0) ? typename P::R{} : v.r[k];
#endif
}

// sqrt in every lane (correctly rounded, so the same bits as std::sqrt of each).
template <class P>
LIESHAPE_INLINE void sqrt_lanes(P& v) {
#if defined(__wasm_simd128__)
  // Clang 14 leaves the lane loop scalar (f64.sqrt per lane; GCC's x86 clones use vsqrtpd).
  if constexpr (std::is_same_v<typename P::Real, double>)
    each_v128(v, [](v128_t x) { return wasm_f64x2_sqrt(x); });
  else
    each_v128(v, [](v128_t x) { return wasm_f32x4_sqrt(x); });
#else
  for (int l = 0; l < kBlock<typename P::Real>; ++l) v.set(l, std::sqrt(v.get(l)));
#endif
}

// The local energies (3.26) + lambda Psi (3.28) of the N blocks of nodes from t into v. The cross
// term sums the cells in order, so every lane rounds as a scalar loop would; the N blocks are
// independent sums (the adds of one block form a chain, so one block alone waits on latency).
// With no crossed cells (quirk a) the squared energies come precomputed in e_in.
template <int N, bool kTable, class P, class Real = typename P::Real>
LIESHAPE_INLINE void block_energies(P* v, int t, const StepEnergyArgs<Real>& a, const Real* e_in) {
  constexpr int L = kBlock<Real>, K = P::K;
  if (a.observed) {
    for (int n = 0; n < N; ++n) v[n] = P::load(a.observed + t + n * L);
    return;
  }
  if (a.cells > 0) {
    // A narrow row reads the cells' Gram rows once or twice: address them here; a wide one from
    // the table `gram` filled once per row.
    const auto cell = [&](int c) {
      if constexpr (kTable) return a.gram[c] + t;
      else return a.row_gram[a.cell_row[c]] + a.cell_col[c] + a.jlo + t;
    };
    const Real w0 = a.lengths[0];
    const Real* g0 = cell(0);
    for (int n = 0; n < N; ++n) {
      const P g = P::load(g0 + n * L);
      for (int k = 0; k < K; ++k) v[n].r[k] = Real(0) + w0 * g.r[k];
    }
    for (int c = 1; c < a.cells; ++c) {
      const Real w = a.lengths[c];
      const Real* gc = cell(c);
      for (int n = 0; n < N; ++n) {
        const P g = P::load(gc + n * L);
        for (int k = 0; k < K; ++k) v[n].r[k] += w * g.r[k];
      }
    }
    for (int n = 0; n < N; ++n) {
      const P p2 = P::load(a.p2_diff + t + n * L);
      for (int k = 0; k < K; ++k) v[n].r[k] = a.s1 + p2.r[k] - a.cross_coef * v[n].r[k];
    }
  } else {
    for (int n = 0; n < N; ++n) v[n] = P::load(e_in + t + n * L);
  }
  for (int n = 0; n < N; ++n) clamp_at_zero(v[n]);
  if (a.sum_of_norms)
    for (int n = 0; n < N; ++n) sqrt_lanes(v[n]);
  if (a.lambda > 0.0) {
    // In double for either Real: alpha grows with k and l under the thesis's quirks.
    const int di = a.di;
    const double r1 = 0.5 * di * (di + 1.0), r2 = di * (di + 1.0) * (2.0 * di + 1.0) / 6.0;
    // Through an array, a loop the vectorisers take (lane by lane through the vector type, clang
    // for wasm did not: W1 under the thesis preset took 2x longer).
    for (int n = 0; n < N; ++n) {
      alignas(64) Real e[L];
      v[n].store(e);
      const int first = a.l0 + t + n * L;
      for (int l = 0; l < L; ++l) {
        const double alpha = a.alpha0 + a.alpha1 * (first + l);
        e[l] = static_cast<Real>(e[l] + a.lambda * (di * alpha * alpha + 2.0 * alpha * a.beta * r1 + a.beta * a.beta * r2));
      }
      v[n] = P::load(e);
    }
  }
}

// One step's local energies into e[0 .. len) (and up to kBlock - 1 past it): for the observer.
template <class P, class Real = typename P::Real>
LIESHAPE_INLINE void step_energies_body(Real* e, const StepEnergyArgs<Real>& a) {
  for (int t = 0; t < a.len; t += kBlock<Real>) {
    P v[1];
    if (a.gram) block_energies<1, true>(v, t, a, e);
    else block_energies<1, false>(v, t, a, e);
    v[0].store(e + t);
  }
}

// N blocks of the relaxation (3.29) of one step into row i, fused with their energies:
// A = min(A, A_prev + E), the step index kept as a Real in `best` (exact: indices below 2^24) and
// narrowed once per row. Ties keep the earlier step. Only nodes below `end` are written.
template <int N, bool kTable, class P, class Real = typename P::Real>
LIESHAPE_INLINE void relax_blocks(Real* A, Real* best, const Real* a_prev, Real step, int t, int end,
                                  const StepEnergyArgs<Real>& a, const Real* e_in) {
  constexpr int L = kBlock<Real>, K = P::K;
  P v[N];
  block_energies<N, kTable>(v, t, a, e_in);
  const typename P::R steps = typename P::R{} + step;
  for (int n = 0; n < N; ++n) {
    const int at = t + n * L;
    if (at + L <= end) {
      const P prev = P::load(a_prev + at), old = P::load(A + at), was = P::load(best + at);
      P out, by;
      for (int k = 0; k < K; ++k) {
        const typename P::R cand = prev.r[k] + v[n].r[k];
        const auto better = cand < old.r[k];
        out.r[k] = better ? cand : old.r[k];
        by.r[k] = better ? steps : was.r[k];
      }
      out.store(A + at);
      by.store(best + at);
    } else {
      for (int l = 0; l < end - at; ++l) {
        const Real cand = a_prev[at + l] + v[n].get(l), old = A[at + l];
        const bool better = cand < old;
        A[at + l] = better ? cand : old;
        best[at + l] = better ? step : best[at + l];
      }
    }
  }
}

// The blocks one call relaxes together (independent sums). Natively four, where a block is one
// AVX-512 or two AVX2 registers, and two of four SSE2 ones (W1: 3.05 ms against 3.26 with one and
// 3.2 with four; AVX2 2.31 against 2.45 with two). One in wasm, where more accumulators spill in
// the engine's register allocation (two: W1 3.95 ms against 3.67).
template <class P>
#if defined(__EMSCRIPTEN__)
constexpr int kChunk = 1;
#else
constexpr int kChunk = P::K == 4 ? 2 : 4;
#endif

// The last 1 .. N blocks from t.
template <bool kTable, class P, int N = kChunk<P>, class Real = typename P::Real>
LIESHAPE_INLINE void relax_rest(Real* A, Real* best, const Real* a_prev, Real step, int t,
                                const StepEnergyArgs<Real>& a, const Real* e_in, int blocks) {
  if constexpr (N > 0) {
    if (blocks == N) relax_blocks<N, kTable, P>(A, best, a_prev, step, t, a.len, a, e_in);
    else relax_rest<kTable, P, N - 1>(A, best, a_prev, step, t, a, e_in, blocks);
  }
}

template <bool kTable, class P, class Real = typename P::Real>
LIESHAPE_INLINE void relax_row(Real* A, Real* best, const Real* a_prev, Real step, const StepEnergyArgs<Real>& a,
                               const Real* e_in) {
  constexpr int L = kBlock<Real>, C = kChunk<P>;
  int t = 0;
  for (; t + C * L <= a.len; t += C * L) relax_blocks<C, kTable, P>(A, best, a_prev, step, t, a.len, a, e_in);
  relax_rest<kTable, P>(A, best, a_prev, step, t, a, e_in, (a.len - t + L - 1) / L);  // the last one partial
}

template <class P, class Real = typename P::Real>
LIESHAPE_INLINE void step_relax_body(Real* A, Real* best, const Real* a_prev, Real step,
                                     const StepEnergyArgs<Real>& a, const Real* e_in) {
  if (a.gram) relax_row<true, P>(A, best, a_prev, step, a, e_in);
  else relax_row<false, P>(A, best, a_prev, step, a, e_in);
}

// The kernels of one register width W, as plain functions the dispatch table points at.
template <int W>
struct KernelsOf {
  static LIESHAPE_INLINE void energies(double* e, const StepEnergyArgs<double>& a) {
    step_energies_body<Pack<double, W>>(e, a);
  }
  static LIESHAPE_INLINE void relax_d(double* A, double* best, const double* a_prev, double step,
                                      const StepEnergyArgs<double>& a, const double* e_in) {
    step_relax_body<Pack<double, W>>(A, best, a_prev, step, a, e_in);
  }
  static LIESHAPE_INLINE void relax_f(float* A, float* best, const float* a_prev, float step,
                                      const StepEnergyArgs<float>& a, const float* e_in) {
    step_relax_body<Pack<float, W>>(A, best, a_prev, step, a, e_in);
  }
};

struct Kernels {
  const char* target;
  void (*energies)(double*, const StepEnergyArgs<double>&);
  void (*relax_d)(double*, double*, const double*, double, const StepEnergyArgs<double>&, const double*);
  void (*relax_f)(float*, float*, const float*, float, const StepEnergyArgs<float>&, const float*);
};

#define LIESHAPE_KERNELS(NAME, TARGET_ATTR, W)                                                         \
  TARGET_ATTR void NAME##_energies(double* e, const StepEnergyArgs<double>& a) {                       \
    KernelsOf<W>::energies(e, a);                                                                     \
  }                                                                                                   \
  TARGET_ATTR void NAME##_relax_d(double* A, double* b, const double* p, double s,                     \
                                  const StepEnergyArgs<double>& a, const double* e) {                 \
    KernelsOf<W>::relax_d(A, b, p, s, a, e);                                                          \
  }                                                                                                   \
  TARGET_ATTR void NAME##_relax_f(float* A, float* b, const float* p, float s,                         \
                                  const StepEnergyArgs<float>& a, const float* e) {                   \
    KernelsOf<W>::relax_f(A, b, p, s, a, e);                                                          \
  }

#if defined(__clang__)
// Clang splits a 64-byte vector into the target's registers itself (wasm: four SIMD128 ones), and
// its code for one wide vector was 2 % faster on W1 in wasm than for the four of Pack<.., 16>.
LIESHAPE_KERNELS(w16, , 64)
#else
LIESHAPE_KERNELS(w16, , 16)
#endif
#if LIESHAPE_X86_DISPATCH
LIESHAPE_KERNELS(avx2, __attribute__((target("avx2"))), 32)
LIESHAPE_KERNELS(avx512, __attribute__((target("arch=x86-64-v4"))), 64)
#endif
#undef LIESHAPE_KERNELS

// The kernels this CPU runs, widest first, and the ones in use (the widest unless a test or a
// benchmark set another: set_dp_kernel).
std::vector<Kernels> supported_kernels() {
  std::vector<Kernels> k;
#if LIESHAPE_X86_DISPATCH
  __builtin_cpu_init();
  if (__builtin_cpu_supports("x86-64-v4")) k.push_back({"avx512", avx512_energies, avx512_relax_d, avx512_relax_f});
  if (__builtin_cpu_supports("avx2")) k.push_back({"avx2", avx2_energies, avx2_relax_d, avx2_relax_f});
  k.push_back({"sse2", w16_energies, w16_relax_d, w16_relax_f});
#else
  k.push_back({"128-bit", w16_energies, w16_relax_d, w16_relax_f});
#endif
  return k;
}
const std::vector<Kernels>& all_kernels() {
  static const std::vector<Kernels> k = supported_kernels();
  return k;
}
std::atomic<const Kernels*> kernels_in_use{nullptr};
const Kernels& kernels() {
  const Kernels* k = kernels_in_use.load(std::memory_order_relaxed);
  if (k == nullptr) {
    // For measurements: LIESHAPE_DP_KERNEL=avx2 (or sse2) runs what a CPU without AVX-512 runs.
    const char* env = std::getenv("LIESHAPE_DP_KERNEL");
    if (env != nullptr && *env != '\0') {
      try {
        set_dp_kernel(env);
      } catch (const InvalidArgument& e) {
        throw InvalidArgument(std::string("the environment variable LIESHAPE_DP_KERNEL: ") + e.what());
      }
    } else {
      kernels_in_use.store(&all_kernels().front(), std::memory_order_relaxed);
    }
    k = kernels_in_use.load(std::memory_order_relaxed);
  }
  return *k;
}

void step_energies(double* e, const StepEnergyArgs<double>& a) { kernels().energies(e, a); }
void step_relax(double* A, double* best, const double* a_prev, double step, const StepEnergyArgs<double>& a,
                const double* e_in) {
  kernels().relax_d(A, best, a_prev, step, a, e_in);
}
void step_relax(float* A, float* best, const float* a_prev, float step, const StepEnergyArgs<float>& a,
                const float* e_in) {
  kernels().relax_f(A, best, a_prev, step, a, e_in);
}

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
  // q1's grid when it is not uniform (null: i / n1). Its steps cross other cells in every row: the
  // cell tables below are then refilled per row and step (run), with lengths in parameter units.
  const VectorXd* grid1;
  DpBand band;
  bool all_rows;                // A of every band node (resumable), else a ring of depth + 1 rows
  int n1, n2, depth, ring;
  Widths widths;
  std::vector<size_t> offset;   // node offset of row i (parents, and A when all_rows)
  std::vector<Parent> parent;   // step index per band node; kNone at unreachable nodes
  std::vector<Real> a_store, g_ring, energy, best;
  std::vector<int> g_lo;        // gram column origin per ring slot
  std::vector<const Real*> cell_rows;  // the table StepEnergyArgs::gram of wide rows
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
                  bool keep_all_rows, const VectorXd* a_grid = nullptr)
      : q1(a), q2(b), opt(o), steps(st), grid1(a_grid), all_rows(keep_all_rows), n1(static_cast<int>(a.rows())),
        n2(static_cast<int>(b.rows())), depth(o.depth), ring(o.depth + 1) {
    if (grid1 && (opt.thesis_quirks || opt.lambda > 0.0 || grid1->size() != n1 + 1))
      throw std::logic_error("banded DP: a non-uniform first grid needs no thesis quirks, lambda = 0 and n1 + 1 values");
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
    for (int r = 0; r < n1; ++r) prefix1[r + 1] = prefix1[r] + norm1[r] * (grid1 ? (*grid1)[r + 1] - (*grid1)[r] : h1);
    for (int r = 0; r < n2; ++r) prefix2[r + 1] = prefix2[r] + norm2[r] * h2;
    step_args.resize(steps.size());
    for (size_t si = 0; si < steps.size(); ++si) {
      const DpStep& st = steps[si];
      StepEnergyArgs<Real>& a = step_args[si];
      const bool diagonal_quirk = opt.thesis_quirks && st.di == 1 && st.dj == 1;
      a.cells = diagonal_quirk ? 0 : cell_begin[si + 1] - cell_begin[si];
      a.row_gram = row_gram.data();
      a.cell_row = cell_gram_row.data() + cell_begin[si];
      a.cell_col = cell_column.data() + cell_begin[si];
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

  // On a non-uniform grid1: the cells step `st` into row i crosses and its cross coefficient, as
  // the general recursion of elastic_dp.cpp computes them per node (with q2's uniform grid, they
  // are the same for every node of the row). A coprime step crosses at most di + dj - 1 cells, the
  // room the uniform pattern took in the tables.
  void moved_grid_cells(int i, size_t si, StepEnergyArgs<Real>& args) {
    const VectorXd& s = *grid1;
    const DpStep& st = steps[si];
    const int k = i - st.di;
    const double slope = (st.dj * (1.0 / n2)) / (s[i] - s[k]);
    int* row = cell_gram_row.data() + cell_begin[si];
    int* col = cell_column.data() + cell_begin[si];
    Real* length = cell_length.data() + cell_begin[si];
    int n = 0;
    walk_crossings(
        st.di, st.dj, s[k], [&](int a) { return s[k + a + 1]; },
        [&](int b) { return b + 1 == st.dj ? s[i] : s[k] + ((b + 1) * (1.0 / n2)) / slope; },
        [&](int a, int b, double len) {
          row[n] = st.di - a;
          col[n] = b - st.dj;
          length[n] = static_cast<Real>(len);
          ++n;
        });
    args.cells = n;
    args.cross_coef = static_cast<Real>(2.0 * std::sqrt(slope));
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
        }
        if (grid1) moved_grid_cells(i, si, args);
        // The cross term of (3.26) reads Gram row i - d at column jlo + db - dj.
        args.jlo = jlo;
        args.gram = nullptr;
        if (len > kTableFrom * kBlock<Real>) {
          for (int ci = 0; ci < args.cells; ++ci)
            cell_rows[static_cast<size_t>(ci)] = args.row_gram[args.cell_row[ci]] + args.cell_col[ci] + jlo;
          args.gram = cell_rows.data();
        }
        args.s1 = static_cast<Real>(prefix1[i] - prefix1[k]);
        args.p2_diff = &p2_diff[static_cast<size_t>(st.dj) * static_cast<size_t>(n2 + 1) + static_cast<size_t>(jlo)];
        if (opt.lambda > 0.0) {
          const double ratio = static_cast<double>(st.dj) / st.di;
          args.alpha0 = opt.thesis_quirks ? -k * ratio + k * h1 * (ratio - 1.0) : -k * h1;
        }
        args.l0 = jlo - st.dj;
        if constexpr (std::is_same_v<Real, double>) {
          if (observer) {
            step_energies(e + jlo, args);
            (*observer)(i, static_cast<int>(si), jlo, len, e + jlo, Ak - st.dj + jlo);
            args.observed = e + jlo;  // relax the energies just observed
            step_relax(Ai + jlo, Bi + jlo, Ak - st.dj + jlo, static_cast<Real>(si), args, e + jlo);
            args.observed = nullptr;
            continue;
          }
        }
        step_relax(Ai + jlo, Bi + jlo, Ak - st.dj + jlo, static_cast<Real>(si), args, e + jlo);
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

namespace {
void check_table_bytes(const DpBand& band, int n2, const DpOptions& options, long dimension, bool all_rows,
                       DpPrecision precision, const std::string& what) {
  const double bytes = dp_table_bytes(band, n2, options.depth, dimension, all_rows, precision);
  if (bytes > options.max_table_bytes)
    throw ResourceLimit("DP " + what + " needs " + format_bytes(bytes) + " of tables (" +
                        std::to_string(static_cast<long long>(band.nodes())) + " nodes), above the limit of " +
                        format_bytes(options.max_table_bytes) +
                        "; use fewer samples (--samples-per-second, npm samplesPerSecond) or a higher limit (--max-table-mib, npm "
                        "maxTableMiB); the exact DP (--exact, npm exact: true) needs far more than the default "
                        "multi-resolution DP");
}
}  // namespace

BandedSolution solve_banded(const RowMatrix& q1, const RowMatrix& q2, const DpOptions& options,
                            const std::vector<DpStep>& steps, const DpBand& band, const std::string& what,
                            const DpObserver* observer, DpPrecision precision, const VectorXd* grid1) {
  const int n1 = static_cast<int>(q1.rows()), n2 = static_cast<int>(q2.rows());
  band.validate(n1, n2);
  if (observer && precision != DpPrecision::Double)
    throw InvalidArgument("a DP observer sees double-precision energies only");
  check_table_bytes(band, n2, options, q1.cols(), false, precision, what);
  const auto solve = [&](auto parent_type, auto real_type) {
    BandedRecursion<decltype(parent_type), decltype(real_type)> rec(q1, q2, options, steps, false, grid1);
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

BandedResolver::NodeEnergies BandedResolver::node_energies() const {
  if (!impl_->solved) return {};
  if (impl_->single) {
    const auto& rec = *impl_->single;
    return {rec.a_store.data(), nullptr, rec.offset.data(), rec.band.lo.data()};
  }
  const auto view = [](const auto& rec) -> NodeEnergies {
    return {nullptr, rec.a_store.data(), rec.offset.data(), rec.band.lo.data()};
  };
  return impl_->narrow ? view(*impl_->narrow) : view(*impl_->wide);
}

std::string dp_kernel() { return kernels().target; }

std::vector<std::string> dp_kernels_supported() {
  std::vector<std::string> names;
  for (const Kernels& k : all_kernels()) names.emplace_back(k.target);
  return names;
}

void set_dp_kernel(const std::string& name) {
  for (const Kernels& k : all_kernels())
    if (name == k.target) {
      kernels_in_use.store(&k, std::memory_order_relaxed);
      return;
    }
  std::string list;
  for (const std::string& n : dp_kernels_supported()) list += (list.empty() ? "" : ", ") + n;
  throw InvalidArgument("the DP kernel '" + name + "' does not run on this CPU (it runs: " + list + ")");
}

}  // namespace lieshape::align
