#pragma once
/// \file velocity_fields.hpp
/// The thesis's synthetic body velocities: omega_1..omega_9 (3.32), v_1..v_9 (3.33) and the
/// composite fields of G^n (3.41), as vee coordinates of u(t) in g' = g u^(t) (3.31).
///
/// Reading of v_1 (3.33 prints four components, "[3t sin(t)cos(t), t, cos(t), sin(3t)]"):
/// V1Reading::FirstThree (default) takes the first three printed entries,
/// v_1 = [3t sin t cos t, t, cos t]; this is what a code that builds xi = [omega, v] and reads
/// v = xi[3:6] would use, and it keeps the printed entries in their printed positions.
/// The alternatives are selectable: DropFirst = [t, cos t, sin 3t] (the first entry read as a
/// leftover of omega_1's last one), MergeTCos = [3t sin t cos t, t cos t, sin 3t] (the comma
/// between "t" and "cos(t)" read as a typo). Tested in tests/cpp/test_synthetic_generator.cpp.
#include <Eigen/Core>

#include "lie/product_group.hpp"

namespace lieshape::synthetic {

enum class V1Reading { FirstThree, DropFirst, MergeTCos };

/// omega_i(t), i in 1..9, (3.32). Throws InvalidArgument for other i or non-finite t.
Eigen::Vector3d omega(int i, double t);
/// v_i(t), i in 1..9, (3.33). v_5 contains log(t + 1): t must be > -1.
Eigen::Vector3d v(int i, double t, V1Reading reading = V1Reading::FirstThree);

/// u(t) for shape index `first` in `group` (3.41): factor f (0-based) uses index first + f;
/// SO(3) factor -> omega, SE(3) factor -> xi = (omega, v). Needs 1 <= first and
/// first + factors - 1 <= 9. The thesis's shapes are first in {1, 2, 3} for one factor and
/// {1, 4, 7} for three.
Eigen::VectorXd shape_velocity(const lie::ProductGroup& group, int first, double t,
                               V1Reading reading = V1Reading::FirstThree);

/// Throws InvalidArgument unless `first` is a valid shape index for `group` (see above).
void validate_shape_index(const lie::ProductGroup& group, int first);

}  // namespace lieshape::synthetic
