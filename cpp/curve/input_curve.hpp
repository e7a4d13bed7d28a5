#pragma once
/// \file input_curve.hpp
/// Rotations that come from users (curve CSV, JS arrays) are rounded: a matrix written with 6
/// significant digits is up to ~3e-6 away from SO(3) (||R^T R - I||_F), more than the 1e-6 the
/// core accepts from its own computations. Input rotations are therefore accepted within
///     kInputRotationTolerance = 1e-4   (entries with >= 5 significant digits pass)
/// and replaced by the nearest rotation (lie::project_to_so3, polar/SVD), so every curve the core
/// sees lies on SO(3)^n to rounding. Farther matrices, reflections and non-finite entries are
/// errors naming the sample and factor.
#include <string>
#include <vector>

#include "curve/discrete_curve.hpp"
#include "lie/product_group.hpp"

namespace lieshape::curve {

inline constexpr double kInputRotationTolerance = 1e-4;
/// Rotations already this close to SO(3) are kept bit for bit (so writing a curve with %.17g and
/// reading it back gives the same curve); others are projected.
inline constexpr double kExactRotationTolerance = 1e-12;

/// Checks sample `p` as user input (see the file comment) and, if it passes, replaces every
/// rotation farther than kExactRotationTolerance by the nearest element of SO(3). Returns the
/// problem ("factor f: ...") or "" if none (then `p` may be partly projected: discard it).
std::string take_input_sample(lie::ProductElement& p);

/// A curve from user data: each sample taken by take_input_sample (InvalidArgument
/// "sample k, factor f: ..."), then the grid checked as by DiscreteCurve.
DiscreteCurve curve_from_input(lie::ProductGroup group, VectorXd grid, std::vector<lie::ProductElement> points);

}  // namespace lieshape::curve
