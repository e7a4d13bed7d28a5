#pragma once
/// \file geodesic_lm_alignment.hpp
/// Optimal reparameterisation through geodesic interpolation (thesis 3.4): minimise
///   C(phi) = sum_{k=0}^N || log( g(phi(s_k))^{-1} h(s_k) ) ||^2                  (3.44), (3.45)
/// over increasing phi, with g(t) the piecewise-geodesic continuation of g's samples (3.1,
/// curve::evaluate) and s_k the grid of h. The thesis used SciPy's SLSQP with randomised starts;
/// we use Eigen's LevenbergMarquardt (unsupported/) on a parameterisation that is monotone by
/// construction.
///
/// Conventions (tested in tests/cpp/test_geodesic_lm.cpp):
///  - Direction: g is reparameterised to match h, h(s_k) ~ g(phi(s_k)). With g = c^eq and
///    h = c^j = c^eq o phi_j, phi estimates phi_j (as align_dp(c^j, c^eq) does).
///  - phi is piecewise linear through K + 1 nodes x_m = m/K, phi(x_m) = p_0 + ... + p_{m-1},
///    p = softmax(0, theta_1, ..., theta_{K-1}): K - 1 free parameters, every increment > 0, so
///    phi(0) = 0, phi(1) = 1 and phi is strictly increasing for any theta.
///  - The norm is the AlgebraMetric (default Frobenius, rotation_weight 2: ||log||_F of the
///    3x3 / 4x4 matrix, as in 3.44); 3.45 is the same sum taken factor by factor.
///  - The curves are used as given (no right translation to the identity; 3.44 has none).
///  - Starts: start 0 is phi = id (theta = 0); starts 1..restarts-1 draw theta_i ~ N(0, spread^2)
///    from NormalSampler(seed) (core/normal_sampler.hpp), so results are reproducible.
///    The best cost over all starts is returned.
///  - Jacobian: ChainRule (default) uses that residual k depends on theta only through
///    phi(s_k): dr_k/dtheta_j = dr_k/dphi * p_j (c_kj - phi(s_k)), c_kj the weight of p_j in
///    phi(s_k); dr_k/dphi by a central difference in t (step 1e-7). NumericalDiff uses Eigen's
///    NumericalDiff (central) on the whole residual vector (K - 1 times more evaluations).
#include <Eigen/QR>
#include <cstdint>
#include <vector>

#include "core/types.hpp"
#include "curve/discrete_curve.hpp"
#include "lie/algebra_metric.hpp"

namespace lieshape::align {

enum class LmJacobian { ChainRule, NumericalDiff };

struct GeodesicLmOptions {
  int pieces = 20;             ///< K linear pieces of phi, 1..10000 (K = 1: phi = id)
  int restarts = 4;            ///< number of starts, >= 1
  std::uint64_t seed = 0;      ///< seed of the random starts
  double initial_spread = 0.5; ///< std of the random start parameters, finite and >= 0
  lie::AlgebraMetric metric = lie::AlgebraMetric::frobenius();
  int max_evaluations = 400;   ///< per start (LM maxfev), >= 1
  /// LM xtol and ftol (relative), finite and > 0. 1e-6 gives the same recovered phi (to 1e-6)
  /// and costs (to 4 digits) as 1e-10 on the thesis's curves at a third of the evaluations.
  double tolerance = 1e-6;
  LmJacobian jacobian = LmJacobian::ChainRule;
};

struct GeodesicLmAlignment {
  double cost = 0.0;           ///< C(phi) (3.44) at the returned phi
  double identity_cost = 0.0;  ///< C(id), before alignment
  VectorXd grid;               ///< h's grid s_k
  VectorXd phi;                ///< phi(s_k)
  VectorXd nodes;              ///< x_m = m / K
  VectorXd node_values;        ///< phi(x_m)
  int best_start = 0;
  std::vector<double> start_costs;
  long evaluations = 0;        ///< residual evaluations over all starts
};

/// Aligns g to h (see the file comment). Throws DimensionMismatch for different groups and
/// InvalidArgument / ResourceLimit for bad options.
GeodesicLmAlignment align_geodesic_lm(const curve::DiscreteCurve& g, const curve::DiscreteCurve& h,
                                      const GeodesicLmOptions& options = {});

/// C(phi) of (3.44)/(3.45) for phi given on h's grid (values in [0, 1]).
double geodesic_interpolation_cost(const curve::DiscreteCurve& g, const curve::DiscreteCurve& h,
                                   const VectorXd& phi_on_h_grid,
                                   const lie::AlgebraMetric& metric = lie::AlgebraMetric::frobenius());

/// The monotone parameterisation: phi at the nodes x_m = m/K for K - 1 free parameters theta.
VectorXd softmax_node_values(const VectorXd& theta);
/// phi at `at` (values in [0, 1]) by linear interpolation through nodes m/K, values `node_values`.
VectorXd piecewise_linear_warp(const VectorXd& node_values, const VectorXd& at);

/// The residual vector of (3.44) as a function of theta, for Eigen's LevenbergMarquardt and
/// NumericalDiff: values() = (N + 1) * dim, residual block k = metric-weighted log(g(phi(s_k))^-1 h_k).
class GeodesicResidual {
 public:
  using Scalar = double;
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  using QRSolver = Eigen::ColPivHouseholderQR<JacobianType>;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };

  /// Keeps references to g and h: both must outlive the functor.

  GeodesicResidual(const curve::DiscreteCurve& g, const curve::DiscreteCurve& h, int pieces,
                   const lie::AlgebraMetric& metric);
  int inputs() const { return pieces_ - 1; }
  int values() const { return static_cast<int>(h_->size()) * h_->group().dim(); }
  int operator()(const InputType& theta, ValueType& residual) const;
  /// The chain-rule Jacobian described above.
  int df(const InputType& theta, JacobianType& jacobian) const;
  /// Residual block of one sample at parameter value t (metric-weighted vee coordinates).
  Eigen::VectorXd residual_at(int k, double t) const;
  long evaluations() const { return evaluations_; }

 private:
  const curve::DiscreteCurve* g_;
  const curve::DiscreteCurve* h_;
  int pieces_;
  double sqrt_weight_;
  mutable long evaluations_ = 0;
};

}  // namespace lieshape::align
