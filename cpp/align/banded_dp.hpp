#pragma once
/// \file banded_dp.hpp
/// The DP recursion (3.29) of elastic_dp.hpp, restricted to a band of nodes.
/// The full band is the exact DP (elastic_dp.cpp uses it so); narrow bands are the levels of the
/// multi-resolution DP (multires_dp.hpp).
///
/// Conventions: the energies, regulariser, quirks and step order are those of elastic_dp.hpp
/// (one copy of each formula, here). q1 has n1 segments on the uniform grid i / n1, q2 n2 on
/// j / n2; or, without the thesis's quirks and with lambda = 0, q1 on any grid s_0 = 0 < ... <
/// s_n1 = 1 (`grid1`: the elastic mean's moved grid, shape/elastic_mean.hpp), whose steps' cell
/// crossings are then found per row, as the general recursion of elastic_dp.cpp finds them per
/// node (equal to the brute-force DP within rounding: tests/cpp/test_elastic_dp.cpp). A band
/// gives for every row i = 0..n1 the columns lo[i] <= j <= hi[i] that may be on
/// the path; nodes outside it are unreachable (energy +inf).
///
/// Memory: one parent entry (uint16, or int32 at depths with more than 65,535 steps) per band
/// node, plus rolling buffers of depth + 1 rows of A and depth rows of the Gram matrix
/// <q1_a, q2_b> -- never an n1 x n2 table of doubles (or floats, DpPrecision::Single). dp_table_bytes() gives the total, and
/// solve_banded checks it against DpOptions::max_table_bytes before allocating anything.
#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "align/dp_neighbourhood.hpp"
#include "align/dp_options.hpp"
#include "core/types.hpp"

namespace lieshape::align {

struct DpBand {
  /// Row i holds the columns lo[i]..hi[i]; both non-decreasing, lo[0] = 0, hi[n1] = n2.
  std::vector<int> lo, hi;

  /// Every node: the exact DP.
  static DpBand full(int n1, int n2);
  /// The nodes of `path` ((0, 0) ... (n1, n2)) and `radius` columns on either side of each; rows a
  /// step skips hold the column of the step's end node (admissible for the step, and monotone).
  static DpBand around(const std::vector<std::array<int, 2>>& path, int radius, int n1, int n2);
  int rows() const { return static_cast<int>(lo.size()) - 1; }
  /// Number of nodes in the band.
  double nodes() const;
  /// Throws InvalidArgument unless the band is well formed for n1 x n2 segments.
  void validate(int n1, int n2) const;
};

/// The arithmetic of the recursion. Double is the DP's reference arithmetic (the exact DP, the
/// thesis's numbers). Single rounds the inputs, the Gram rows, the local energies (3.26) and A to
/// float and runs the same recursion on twice as many SIMD lanes. Each local E^2 is then off by
/// about 1e-7 (s1 + s2) (the cancellation in (3.26); s1, s2 the step's two |q|^2 integrals) and
/// each sum A + E by 6e-8 A, so the double energy of the path it picks exceeds the band's optimum
/// by at most about 1.2e-7 (path steps) A(n1, n2) -- fit for finding a path, not for reporting its
/// energy (the multi-resolution DP re-solves around its path in double, multires_dp.hpp). Depths
/// whose steps need int32 parents (more than 65,535 steps) always run in double.
enum class DpPrecision { Double, Single };

/// Bytes solve_banded allocates for `band` at `depth` with d-dimensional SRVTs (with
/// `all_rows`: what BandedResolver allocates, which keeps A at every node).
double dp_table_bytes(const DpBand& band, int n2, int depth, long dimension, bool all_rows = false,
                      DpPrecision precision = DpPrecision::Double);

struct BandedSolution {
  std::vector<std::array<int, 2>> path;  ///< (0, 0) ... (n1, n2)
  double energy = 0.0;
};

/// Sees each relaxation (3.29) of solve_banded before it is applied: row i, the step's index into
/// `steps`, nodes (i, jlo) .. (i, jlo + len - 1), their local energies (E or E^2 of 3.26, plus
/// lambda Psi) and the predecessors' A(i - di, j - dj). For teaching (dp_trace.hpp).
using DpObserver = std::function<void(int i, int step, int jlo, int len, const double* energy, const double* a_prev)>;

/// The optimal path within `band` between piecewise-constant SRVT rows q1 (n1 x d) and q2
/// (n2 x d) on uniform grids, for the steps of dp_steps(options.depth). Throws ResourceLimit
/// (before allocating) when dp_table_bytes exceeds options.max_table_bytes. When no path inside
/// the band reaches (n1, n2) the solution has energy +inf and an empty path. `what` names the
/// inputs in messages; `observer`, if given, sees every relaxation (double precision only);
/// `grid1`, if given, is q1's grid (n1 + 1 values; see Conventions).
BandedSolution solve_banded(const RowMatrix& q1, const RowMatrix& q2, const DpOptions& options,
                            const std::vector<DpStep>& steps, const DpBand& band, const std::string& what,
                            const DpObserver* observer = nullptr, DpPrecision precision = DpPrecision::Double,
                            const VectorXd* grid1 = nullptr);

/// solve_banded for a sequence of bands on the same inputs (the multi-resolution DP's widening
/// re-solves). It keeps A at every band node (8 more bytes per node, 4 in single precision), so a solve recomputes only
/// the rows from the first row whose band differs from the previous solve's: A at row i depends
/// only on rows < i and on the band up to row i. A band whose kept tables would exceed
/// options.max_table_bytes is solved in full with rolling rows instead, as solve_banded (so the
/// resolver never refuses what solve_banded accepts). Each result equals solve_banded's on the
/// same band, bit for bit (tested). q1, q2, options and steps must outlive the resolver.
class BandedResolver {
 public:
  BandedResolver(const RowMatrix& q1, const RowMatrix& q2, const DpOptions& options,
                 const std::vector<DpStep>& steps, std::string what,
                 DpPrecision precision = DpPrecision::Double);
  ~BandedResolver();
  BandedResolver(const BandedResolver&) = delete;
  BandedResolver& operator=(const BandedResolver&) = delete;

  /// As solve_banded (same checks and limit).
  BandedSolution solve(const DpBand& band);
  /// Bytes solve(band) allocates: the kept tables, or solve_banded's where those exceed the limit.
  double table_bytes(const DpBand& band) const;
  /// The first row the last solve recomputed (0 for the first solve).
  int resumed_from() const;
  /// A (3.29) at the nodes of the last solve's band, +inf where unreachable: a view of the
  /// resolver's tables, valid until its next solve; empty when that solve kept rolling rows only
  /// (over the limit).
  class NodeEnergies {
   public:
    NodeEnergies() = default;
    NodeEnergies(const float* f, const double* d, const size_t* offset, const int* lo)
        : f_(f), d_(d), offset_(offset), lo_(lo) {}
    bool empty() const { return offset_ == nullptr; }
    /// A(i, j) for a node (i, j) of the band.
    double at(int i, int j) const {
      const size_t k = offset_[i] + static_cast<size_t>(j - lo_[i]);
      return f_ ? static_cast<double>(f_[k]) : d_[k];
    }

   private:
    const float* f_ = nullptr;
    const double* d_ = nullptr;
    const size_t* offset_ = nullptr;  // the resolver's row offsets
    const int* lo_ = nullptr;         // the band's first column per row
  };
  NodeEnergies node_energies() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The register width the DP's step kernels run at: "avx512", "avx2" or "sse2" on x86-64 (the
/// widest this CPU has, chosen at the first solve), "128-bit" elsewhere (wasm SIMD128, NEON). All
/// give bit-identical results. The environment variable LIESHAPE_DP_KERNEL, read at the first solve,
/// picks a narrower one for measurements (an unknown name is an error at that solve).
std::string dp_kernel();
/// The kernels this CPU can run, widest first.
std::vector<std::string> dp_kernels_supported();
/// For tests and benchmarks: run the step kernels at `name` (one of dp_kernels_supported()) from
/// now on, in every thread. Throws InvalidArgument for another name.
void set_dp_kernel(const std::string& name);

}  // namespace lieshape::align
