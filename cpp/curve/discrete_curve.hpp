#pragma once
/// \file discrete_curve.hpp
/// Discrete curves in G^n (thesis 3.1): samples c_0..c_N on a grid 0 = s_0 < ... < s_N = 1,
/// continued between samples by geodesic interpolation (3.1)-(3.3).
///
/// Conventions (tested in tests/cpp/test_discrete_curve.cpp):
///  - Frame/sample indices are zero-based; sample k sits at grid value s_k.
///  - Segment k is [s_k, s_{k+1}); the last sample belongs to segment N-1 (t = 1 is allowed).
///  - The right logarithmic derivative of segment k is eta_k = log(c_{k+1} c_k^{-1}) / (s_{k+1}-s_k)
///    (3.4), constant on the segment (3.5); rows of the returned matrix are eta_0..eta_{N-1}.
#include <string>
#include <vector>

#include "core/types.hpp"
#include "lie/product_group.hpp"

namespace lieshape::curve {

using lie::ProductElement;
using lie::ProductGroup;

class DiscreteCurve {
 public:
  /// Validates: >= 2 samples; grid finite, strictly increasing, s_0 = 0 and s_N = 1 (within
  /// 1e-12); one element per grid value, all of `group`, finite and orthogonal within
  /// `orthogonality_tolerance`. Throws InvalidArgument / DimensionMismatch naming the index.
  DiscreteCurve(ProductGroup group, VectorXd grid, std::vector<ProductElement> points,
                double orthogonality_tolerance = 1e-6);

  /// Samples on the uniform grid s_k = k / N.
  static DiscreteCurve uniform(ProductGroup group, std::vector<ProductElement> points,
                               double orthogonality_tolerance = 1e-6);

  /// Skips the per-sample finiteness/orthogonality checks (sizes and grid are still checked):
  /// for samples produced by exp/products/interpolation of already validated elements.
  static DiscreteCurve from_trusted(ProductGroup group, VectorXd grid, std::vector<ProductElement> points);

  const ProductGroup& group() const { return group_; }
  /// Number of samples N + 1.
  int size() const { return static_cast<int>(points_.size()); }
  /// Number of segments N.
  int segments() const { return size() - 1; }
  const VectorXd& grid() const { return grid_; }
  const ProductElement& point(int k) const { return points_[static_cast<size_t>(k)]; }
  const std::vector<ProductElement>& points() const { return points_; }

 private:
  struct Trusted {};
  DiscreteCurve(Trusted, ProductGroup group, VectorXd grid, std::vector<ProductElement> points);
  void check_shape() const;
  ProductGroup group_;
  VectorXd grid_;
  std::vector<ProductElement> points_;
};

/// The uniform grid 0, 1/N, ..., 1 with `samples` = N + 1 points (>= 2).
VectorXd uniform_grid(int samples);

/// Throws InvalidArgument unless `grid` has >= 2 finite, strictly increasing values from 0 to 1.
/// `what` names the grid in the message.
void validate_grid(const VectorXd& grid, const std::string& what);

/// c(t) c(0)^{-1}: the curve moved to start at the identity, (2.15).
DiscreteCurve right_translate_to_identity(const DiscreteCurve& c);

/// The piecewise-geodesic curve (3.1) at t in [0, 1]. Throws InvalidArgument outside [0, 1].
ProductElement evaluate(const DiscreteCurve& c, double t);

/// Where t in [0, 1] lies on c: the segment [s_k, s_{k+1}) holding it (the last one also holds
/// t = 1) and u = (t - s_k) / (s_{k+1} - s_k). Throws InvalidArgument outside [0, 1].
struct CurvePosition {
  int segment;
  double u;
};
CurvePosition locate(const DiscreteCurve& c, double t);

/// evaluate() at many t, caching the segment logarithm of the last segment used: the same values,
/// one logarithm per segment visited instead of one per call (for increasing t, as in resampling
/// and reparameterisation), none with `logs` (segment_logs(c), held by pointer). Holds a
/// reference to `c`.
class CurveEvaluator {
 public:
  explicit CurveEvaluator(const DiscreteCurve& c, const RowMatrix* logs = nullptr) : c_(c), logs_(logs) {}
  ProductElement operator()(double t);
  /// The same at a position locate() found.
  ProductElement at(const CurvePosition& p);

 private:
  const DiscreteCurve& c_;
  const RowMatrix* logs_;
  int segment_ = -1;
  Eigen::VectorXd xi_;
};

/// The curve sampled at `new_grid` (a valid grid) by (3.1).
DiscreteCurve resample(const DiscreteCurve& c, const VectorXd& new_grid);

/// The curve at `samples` samples as the resolution policy holds it (align/resolution_policy.hpp,
/// rule 3): itself when it has that many, else resampled (3.1) onto the uniform grid.
DiscreteCurve at_sample_count(const DiscreteCurve& c, int samples);

/// c o phi on c's grid (3.6)-(3.7): sample i is c~(phi_i), phi_i = phi(s_i). `phi` must have one
/// value per sample, be non-decreasing, finite, with phi_0 = 0 and phi_N = 1.
DiscreteCurve reparameterize(const DiscreteCurve& c, const VectorXd& phi);

/// The segment logarithm log(b a^{-1}) of a, b in one group, factor by factor, into out[0 .. dim).
void segment_log(const ProductElement& a, const ProductElement& b, double* out);
/// Segment logarithms xi_k = log(c_{k+1} c_k^{-1}), one row per segment, vee coordinates.
RowMatrix segment_logs(const DiscreteCurve& c);
/// eta_k = xi_k / (s_{k+1} - s_k) (3.4).
RowMatrix velocities_from_logs(RowMatrix xi, const VectorXd& grid);
/// Right logarithmic derivatives eta_k (3.4), one row per segment, vee coordinates.
RowMatrix right_log_derivative(const DiscreteCurve& c);

}  // namespace lieshape::curve
