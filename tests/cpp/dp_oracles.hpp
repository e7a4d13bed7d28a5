#pragma once
// Slow, obviously-correct DP implementations used as oracles for align/elastic_dp.cpp.
//  - brute_force_dp: every node, every predecessor in the window, local energy by integrating
//    ||q1(s) - sqrt(phi') q2(phi(s))||^2 over the pieces between all breakpoints, evaluating both
//    piecewise-constant functions at each piece's midpoint (no Gram matrix, no crossing tables).
//  - thesis_literal_dp: a line-by-line port of the thesis's Python (SO3/utils/
//    reparameterization_utils.py: local_cost, L2_metric with numpy broadcasting, dynamic,
//    predecessors) on a shared grid.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "align/elastic_dp.hpp"

namespace lieshape::testutil {

struct OracleSolution {
  double energy;
  std::vector<std::array<int, 2>> path;
};

inline int segment_at(const Eigen::VectorXd& grid, double x) {
  int k = static_cast<int>(std::upper_bound(grid.data(), grid.data() + grid.size(), x) - grid.data()) - 1;
  return std::clamp(k, 0, static_cast<int>(grid.size()) - 2);
}

template <typename Cost>
OracleSolution run_naive_dp(int n1, int n2, int depth, Cost&& cost) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> A(n1 + 1, std::vector<double>(n2 + 1, inf));
  std::vector<std::vector<std::array<int, 2>>> P(n1 + 1, std::vector<std::array<int, 2>>(n2 + 1, {-1, -1}));
  A[0][0] = 0.0;
  for (int i = 0; i <= n1; ++i)
    for (int j = 0; j <= n2; ++j) {
      if (i == 0 && j == 0) continue;
      for (int k = std::max(0, i - depth); k < i; ++k)
        for (int l = std::max(0, j - depth); l < j; ++l) {
          if (std::gcd(i - k, j - l) != 1) continue;
          const double c = cost(k, l, i, j) + A[k][l];
          if (A[i][j] > c) {
            A[i][j] = c;
            P[i][j] = {k, l};
          }
        }
    }
  OracleSolution sol{A[n1][n2], {{n1, n2}}};
  while (sol.path.back() != std::array<int, 2>{0, 0}) sol.path.push_back(P[sol.path.back()[0]][sol.path.back()[1]]);
  std::reverse(sol.path.begin(), sol.path.end());
  return sol;
}

// The local energy of the step (k, l) -> (i, j) by integration over all breakpoints.
inline double brute_force_edge(const srvt::Srvt& q1, const srvt::Srvt& q2, const align::DpOptions& opt, int k, int l,
                               int i, int j) {
  const Eigen::VectorXd &s = q1.grid, &t = q2.grid;
  {
    const double slope = (t[j] - t[l]) / (s[i] - s[k]);
    std::vector<double> cuts;
    for (int a = k; a <= i; ++a) cuts.push_back(s[a]);
    for (int b = l + 1; b < j; ++b) cuts.push_back(s[k] + (t[b] - t[l]) / slope);
    std::sort(cuts.begin(), cuts.end());
    double e2 = 0.0;
    for (size_t p = 0; p + 1 < cuts.size(); ++p) {
      const double mid = 0.5 * (cuts[p] + cuts[p + 1]);
      const int a = segment_at(s, mid);
      const int b = segment_at(t, t[l] + (mid - s[k]) * slope);
      e2 += (cuts[p + 1] - cuts[p]) * (q1.q.row(a) - std::sqrt(slope) * q2.q.row(b)).squaredNorm();
    }
    double e = opt.energy == align::DpEnergy::SumOfNorms ? std::sqrt(e2) : e2;
    double psi = 0.0;
    for (int m = k + 1; m <= i; ++m) {
      const double phi = t[l] + (s[m] - s[k]) * slope;
      psi += (phi - s[m]) * (phi - s[m]);
    }
    return e + opt.lambda * psi;
  }
}

inline OracleSolution brute_force_dp(const srvt::Srvt& q1, const srvt::Srvt& q2, const align::DpOptions& opt) {
  auto cost = [&](int k, int l, int i, int j) { return brute_force_edge(q1, q2, opt, k, l, i, j); };
  return run_naive_dp(static_cast<int>(q1.q.rows()), static_cast<int>(q2.q.rows()), opt.depth, cost);
}

// numpy.linspace(start, stop, num)
inline std::vector<double> np_linspace(double start, double stop, int num) {
  std::vector<double> y(num);
  const double step = (stop - start) / (num - 1);
  for (int n = 0; n < num; ++n) y[n] = n * step + start;
  y[num - 1] = stop;
  return y;
}

// L2_metric(q0, q1, I0, I1) of the thesis's code, with numpy broadcasting in the equal-grid branch.
inline double thesis_l2_metric(const std::vector<Eigen::RowVectorXd>& q0, const std::vector<Eigen::RowVectorXd>& q1,
                               const std::vector<double>& I0, const std::vector<double>& I1) {
  if (I0 == I1) {
    const size_t rows = std::max(q0.size(), q1.size());
    double sum = 0.0;
    for (size_t r = 0; r < rows; ++r)
      sum += (q0[std::min(r, q0.size() - 1)] - q1[std::min(r, q1.size() - 1)]).squaredNorm() * (I0[1] - I0[0]);
    return std::sqrt(sum);
  }
  std::vector<double> I(I0);
  I.insert(I.end(), I1.begin(), I1.end());
  std::sort(I.begin(), I.end());
  I.erase(std::unique(I.begin(), I.end()), I.end());
  size_t i = 0, j = 0;
  double sum = 0.0;
  for (size_t k = 0; k + 1 < I.size(); ++k) {
    sum += (I[k + 1] - I[k]) * (q0[i] - q1[j]).squaredNorm();
    if (I0[i + 1] <= I[k + 1]) ++i;
    if (I1[j + 1] <= I[k + 1]) ++j;
  }
  return std::sqrt(sum);
}

inline OracleSolution thesis_literal_dp(const RowMatrix& q0, const RowMatrix& q1, const Eigen::VectorXd& I,
                                        int depth, double lambda) {
  const int M = static_cast<int>(I.size());
  auto cost = [&](int k, int l, int i, int j) {
    double reg = 0.0;
    for (int m = k + 1; m <= i; ++m) {
      const double w = l + (I[m] - k) * (j - l) / static_cast<double>(i - k);
      reg += (w - I[m]) * (w - I[m]);
    }
    const double c = std::sqrt((I[j] - I[l]) / (I[i] - I[k]));
    std::vector<Eigen::RowVectorXd> a, b;
    for (int r = k; r <= std::min(i, M - 2); ++r) a.push_back(q0.row(r));
    for (int r = l; r <= std::min(j, M - 2); ++r) b.push_back(c * q1.row(r));
    std::vector<double> I0(I.data() + k, I.data() + i + 1);
    return thesis_l2_metric(a, b, I0, np_linspace(I[k], I[i], j - l + 1)) + lambda * reg;
  };
  return run_naive_dp(M - 1, M - 1, depth, cost);
}

}  // namespace lieshape::testutil
