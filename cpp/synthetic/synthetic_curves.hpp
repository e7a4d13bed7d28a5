#pragma once
/// \file synthetic_curves.hpp
/// The thesis's synthetic curves (3.3.3): c_i^eq, c_i^j = c_i^eq o phi_j (3.42), the 12-curve sets
/// per group, and perturbed time grids (3.3.4, "Perturbation Analysis").
///
/// Conventions (tested in tests/cpp/test_synthetic_generator.cpp):
///  - A curve has `samples` points on the uniform grid s_k = k/(samples-1). Sample k of
///    c o phi is the ODE solution (3.31) at the exact time phi(s_k) (body_velocity_ode.hpp steps
///    onto every target time), i.e. c^j(s_k) = c^eq(phi_j(s_k)) up to the ODE error.
///  - Shapes: first index i in {1, 2, 3} for one factor (omega_i or xi_i), i in {1, 4, 7} for three
///    factors (3.41). Other factor counts have no thesis shape set.
///  - A set lists its 12 curves shape-major: (shape 1: phi_1, phi_2, phi_3, eq), (shape 2: ...),
///    so the same-shape blocks are the 4x4 diagonal blocks of a distance matrix.
///  - phi_j = SineDiffeomorphism::random(warp_seeds[j]) (seeds 1, 2, 3 by default).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "curve/discrete_curve.hpp"
#include "synthetic/body_velocity_ode.hpp"
#include "synthetic/sine_diffeomorphism.hpp"
#include "synthetic/velocity_fields.hpp"

namespace lieshape::synthetic {

struct SyntheticCurveOptions {
  int samples = 100;
  OdeOptions ode;
  V1Reading v1_reading = V1Reading::FirstThree;
};

/// The ODE solution of shape `first` in `group` at `times` (see body_velocity_ode.hpp).
OdeSolution solve_shape(const lie::ProductGroup& group, int first, const Eigen::VectorXd& times,
                        const OdeOptions& ode = {}, V1Reading v1_reading = V1Reading::FirstThree);

/// The discrete curve on the uniform grid whose sample k is g(times[k]) for shape `first`;
/// `times` needs options.samples entries from 0 to 1 (a warp of the grid, or a perturbed grid).
curve::DiscreteCurve synthetic_curve_at(const lie::ProductGroup& group, int first,
                                        const Eigen::VectorXd& times, const SyntheticCurveOptions& options = {});

/// c^eq: sample k at time s_k.
curve::DiscreteCurve synthetic_curve(const lie::ProductGroup& group, int first,
                                     const SyntheticCurveOptions& options = {});
/// c^eq o phi: sample k at time phi(s_k), (3.42).
curve::DiscreteCurve synthetic_curve(const lie::ProductGroup& group, int first, const SineDiffeomorphism& phi,
                                     const SyntheticCurveOptions& options = {});

/// The thesis's shape indices for `group`: {1, 2, 3} (one factor) or {1, 4, 7} (three factors).
std::vector<int> chapter3_shapes(const lie::ProductGroup& group);

struct CurveSetOptions {
  SyntheticCurveOptions curve;
  std::array<std::uint64_t, 3> warp_seeds{{1, 2, 3}};
  SineDiffeomorphismOptions warp;
};

struct LabeledCurve {
  int shape;        ///< first index i of the shape (3.41)
  int warp;         ///< 0, 1, 2 for phi_1..phi_3; -1 for the equidistant curve
  std::string label;  ///< e.g. "c_1^2", "c_(4,5,6)^eq"
  curve::DiscreteCurve curve;
};

struct CurveSet {
  lie::ProductGroup group;
  std::vector<int> shapes;
  std::vector<SineDiffeomorphism> warps;
  std::vector<LabeledCurve> curves;  ///< 12, shape-major (see above)
  /// Largest ||R^T R - I||_F over all samples of all curves.
  double max_orthogonality_error = 0.0;
};

/// The 12 curves of the thesis for `group` (SO(3), SE(3), SO(3)^3 or SE(3)^3).
CurveSet chapter3_curve_set(const lie::ProductGroup& group, const CurveSetOptions& options = {});

/// A perturbed time grid t_k = s_k + epsilon z_k for the interior k (t_0 = 0, t_N = 1), z_k the
/// standard normal draws of NormalSampler(seed), one per interior point in order. The same z is used
/// for every epsilon, so t depends linearly on epsilon. Throws InvalidArgument for epsilon < 0 or
/// non-finite, or when the perturbed grid is not strictly increasing (epsilon too large).
Eigen::VectorXd perturbed_times(const Eigen::VectorXd& grid, double epsilon, std::uint64_t seed);

}  // namespace lieshape::synthetic
