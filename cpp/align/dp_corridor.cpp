#include "align/dp_corridor.hpp"

#include <cmath>
#include <limits>

namespace lieshape::align {

double corridor_bytes(const DpBand& band, int n2, const DpOptions& options, long dimension, DpPrecision precision) {
  // The reversed solve's kept tables and the reversed curves.
  return dp_table_bytes(band, n2, options.depth, dimension, true, precision) + 8.0 * dimension * (band.rows() + n2);
}

std::optional<DpCorridor> near_optimal_corridor(const RowMatrix& q1, const RowMatrix& q2, const DpOptions& options,
                                                const std::vector<DpStep>& steps, const DpBand& band,
                                                const BandedResolver& forward, double slack,
                                                const std::string& what, DpPrecision precision) {
  const int n1 = static_cast<int>(q1.rows()), n2 = static_cast<int>(q2.rows());
  // The reversed band: row n1 - i holds columns n2 - hi[i] .. n2 - lo[i].
  DpBand rev;
  rev.lo.resize(band.lo.size());
  rev.hi.resize(band.hi.size());
  for (int i = 0; i <= n1; ++i) {
    rev.lo[static_cast<size_t>(n1 - i)] = n2 - band.hi[static_cast<size_t>(i)];
    rev.hi[static_cast<size_t>(n1 - i)] = n2 - band.lo[static_cast<size_t>(i)];
  }
  if (forward.table_bytes(band) + corridor_bytes(rev, n2, options, q1.cols(), precision) > options.max_table_bytes)
    return std::nullopt;  // both solves' tables together over the limit
  const BandedResolver::NodeEnergies a = forward.node_energies();
  if (a.empty()) return std::nullopt;
  const RowMatrix r1 = q1.colwise().reverse(), r2 = q2.colwise().reverse();
  BandedResolver backward(r1, r2, options, steps, what + " (reversed)", precision);
  const BandedSolution back = backward.solve(rev);
  const BandedResolver::NodeEnergies b = backward.node_energies();
  if (b.empty() || back.path.empty()) return std::nullopt;

  const double optimum = a.at(n1, n2);
  if (!std::isfinite(optimum)) return std::nullopt;
  const double bound = optimum * (1.0 + slack);
  DpCorridor c;
  c.jmin.assign(static_cast<size_t>(n1) + 1, std::numeric_limits<int>::max());
  c.jmax.assign(static_cast<size_t>(n1) + 1, std::numeric_limits<int>::min());
  for (int i = 0; i <= n1; ++i) {
    const size_t r = static_cast<size_t>(i);
    for (int j = band.lo[r]; j <= band.hi[r]; ++j) {
      const double through = a.at(i, j) + b.at(n1 - i, n2 - j);
      if (through <= bound) {
        c.jmin[r] = std::min(c.jmin[r], j);
        c.jmax[r] = std::max(c.jmax[r], j);
      }
    }
  }
  return c;
}

}  // namespace lieshape::align
