#pragma once
/// \file types.hpp
/// Shared Eigen aliases. Per-segment data (velocities eta_k, SRVT q_k) are stored one segment per
/// row in row-major matrices so a segment's vector is contiguous.
#include <Eigen/Core>

namespace lieshape {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Eigen::VectorXd;

}  // namespace lieshape
