#include "align/dp_trace.hpp"

#include <limits>
#include <string>

#include "align/banded_dp.hpp"
#include "core/error.hpp"

namespace lieshape::align {

DpTrace trace_dp(const srvt::Srvt& q1, const srvt::Srvt& q2, const DpOptions& options) {
  const std::vector<DpStep> steps = checked_dp_steps(q1, q2, options);
  const int n1 = static_cast<int>(q1.q.rows()), n2 = static_cast<int>(q2.q.rows());
  if (n1 > kMaxTraceSegments || n2 > kMaxTraceSegments)
    throw InvalidArgument("the DP trace is for small pairs: at most " + std::to_string(kMaxTraceSegments) +
                          " segments per curve, got " + std::to_string(n1) + " and " + std::to_string(n2));
  if (!is_uniform_grid(q1.grid) || !is_uniform_grid(q2.grid))
    throw InvalidArgument("the DP trace needs curves sampled on uniform grids");
  if (options.thesis_quirks && q1.grid.size() != q2.grid.size())
    throw InvalidArgument("the DP trace with thesis quirks needs curves with the same number of samples");

  DpTrace t;
  t.n1 = n1;
  t.n2 = n2;
  t.nodes.resize(static_cast<size_t>(n1 + 1) * static_cast<size_t>(n2 + 1));
  const DpObserver record = [&](int i, int step, int jlo, int len, const double* energy, const double* a_prev) {
    const DpStep& st = steps[static_cast<size_t>(step)];
    for (int u = 0; u < len; ++u) {
      const int j = jlo + u;
      t.nodes[static_cast<size_t>(i) * (n2 + 1) + j].candidates.push_back({i - st.di, j - st.dj, energy[u], a_prev[u] + energy[u]});
    }
  };
  const BandedSolution b = solve_banded(q1.q, q2.q, options, steps, DpBand::full(n1, n2),
                                        "between curves of " + std::to_string(n1 + 1) + " and " + std::to_string(n2 + 1) + " samples",
                                        &record);
  if (b.path.empty()) throw InvalidArgument("the DP found no admissible path (non-finite energy)");
  // The minimum of (3.29) as the recursion takes it: a candidate replaces the best only when smaller.
  for (DpTraceNode& node : t.nodes) {
    node.value = node.candidates.empty() ? std::numeric_limits<double>::infinity() : node.candidates[0].total;
    node.chosen = node.candidates.empty() ? -1 : 0;
    for (size_t c = 1; c < node.candidates.size(); ++c)
      if (node.candidates[c].total < node.value) {
        node.value = node.candidates[c].total;
        node.chosen = static_cast<int>(c);
      }
  }
  t.nodes[0].value = 0.0;
  t.path = b.path;
  t.energy = b.energy;
  return t;
}

}  // namespace lieshape::align
