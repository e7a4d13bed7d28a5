#pragma once
/// \file body_velocity_ode.hpp
/// Solvers for g'(t) = g(t) u^(t), g(0) = e on G^n (thesis 3.31), evaluated at given times.
///
/// Methods (tested in tests/cpp/test_synthetic_generator.cpp):
///  - OdeMethod::Rkmk4: Runge-Kutta-Munthe-Kaas of order 4 (Munthe-Kaas 1999, classical RK4
///    tableau). Writing g(t_n + tau) = g_n exp(Theta(tau)), Theta solves
///    Theta' = dexp^{-1}_{-Theta}(u) = u + 1/2 [Theta, u] + 1/12 [Theta, [Theta, u]] + O(Theta^4),
///    truncated after the double bracket (enough for order 4); g_{n+1} = g_n exp(Theta_{n+1}).
///    Every step multiplies group elements, so the solution stays on the group (drift ~ 1e-15).
///  - OdeMethod::Rk4Matrix: classical RK4 on the entries of the 3x3 / 4x4 matrix, what the thesis
///    did (3.3.3). It leaves the group by O(h^4) per unit time; the drift ||R^T R - I||_F is reported.
///    Its rotations are stored unprojected.
///  - Brackets in vee coordinates (factor by factor): so(3) [a, b] = a x b; se(3)
///    [(w1, v1), (w2, v2)] = (w1 x w2, w1 x v2 - w2 x v1), i.e. the matrix commutator.
///  - Stepping: from t = 0 through the sorted target times, each gap split into
///    ceil(gap / max_step) equal steps, so the solution is computed *at* every target time
///    (c(phi(s_k)) is the ODE solution at the exact time phi(s_k), not an interpolation).
///    max_step = +infinity gives one step per gap, as when the thesis solved the ODE on its grid.
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "lie/product_group.hpp"

namespace lieshape::synthetic {

enum class OdeMethod { Rkmk4, Rk4Matrix };

struct OdeOptions {
  OdeMethod method = OdeMethod::Rkmk4;
  /// Largest step; > 0 (may be +infinity). 1e-3 puts the RKMK4 error of the thesis's fields
  /// at ~1e-11 (measured in the tests against a 4x finer solution).
  double max_step = 1e-3;
};

/// u(t): the body velocity in vee coordinates of G^n (group.dim() numbers).
using VelocityField = std::function<Eigen::VectorXd(double t)>;

struct OdeSolution {
  /// g(times[k]) for every target time.
  std::vector<lie::ProductElement> points;
  /// max over points and factors of ||R^T R - I||_F.
  double max_orthogonality_error = 0.0;
  /// Number of integration steps taken.
  long steps = 0;
};

/// Solves (3.31) at `times` (finite, >= 0, non-decreasing). Throws InvalidArgument for bad times,
/// max_step, or a velocity that is not finite; DimensionMismatch if u returns the wrong size;
/// ResourceLimit beyond 1e8 steps.
OdeSolution solve_body_velocity_ode(const lie::ProductGroup& group, const VelocityField& u,
                                    const Eigen::VectorXd& times, const OdeOptions& options = {});

/// The Lie bracket [a, b] of g^n in vee coordinates (see above).
Eigen::VectorXd algebra_bracket(const lie::ProductGroup& group, const Eigen::VectorXd& a,
                                const Eigen::VectorXd& b);

/// max over factors of ||R_i^T R_i - I||_F.
double orthogonality_drift(const lie::ProductElement& g);

}  // namespace lieshape::synthetic
