// Elastic PCA (cpp/shape/elastic_pca.hpp) on synthetic sets with one known mode of variation,
// hidden behind random reparameterisations.
#include <gtest/gtest.h>

#include <cmath>

#include "align/dp_alignment.hpp"
#include "core/error.hpp"
#include "shape/elastic_pca.hpp"
#include "srvt/l2_distance.hpp"

using namespace lieshape;
using curve::DiscreteCurve;
using lie::GroupKind;
using lie::ProductGroup;

namespace {

// q_a(s) = q0(s) + a v(s) on SO(3)^2: factor 1 is fixed (so no warp can imitate a change of a:
// a warp would change factor 1 too), factor 2 is bent by a in a direction of its own.
srvt::Srvt known_mode_srvt(const ProductGroup& g, const Eigen::VectorXd& grid, double a) {
  RowMatrix q(grid.size() - 1, g.dim());
  for (Eigen::Index k = 0; k + 1 < grid.size(); ++k) {
    const double s = 0.5 * (grid[k] + grid[k + 1]);
    q.row(k) << 2.0, std::sin(2 * M_PI * s), 0.5, 1.0 + 0.5 * std::cos(2 * M_PI * s), 0.8, a * std::sin(M_PI * s);
  }
  return srvt::Srvt{g, grid, q, {}};
}

double l2_norm_of_v(const Eigen::VectorXd& grid) {
  const srvt::Srvt a = known_mode_srvt(ProductGroup{GroupKind::SO3, 2}, grid, 1.0);
  const srvt::Srvt b = known_mode_srvt(ProductGroup{GroupKind::SO3, 2}, grid, 0.0);
  return srvt::l2_distance(a, b);
}

double max_point_difference(const DiscreteCurve& a, const DiscreteCurve& b) {
  double m = 0.0;
  for (int k = 0; k < a.size(); ++k)
    for (int i = 0; i < a.group().factors; ++i)
      m = std::max(m, (a.point(k).rotation(i) - b.point(k).rotation(i)).cwiseAbs().maxCoeff());
  return m;
}

double warp(double t, double c) { return t + c * std::sin(2 * M_PI * t) / (2 * M_PI); }

}  // namespace

TEST(ElasticPca, FindsTheOneKnownModeBehindReparameterisations) {
  const ProductGroup g{GroupKind::SO3, 2};
  const Eigen::VectorXd fine = curve::uniform_grid(121);
  const std::vector<double> amplitudes{-0.6, -0.3, 0.0, 0.3, 0.6, -0.45, 0.45};
  const std::vector<double> warps{0.5, -0.4, 0.0, 0.3, -0.6, 0.2, -0.2};
  std::vector<DiscreteCurve> set;
  for (std::size_t i = 0; i < amplitudes.size(); ++i) {
    const DiscreteCurve c = srvt::inverse_srvt(known_mode_srvt(g, fine, amplitudes[i]));
    Eigen::VectorXd phi(fine.size());
    for (Eigen::Index k = 0; k < fine.size(); ++k) phi[k] = warp(fine[k], warps[i]);
    set.push_back(curve::reparameterize(c, phi));
  }
  shape::ElasticMeanOptions mo;
  mo.alignment.dp = {10, align::DpEnergy::SquaredL2, 0.0, false};
  const shape::ElasticMean mean = shape::elastic_mean(set, mo);
  const shape::ElasticPca pca = shape::elastic_pca(mean);

  ASSERT_EQ(pca.variance.size(), 3);
  // Measured: PC1 explains 0.990, PC2 0.004 (the rest is the DP's alignment residue).
  EXPECT_GT(pca.explained[0], 0.95);
  EXPECT_LT(pca.explained[1], 0.03);
  // sigma_1 = sample std of a times ||v||_L2 (measured 0.3303 against 0.3298).
  double var_a = 0.0;
  for (double a : amplitudes) var_a += a * a;  // their mean is 0
  var_a /= static_cast<double>(amplitudes.size() - 1);
  EXPECT_NEAR(std::sqrt(pca.variance[0]), std::sqrt(var_a) * l2_norm_of_v(fine), 0.05 * std::sqrt(var_a) * l2_norm_of_v(fine));
  // Scores along PC1 are a * ||v|| up to sign (measured correlation 0.999998).
  Eigen::VectorXd a = Eigen::Map<const Eigen::VectorXd>(amplitudes.data(), static_cast<Eigen::Index>(amplitudes.size()));
  const Eigen::VectorXd s1 = pca.scores.col(0);
  const double corr = (a.dot(s1 - Eigen::VectorXd::Constant(s1.size(), s1.mean()))) /
                      (a.norm() * (s1.array() - s1.mean()).matrix().norm());
  EXPECT_GT(std::abs(corr), 0.995);
  // Tangent vectors at the mean returned: the total variance is n/(n-1) F(mean) (d_i = ||q_mu - q_i||),
  // and the scores average to <qbar - q_mu, u_1>, qbar the average aligned SRVT.
  const double n = static_cast<double>(set.size());
  EXPECT_NEAR(pca.total_variance, n / (n - 1) * mean.frechet, 1e-12 * mean.frechet);
  RowMatrix qbar = RowMatrix::Zero(mean.q.q.rows(), mean.q.q.cols());
  for (const auto& m : mean.alignment.curves) qbar += m.q.q / n;
  const Eigen::VectorXd dsq = pca.grid.tail(pca.grid.size() - 1) - pca.grid.head(pca.grid.size() - 1);
  EXPECT_NEAR(s1.mean(), dsq.dot((qbar - mean.q.q).cwiseProduct(pca.components[0].q).rowwise().sum()), 1e-12);
  // The components are L2-orthonormal.
  const Eigen::VectorXd ds = pca.grid.tail(pca.grid.size() - 1) - pca.grid.head(pca.grid.size() - 1);
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 3; ++k) {
      const RowMatrix prod = pca.components[j].q.cwiseProduct(pca.components[k].q);
      EXPECT_NEAR(ds.dot(prod.rowwise().sum()), j == k ? 1.0 : 0.0, 1e-10);
    }
  // The mode curve at +2 sigma is, up to reparameterisation, the curve with a = +-2 std(a).
  const double t = 2.0;
  const double a_expected = t * std::sqrt(var_a) * (corr > 0 ? 1.0 : -1.0);
  const DiscreteCurve expected_plus = srvt::inverse_srvt(known_mode_srvt(g, fine, a_expected));
  const DiscreteCurve expected_minus = srvt::inverse_srvt(known_mode_srvt(g, fine, -a_expected));
  const DiscreteCurve* plus = nullptr;
  const DiscreteCurve* zero = nullptr;
  for (const auto& m : pca.modes) {
    if (m.component == 0 && m.step == 2.0) plus = &m.curve;
    if (m.component == 0 && m.step == 0.0) zero = &m.curve;
  }
  ASSERT_NE(plus, nullptr);
  ASSERT_NE(zero, nullptr);
  const double d_right = align::align_dp(expected_plus, *plus, mo.alignment).distance;
  const double d_wrong = align::align_dp(expected_minus, *plus, mo.alignment).distance;
  // Measured d_right 0.043 against d_wrong 1.32 (4 sigma apart).
  EXPECT_LT(d_right, 0.15 * d_wrong);
  EXPECT_LT(align::align_dp(srvt::inverse_srvt(known_mode_srvt(g, fine, 0.0)), *zero, mo.alignment).distance, 0.1);
  EXPECT_EQ(pca.modes.size(), 15u);  // 3 components x 5 steps
  // The mode at 0 sigma is the mean returned (it was qbar, the iteration's next candidate).
  EXPECT_LT(max_point_difference(*zero, mean.curve), 1e-12);
}

TEST(ElasticPca, IdenticalCurvesHaveNoComponent) {
  // Three copies of one curve: their tangent vectors at the mean are rounding noise (variances of
  // ~1e-33), which used to be reported as one component explaining 100%.
  const ProductGroup g{GroupKind::SO3, 2};
  const DiscreteCurve c = srvt::inverse_srvt(known_mode_srvt(g, curve::uniform_grid(60), 0.3));
  const shape::ElasticMean mean = shape::elastic_mean({c, c, c});
  const shape::ElasticPca pca = shape::elastic_pca(mean);
  EXPECT_EQ(pca.variance.size(), 0);
  EXPECT_TRUE(pca.modes.empty());
  EXPECT_LT(pca.total_variance, 1e-25);
}

TEST(ElasticPca, RejectsTooFewCurvesAndBadOptions) {
  const ProductGroup g{GroupKind::SO3, 2};
  const Eigen::VectorXd grid = curve::uniform_grid(30);
  const DiscreteCurve c = srvt::inverse_srvt(known_mode_srvt(g, grid, 0.0));
  const shape::ElasticMean one = shape::elastic_mean({c});
  EXPECT_THROW(shape::elastic_pca(one), InvalidArgument);
  const shape::ElasticMean two = shape::elastic_mean({c, srvt::inverse_srvt(known_mode_srvt(g, grid, 0.5))});
  shape::ElasticPcaOptions o;
  o.components = -1;
  EXPECT_THROW(shape::elastic_pca(two, o), InvalidArgument);
  o.components = 5;
  const shape::ElasticPca p = shape::elastic_pca(two, o);
  EXPECT_GE(p.variance.size(), 1);  // the second is qbar - q_mu, tiny or below the floor
  EXPECT_NEAR(p.explained[0], 1.0, 1e-12);
  o.steps = {NAN};
  EXPECT_THROW(shape::elastic_pca(two, o), InvalidArgument);
  // A finite step far outside the data integrates to non-rotations (NaN at 1e100 sigma): refused,
  // naming the component and the step; ordinary steps still give rotations.
  o.steps = {-3.0, 3.0, 1e100};
  try {
    shape::elastic_pca(two, o);
    ADD_FAILURE() << "a mode at 1e100 sigma was accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("component 1 at 1e100 sigma"), std::string::npos) << e.what();
  }
  o.steps = {-3.0, 3.0};
  for (const auto& mode : shape::elastic_pca(two, o).modes)
    for (const auto& p : mode.curve.points()) EXPECT_EQ(p.problem(1e-9), "");
}
