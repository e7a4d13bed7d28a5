// SRVT (2.12, 3.8), both normalisations; inverse SRVT (3.10-3.14); L2 distance and d_P, d_P*
// (2.13, 2.16) on different grids.
#include <gtest/gtest.h>

#include <random>

#include "core/error.hpp"
#include "srvt/l2_distance.hpp"
#include "srvt/srvt.hpp"
#include "srvt/unit_length.hpp"
#include "test_support.hpp"

using namespace lieshape;
using namespace lieshape::srvt;
using curve::DiscreteCurve;
using lie::GroupKind;
using lie::ProductGroup;
using lie::ProductElement;

namespace {
double curve_distance(const DiscreteCurve& a, const DiscreteCurve& b) {
  double m = 0.0;
  for (int k = 0; k < a.size(); ++k) m = std::max(m, (a.point(k) * b.point(k).inverse()).log().norm());
  return m;
}

std::vector<SrvtOptions> all_options() {
  std::vector<SrvtOptions> out;
  for (auto norm : {SrvtNormalization::Product, SrvtNormalization::PerFactor})
    for (double w : {1.0, 2.0, 4.0}) out.push_back({norm, lie::AlgebraMetric{w}, 0.0, std::nullopt});
  // The thesis's code: divide by the Frobenius norm, compare Euclidean vee coordinates.
  out.push_back({SrvtNormalization::PerFactor, lie::AlgebraMetric::euclidean(), 0.0, lie::AlgebraMetric::frobenius()});
  out.push_back({SrvtNormalization::Product, lie::AlgebraMetric{4.0}, 0.0, lie::AlgebraMetric{1.0}});
  return out;
}
}  // namespace

TEST(Srvt, DefinitionProductAndPerFactor) {
  std::mt19937_64 rng(41);
  const ProductGroup g{GroupKind::SE3, 3};
  const DiscreteCurve c = testutil::random_curve(rng, g, 10);
  const RowMatrix eta = curve::right_log_derivative(c);
  const Srvt q = srvt::srvt(c, {SrvtNormalization::Product, lie::AlgebraMetric{2.0}, 0.0});
  const Srvt qf = srvt::srvt(c, {SrvtNormalization::PerFactor, lie::AlgebraMetric{2.0}, 0.0});
  for (int k = 0; k < 9; ++k) {
    const Eigen::VectorXd e = eta.row(k).transpose();
    const double n = lie::algebra_norm(g, e, lie::AlgebraMetric{2.0});
    // ||q_k|| = sqrt(||eta_k||), direction of eta_k (3.8) in weighted coordinates.
    EXPECT_NEAR(q.q.row(k).norm(), std::sqrt(n), 1e-12);
    Eigen::VectorXd weighted = e;
    for (int i = 0; i < 3; ++i) weighted.segment<3>(6 * i) *= std::sqrt(2.0);
    EXPECT_LT((q.q.row(k).transpose() - weighted / std::sqrt(n)).norm(), 1e-12);
    for (int i = 0; i < 3; ++i) {
      const Eigen::VectorXd block = weighted.segment<6>(6 * i);
      EXPECT_LT((qf.q.row(k).segment<6>(6 * i).transpose() - block / std::sqrt(block.norm())).norm(), 1e-12);
    }
  }
}

TEST(Srvt, SeparateNormalizationMetric) {
  // q = eta / sqrt(||eta||_F) in vee coordinates, as the thesis's SRVT_single_rotation + vee.
  std::mt19937_64 rng(46);
  const ProductGroup g{GroupKind::SO3, 2};
  const DiscreteCurve c = testutil::random_curve(rng, g, 8);
  const RowMatrix eta = curve::right_log_derivative(c);
  const Srvt q = srvt::srvt(c, {SrvtNormalization::PerFactor, lie::AlgebraMetric::euclidean(), 1e-6,
                                lie::AlgebraMetric::frobenius()});
  for (int k = 0; k < 7; ++k)
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector3d e = eta.row(k).segment<3>(3 * i).transpose();
      const double frob = lie::hat(e).norm();  // Frobenius norm of the skew matrix
      EXPECT_LT((q.q.row(k).segment<3>(3 * i).transpose() - e / std::sqrt(frob)).norm(), 1e-13);
    }
}

TEST(Srvt, InverseReconstructsCurve) {
  std::mt19937_64 rng(42);
  for (GroupKind kind : {GroupKind::SO3, GroupKind::SE3}) {
    const ProductGroup g{kind, 4};
    const Eigen::VectorXd grid = testutil::random_grid(rng, 25);
    const DiscreteCurve c = testutil::random_curve(rng, g, 25, &grid);
    for (const SrvtOptions& o : all_options()) {
      const Srvt q = srvt::srvt(c, o);
      const DiscreteCurve back = inverse_srvt(q, c.point(0));
      EXPECT_LT(curve_distance(back, c), 1e-11);
      // From the identity: the curve moved to the identity (2.15).
      EXPECT_LT(curve_distance(inverse_srvt(q), curve::right_translate_to_identity(c)), 1e-11);
    }
  }
}

TEST(Srvt, ZeroVelocitySegmentsStayFinite) {
  const ProductGroup g{GroupKind::SO3, 2};
  std::mt19937_64 rng(43);
  const ProductElement a = testutil::random_element(rng, g), b = testutil::random_element(rng, g);
  // Samples 1 and 2 coincide: eta_1 = 0 (and one factor only moves in segment 0).
  ProductElement a2 = a;
  a2.rotation(1) = b.rotation(1);
  const DiscreteCurve c = DiscreteCurve::uniform(g, {a, a2, a2, b});
  for (const SrvtOptions& o : all_options()) {
    const Srvt q = srvt::srvt(c, o);
    EXPECT_TRUE(q.q.allFinite());
    EXPECT_LT(q.q.row(1).norm(), 1e-7);  // log(R R^T) of rounded R R^T is ~1e-16, not 0
    EXPECT_LT(curve_distance(inverse_srvt(q, a), c), 1e-12);
  }
  // Exactly zero velocity gives exactly zero q, no division by zero.
  RowMatrix zero = RowMatrix::Zero(2, 6);
  zero(1, 4) = 0.5;
  for (const SrvtOptions& o : all_options()) {
    const Srvt qz = srvt_from_velocities(g, curve::uniform_grid(3), zero, o);
    EXPECT_EQ(qz.q.row(0).norm(), 0.0);
    EXPECT_TRUE(qz.q.allFinite());
  }
  // The thesis's code leaves blocks with sqrt||eta|| < 1e-6 unscaled.
  SrvtOptions thesis{SrvtNormalization::PerFactor, lie::AlgebraMetric::frobenius(), 1e-6, std::nullopt};
  RowMatrix eta = RowMatrix::Zero(1, 6);
  eta(0, 0) = 1e-14;  // sqrt(sqrt(2) 1e-14) ~ 1.2e-7 < 1e-6
  eta(0, 3) = 1.0;
  const Srvt q = srvt_from_velocities(g, curve::uniform_grid(2), eta, thesis);
  EXPECT_NEAR(q.q(0, 0), std::sqrt(2.0) * 1e-14, 1e-28);
  EXPECT_NEAR(q.q(0, 3), std::sqrt(2.0) / std::pow(2.0, 0.25), 1e-15);
  EXPECT_THROW(srvt_from_velocities(g, curve::uniform_grid(2), eta, {SrvtNormalization::Product, {}, 2.0, std::nullopt}),
               InvalidArgument);
}

TEST(Srvt, ReparameterizationEquivariance) {
  // R(c o phi) = (R(c) o phi) sqrt(phi'): for a piecewise-linear phi that maps grid points to
  // grid points, c o phi's q on a segment is q(c) on the image segment times sqrt(phi').
  std::mt19937_64 rng(44);
  const ProductGroup g{GroupKind::SO3, 2};
  const DiscreteCurve c = testutil::random_curve(rng, g, 5);
  Eigen::VectorXd grid(5);
  grid << 0.0, 0.1, 0.3, 0.8, 1.0;  // c o phi has sample k = c(k/4), phi maps grid[k] -> k/4
  const DiscreteCurve cphi(g, grid, c.points());
  const Srvt q = srvt::srvt(c), qphi = srvt::srvt(cphi);
  for (int k = 0; k < 4; ++k) {
    const double slope = 0.25 / (grid[k + 1] - grid[k]);
    EXPECT_LT((qphi.q.row(k) - std::sqrt(slope) * q.q.row(k)).norm(), 1e-12);
  }
}

TEST(L2Distance, MergesDifferentGridsExactly) {
  const ProductGroup g{GroupKind::SO3, 1};
  Srvt a{g, Eigen::VectorXd(3), RowMatrix(2, 3), {}}, b{g, Eigen::VectorXd(4), RowMatrix(3, 3), {}};
  a.grid << 0, 0.5, 1;
  a.q << 1, 0, 0, 0, 1, 0;
  b.grid << 0, 0.25, 0.75, 1;
  b.q << 0, 0, 0, 1, 0, 0, 0, 0, 2;
  // pieces: [0,.25): |a0-b0|^2=1; [.25,.5): 0; [.5,.75): |a1-b1|^2=2; [.75,1): |a1-b2|^2=5
  const double expected = std::sqrt(0.25 * 1 + 0.25 * 0 + 0.25 * 2 + 0.25 * 5);
  EXPECT_NEAR(l2_distance(a, b), expected, 1e-15);
  EXPECT_NEAR(l2_distance(b, a), expected, 1e-15);
}

TEST(L2Distance, PseudometricProperties) {
  std::mt19937_64 rng(45);
  const ProductGroup g{GroupKind::SE3, 2};
  const DiscreteCurve c0 = testutil::random_curve(rng, g, 20);
  const Eigen::VectorXd grid = testutil::random_grid(rng, 31);
  const DiscreteCurve c1 = testutil::random_curve(rng, g, 31, &grid);
  const double d = d_P_star(c0, c1);
  EXPECT_GT(d, 0.1);
  EXPECT_NEAR(d, d_P_star(c1, c0), 1e-13);
  EXPECT_NEAR(d_P_star(c0, c0), 0.0, 1e-14);
  // Invariant to right translation of either curve.
  const ProductElement h = testutil::random_element(rng, g);
  std::vector<ProductElement> moved;
  for (const auto& p : c1.points()) moved.push_back(p * h);
  EXPECT_NEAR(d_P_star(c0, DiscreteCurve(g, grid, moved)), d, 1e-11);
  std::vector<ProductElement> moved0;
  for (const auto& p : c0.points()) moved0.push_back(p * h);
  EXPECT_NEAR(d_P_star(DiscreteCurve::uniform(g, moved0), c1), d, 1e-11);
  // A refined copy of a curve (same geodesic segments) has the same SRVT function.
  EXPECT_NEAR(d_P_star(c0, curve::resample(c0, curve::uniform_grid(39))), 0.0, 1e-10);
  // Mismatches are errors.
  const DiscreteCurve other = testutil::random_curve(rng, ProductGroup{GroupKind::SE3, 3}, 20);
  EXPECT_THROW(d_P(c0, other), DimensionMismatch);
}

TEST(UnitLength, RescalesSrvtToUnitNormAndKeepsDirections) {
  std::mt19937_64 rng(47);
  const ProductGroup g{GroupKind::SO3, 3};
  const DiscreteCurve c = testutil::random_curve(rng, g, 30);
  for (const SrvtOptions& o : all_options()) {
    const DiscreteCurve u = srvt::unit_length_curve(c, o);
    const Srvt qc = srvt::srvt(c, o), qu = srvt::srvt(u, o);
    double norm2 = 0.0;
    for (Eigen::Index k = 0; k < qu.q.rows(); ++k) norm2 += (qu.grid[k + 1] - qu.grid[k]) * qu.q.row(k).squaredNorm();
    EXPECT_NEAR(norm2, 1.0, 1e-10);
    // Same start, velocities parallel: eta_u = eta_c / L, so q_u = q_c / sqrt(L) for every segment.
    EXPECT_LT((u.point(0) * c.point(0).inverse()).log().norm(), 1e-15);
    double qc2 = 0.0;
    for (Eigen::Index k = 0; k < qc.q.rows(); ++k) qc2 += (qc.grid[k + 1] - qc.grid[k]) * qc.q.row(k).squaredNorm();
    EXPECT_LT((qu.q - qc.q / std::sqrt(qc2)).norm(), 1e-9);
  }
  const ProductElement e(g);
  EXPECT_THROW(srvt::unit_length_curve(DiscreteCurve::uniform(g, {e, e, e}), {}), InvalidArgument);
}
