// Truncated tensor algebra and path signatures: (4.5)-(4.9), (4.14)-(4.19), Chen's identity,
// reparameterisation invariance, bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <random>

#include "core/error.hpp"
#include "signature/log_signature.hpp"
#include "signature/path_signature.hpp"
#include "signature/signature_steps.hpp"
#include "signature/tensor_algebra.hpp"

using namespace lieshape;
using namespace lieshape::signature;

namespace {

RowMatrix random_path(int points, int dim, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 0.6);
  RowMatrix p(points, dim);
  for (int r = 0; r < points; ++r)
    for (int c = 0; c < dim; ++c) p(r, c) = n(rng);
  return p;
}

TruncatedTensor random_tensor(const TensorShape& s, unsigned seed, double scalar) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  VectorXd c(static_cast<Eigen::Index>(s.size()));
  for (Eigen::Index i = 0; i < c.size(); ++i) c[i] = u(rng);
  c[0] = scalar;
  return TruncatedTensor(s, c);
}

// Letters of the word at in-level index `index` of level m (first letter most significant).
std::vector<int> letters(std::size_t index, int m, int d) {
  std::vector<int> w(static_cast<size_t>(m));
  for (int k = m - 1; k >= 0; --k) {
    w[static_cast<size_t>(k)] = static_cast<int>(index % static_cast<size_t>(d));
    index /= static_cast<size_t>(d);
  }
  return w;
}

// Independent product: c(w) = sum over deconcatenations w = u v of a(u) b(v).
TruncatedTensor product_by_words(const TruncatedTensor& a, const TruncatedTensor& b) {
  const TensorShape& s = a.shape();
  TruncatedTensor c(s);
  for (int m = 0; m <= s.level(); ++m)
    for (std::size_t w = 0; w < s.level_size(m); ++w) {
      double sum = 0.0;
      for (int k = 0; k <= m; ++k) {  // |u| = k
        const std::size_t tail = s.level_size(m - k);
        sum += a.level(k)[static_cast<Eigen::Index>(w / tail)] * b.level(m - k)[static_cast<Eigen::Index>(w % tail)];
      }
      c.level(m)[static_cast<Eigen::Index>(w)] = sum;
    }
  return c;
}

double max_abs_diff(const TruncatedTensor& a, const TruncatedTensor& b) {
  return (a.coefficients() - b.coefficients()).cwiseAbs().maxCoeff();
}

RowMatrix reversed(const RowMatrix& p) { return p.colwise().reverse(); }

RowMatrix concatenated(const RowMatrix& a, const RowMatrix& b) {  // shares a's last point
  RowMatrix out(a.rows() + b.rows() - 1, a.cols());
  out.topRows(a.rows()) = a;
  for (Eigen::Index r = 1; r < b.rows(); ++r) out.row(a.rows() + r - 1) = b.row(r) - b.row(0) + a.row(a.rows() - 1);
  return out;
}

}  // namespace

TEST(TensorShape, SizesAndOffsetsFollowEq45) {
  for (int d : {1, 2, 3, 7}) {
    for (int L : {1, 2, 3, 5}) {
      const TensorShape s(d, L);
      std::size_t expected = 0, power = 1;
      for (int m = 0; m <= L; ++m) {
        EXPECT_EQ(s.level_offset(m), expected);
        EXPECT_EQ(s.level_size(m), power);
        expected += power;
        power *= static_cast<std::size_t>(d);
      }
      EXPECT_EQ(s.size(), expected);
      if (d > 1) {  // (4.5): M = d (d^L - 1) / (d - 1)
        const std::size_t dL = power / static_cast<std::size_t>(d);  // d^L
        EXPECT_EQ(s.signature_length(), static_cast<std::size_t>(d) * (dL - 1) / static_cast<std::size_t>(d - 1));
        const double M = d * (std::pow(double(d), L) - 1.0) / (d - 1.0);
        EXPECT_DOUBLE_EQ(static_cast<double>(s.signature_length()), M);
      } else {
        EXPECT_EQ(s.signature_length(), static_cast<std::size_t>(L));
      }
    }
  }
}

TEST(TensorShape, RejectsBadAndHugeShapesBeforeAllocating) {
  EXPECT_THROW(TensorShape(3, 0), InvalidArgument);
  EXPECT_THROW(TensorShape(3, -2), InvalidArgument);
  EXPECT_THROW(TensorShape(0, 2), InvalidArgument);
  EXPECT_THROW(TensorShape(1000, 10), ResourceLimit);
  EXPECT_THROW(TensorShape(69, 5), ResourceLimit);
  EXPECT_THROW(TensorShape(INT_MAX, INT_MAX), ResourceLimit);
  EXPECT_THROW(TensorShape(1, INT_MAX), ResourceLimit);
  EXPECT_NO_THROW(TensorShape(69, 4));
  try {
    TensorShape(1000, 10);
    FAIL() << "d = 1000, L = 10 accepted";
  } catch (const ResourceLimit& e) {
    EXPECT_NE(std::string(e.what()).find("dimension 1000"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("level 10"), std::string::npos) << e.what();
  }
  // A path whose signature would not fit: a clear ResourceLimit, not std::bad_alloc.
  const RowMatrix wide = random_path(2, 1000, 1);
  EXPECT_THROW(path_signature(wide, 10), ResourceLimit);
  EXPECT_THROW(path_signature(random_path(3, 69, 1), 5), ResourceLimit);
}

TEST(TensorAlgebra, ProductMatchesDeconcatenationFormulaAndIsAssociative) {
  const TensorShape s(3, 4);
  const auto a = random_tensor(s, 1, 0.7), b = random_tensor(s, 2, -1.3), c = random_tensor(s, 3, 2.0);
  EXPECT_LT(max_abs_diff(a * b, product_by_words(a, b)), 1e-14);
  EXPECT_LT(max_abs_diff((a * b) * c, a * (b * c)), 1e-13);
  EXPECT_EQ((TruncatedTensor::unit(s) * a).coefficients(), a.coefficients());
  EXPECT_EQ((a * TruncatedTensor::unit(s)).coefficients(), a.coefficients());
  EXPECT_THROW(a * TruncatedTensor(TensorShape(3, 3)), DimensionMismatch);
  EXPECT_THROW(a * TruncatedTensor(TensorShape(2, 4)), DimensionMismatch);
}

TEST(TensorAlgebra, ExpIsItsSeriesAndLogInvertsIt) {
  const TensorShape s(2, 5);
  for (unsigned seed = 10; seed < 14; ++seed) {
    TruncatedTensor x = random_tensor(s, seed, 0.0);
    // exp(x) = sum_n x^n / n! by repeated products
    TruncatedTensor series = TruncatedTensor::unit(s), power = TruncatedTensor::unit(s);
    double factorial = 1.0;
    for (int n = 1; n <= s.level(); ++n) {
      power = power * x;
      factorial *= n;
      series += (1.0 / factorial) * power;
    }
    EXPECT_LT(max_abs_diff(tensor_exp(x), series), 1e-14);
    EXPECT_LT(max_abs_diff(tensor_log(tensor_exp(x)), x), 1e-13);
    // exp(x) exp(-x) = 1 (4.14 for the exponential)
    EXPECT_LT(max_abs_diff(tensor_exp(x) * tensor_exp(-1.0 * x), TruncatedTensor::unit(s)), 1e-13);
  }
  // (4.19) with lambda_0 != 1: log x = log(lambda_0) + log(x / lambda_0)
  const TruncatedTensor y = random_tensor(s, 20, 2.5);
  const TruncatedTensor ly = tensor_log(y);
  EXPECT_NEAR(ly.scalar(), std::log(2.5), 1e-15);
  EXPECT_LT(max_abs_diff(tensor_exp(ly), y), 1e-13);
  // (4.20): log of 1 + sum_k lambda^k/k! e_1^k is lambda e_1
  const TensorShape s1(3, 6);
  TruncatedTensor e(s1);
  const double lambda = 0.8;
  double term = 1.0;
  for (int k = 0; k <= 6; ++k) {
    e.level(k)[0] = term;  // e_1^{(x)k} is the word 1...1, index 0 of level k
    term *= lambda / (k + 1);
  }
  TruncatedTensor expected = TruncatedTensor::from_vector(s1, (VectorXd(3) << lambda, 0, 0).finished());
  EXPECT_LT(max_abs_diff(tensor_log(e), expected), 1e-15);
}

TEST(TensorAlgebra, LogRejectsNonPositiveScalar) {
  const TensorShape s(2, 3);
  EXPECT_THROW(tensor_log(TruncatedTensor(s)), InvalidArgument);
  EXPECT_THROW(tensor_log(random_tensor(s, 1, -1.0)), InvalidArgument);
  EXPECT_THROW(tensor_log(random_tensor(s, 1, NAN)), InvalidArgument);
  EXPECT_THROW(TruncatedTensor(s, VectorXd::Zero(5)), DimensionMismatch);
}

TEST(TensorAlgebra, SegmentExpUpdateEqualsProductWithExp) {
  for (int L : {1, 2, 3, 5}) {
    const TensorShape s(3, L);
    const TruncatedTensor S = random_tensor(s, 30 + L, 1.7);  // not group-like on purpose
    const VectorXd delta = (VectorXd(3) << 0.3, -1.1, 0.45).finished();
    TruncatedTensor updated = S;
    multiply_by_segment_exp(updated, delta);
    EXPECT_LT(max_abs_diff(updated, S * tensor_exp(TruncatedTensor::from_vector(s, delta))), 1e-14) << L;
  }
  TruncatedTensor S = TruncatedTensor::unit(TensorShape(3, 2));
  EXPECT_THROW(multiply_by_segment_exp(S, VectorXd::Ones(2)), DimensionMismatch);
}

TEST(PathSignature, OneSegmentIsExpWithCoefficientsOfEq46) {
  const int d = 3, L = 4;
  const VectorXd a = (VectorXd(3) << 0.7, -0.4, 1.3).finished();
  RowMatrix path(2, d);
  path.row(0) << 0.2, 0.1, -0.5;
  path.row(1) = path.row(0) + a.transpose();
  const TruncatedTensor S = path_signature(path, L);
  double factorial = 1.0;
  for (int m = 0; m <= L; ++m) {
    if (m > 0) factorial *= m;
    for (std::size_t w = 0; w < S.shape().level_size(m); ++w) {
      double product = 1.0;
      for (int letter : letters(w, m, d)) product *= a[letter];
      EXPECT_NEAR(S.level(m)[static_cast<Eigen::Index>(w)], product / factorial, 1e-15) << m << " " << w;
    }
  }
}

TEST(PathSignature, ChensIdentityEq48) {
  const RowMatrix p = random_path(9, 3, 42);
  const TruncatedTensor whole = path_signature(p, 4);
  for (int k : {1, 4, 7}) {
    const TruncatedTensor first = path_signature(p.topRows(k + 1), 4);
    const TruncatedTensor second = path_signature(p.bottomRows(p.rows() - k), 4);
    EXPECT_LT(max_abs_diff(first * second, whole), 1e-13) << k;
  }
  // (4.15): S(x * y) = S(x) (x) S(y) for a concatenation of two different paths
  const RowMatrix q = random_path(5, 3, 43);
  EXPECT_LT(max_abs_diff(path_signature(concatenated(p, q), 4), path_signature(p, 4) * path_signature(q, 4)), 1e-13);
}

TEST(PathSignature, InvariantUnderReparameterisationAndTranslation) {
  const RowMatrix p = random_path(6, 4, 7);
  // Extra points on the segments (and a repeated point) trace the same path at another speed.
  RowMatrix refined;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::RowVectorXd> pts;
  for (Eigen::Index k = 0; k + 1 < p.rows(); ++k) {
    pts.push_back(p.row(k));
    std::vector<double> ts{u(rng), u(rng), u(rng)};
    std::sort(ts.begin(), ts.end());
    for (double t : ts) pts.push_back((1 - t) * p.row(k) + t * p.row(k + 1));
    if (k == 2) pts.push_back(pts.back());
  }
  pts.push_back(p.row(p.rows() - 1));
  refined.resize(static_cast<Eigen::Index>(pts.size()), 4);
  for (size_t i = 0; i < pts.size(); ++i) refined.row(static_cast<Eigen::Index>(i)) = pts[i];
  EXPECT_LT(max_abs_diff(path_signature(refined, 4), path_signature(p, 4)), 1e-13);
  const RowMatrix shifted = p.rowwise() + Eigen::RowVectorXd::Constant(4, 3.5);
  EXPECT_LT(max_abs_diff(path_signature(shifted, 4), path_signature(p, 4)), 1e-13);
}

TEST(PathSignature, PathFollowedByItsReverseHasTrivialSignatureEq416) {
  const RowMatrix p = random_path(8, 3, 99);
  const TensorShape s(3, 5);
  EXPECT_LT(max_abs_diff(path_signature(concatenated(p, reversed(p)), 5), TruncatedTensor::unit(s)), 1e-12);
  EXPECT_LT(max_abs_diff(path_signature(p, 5) * path_signature(reversed(p), 5), TruncatedTensor::unit(s)), 1e-12);
  // but not for a different path (the test can fail)
  EXPECT_GT(max_abs_diff(path_signature(p, 5), TruncatedTensor::unit(s)), 1e-2);
}

TEST(PathSignature, SinglePointAndIncrementsForm) {
  const RowMatrix one = random_path(1, 3, 5);
  EXPECT_EQ(path_signature(one, 3).coefficients(), TruncatedTensor::unit(TensorShape(3, 3)).coefficients());
  const RowMatrix p = random_path(5, 3, 6);
  const RowMatrix inc = p.bottomRows(4) - p.topRows(4);
  EXPECT_LT(max_abs_diff(increments_signature(inc, 3, 3), path_signature(p, 3)), 1e-14);
  EXPECT_EQ(increments_signature(RowMatrix(0, 3), 3, 3).coefficients(),
            TruncatedTensor::unit(TensorShape(3, 3)).coefficients());
}

TEST(PathSignature, BadInputIsRejectedWithItsPosition) {
  EXPECT_THROW(path_signature(RowMatrix(0, 3), 2), InvalidArgument);
  EXPECT_THROW(path_signature(RowMatrix(4, 0), 2), InvalidArgument);
  EXPECT_THROW(path_signature(random_path(3, 2, 1), 0), InvalidArgument);
  RowMatrix p = random_path(4, 3, 1);
  p(2, 1) = NAN;
  try {
    path_signature(p, 2);
    FAIL() << "NaN accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("row 2, column 1"), std::string::npos) << e.what();
  }
  p(2, 1) = INFINITY;
  EXPECT_THROW(path_signature(p, 2), InvalidArgument);
  EXPECT_THROW(increments_signature(random_path(3, 2, 1), 3, 2), DimensionMismatch);
}

// The teaching walk-through: each step is what the formulas say, and the end equals
// path_signature / log_signature exactly.
TEST(SignatureSteps, EachStepFollowsItsEquationAndTheEndIsTheLibrarys) {
  RowMatrix pts(4, 2);
  pts << 0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.5, 1.5;
  const SignatureSteps s = signature_steps(pts, 3);
  ASSERT_EQ(s.segments.size(), 3u);
  ASSERT_EQ(s.partial.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const VectorXd d = (pts.row(k + 1) - pts.row(k)).transpose();
    EXPECT_EQ(s.increments.row(k), pts.row(k + 1) - pts.row(k));
    // exp(Δ) (4.6): level m is Δ^{⊗m} / m!
    EXPECT_NEAR(s.segments[static_cast<size_t>(k)].level(2)[1], d[0] * d[1] / 2.0, 1e-15);
    EXPECT_NEAR(s.segments[static_cast<size_t>(k)].level(3)[0], d[0] * d[0] * d[0] / 6.0, 1e-15);
    // Chen (4.8): S_k = S_{k-1} ⊗ exp(Δ_k)
    const TruncatedTensor expected = k == 0 ? s.segments[0] : s.partial[static_cast<size_t>(k) - 1] * s.segments[static_cast<size_t>(k)];
    EXPECT_LT((s.partial[static_cast<size_t>(k)].coefficients() - expected.coefficients()).norm(), 1e-14);
  }
  EXPECT_EQ(s.partial.back().coefficients(), path_signature(pts, 3).coefficients());
  EXPECT_EQ(s.lyndon, log_signature(pts, 3));
  // log S is a Lie element: level 2 antisymmetric, its [1,2] coordinate the Lévy area
  // (1/2) ∮ x dy - y dx of the path closed by its chord.
  const auto L2 = s.log.level(2);
  EXPECT_NEAR(L2[0], 0.0, 1e-15);
  EXPECT_NEAR(L2[3], 0.0, 1e-15);
  EXPECT_NEAR(L2[1], -L2[2], 1e-15);
  double area = 0.0;  // shoelace of the polygon closed by the chord back to x_0
  for (int k = 0; k < 4; ++k) {
    const int n = (k + 1) % 4;
    area += pts(k, 0) * pts(n, 1) - pts(n, 0) * pts(k, 1);
  }
  EXPECT_NEAR(s.lyndon[2], 0.5 * area, 1e-15);
  EXPECT_NEAR(s.lyndon[2], L2[1], 1e-15);
  // Refusals name the problem.
  EXPECT_THROW(signature_steps(pts.topRows(1), 2), InvalidArgument);
  RowMatrix bad = pts;
  bad(2, 1) = std::nan("");
  EXPECT_THROW(signature_steps(bad, 2), InvalidArgument);
  EXPECT_THROW(signature_steps(RowMatrix::Zero(65, 2), 2), InvalidArgument);
  EXPECT_THROW(signature_steps(RowMatrix::Zero(3, 4), 6), ResourceLimit);
}
