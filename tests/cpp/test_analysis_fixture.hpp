#pragma once
// Matrices built from the oracle points of test_analysis_oracles.hpp, plus small helpers shared by
// the analysis tests.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/types.hpp"
#include "test_analysis_oracles.hpp"

namespace lieshape::testana {

inline RowMatrix oracle_matrix(bool l1) {
  RowMatrix D(14, 14);
  for (int i = 0; i < 14; ++i)
    for (int j = 0; j < 14; ++j) {
      double s = 0.0;
      for (int c = 0; c < 3; ++c) {
        const double d = oracle::kPoints[i][c] - oracle::kPoints[j][c];
        s += l1 ? std::abs(d) : d * d;
      }
      D(i, j) = l1 ? s : std::sqrt(s);
    }
  return D;
}
inline RowMatrix euclidean_oracle_matrix() { return oracle_matrix(false); }
inline RowMatrix l1_oracle_matrix() { return oracle_matrix(true); }

inline std::vector<int> labels(const int (&a)[14]) { return std::vector<int>(a, a + 14); }

inline RowMatrix square(const double* data, int n) {
  RowMatrix M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = data[i * n + j];
  return M;
}

}  // namespace lieshape::testana
